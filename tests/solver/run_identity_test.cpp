// A run's identity: its rows read back as they were written, and every input that
// changes a cut's result changes the cut's identity — each option of the cut's table,
// each parameter of every registered law, the assembly, the disc's shape — while what
// only sizes a machine (the rated load) does not.
#include "tbmdem/engine/run_identity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/laws/law_registry.hpp"
#include "tbmdem/scenes/linear_cutting_identity.hpp"

using namespace tbmdem::dem;

namespace {

LabMaterial granite() {
  LabMaterial m;
  m.law = make_elastic_brittle_law({76.5e9, 0.19, 33e6, 66e6}, {76.5e9, 0.19, 0.879}, {0.05});
  m.assembly.radii = {3e-3, 0.1};
  m.local_damping = 0.7;
  return m;
}

tbmdem::models::DiscCutter disc() {
  tbmdem::models::DiscCutter c;
  c.name = "test disc";
  c.diameter = 0.432;
  c.tip_width = 0.019;
  c.tip_fillet_radius = 0.003;
  c.flank_half_angle = 0.35;
  c.rated_load = 250e3;
  c.max_rim_speed = 165.0 / 60.0;
  return c;
}

/// A value inside a parameter's range: `which` 0 or 1 gives two different ones.
double inside(const LawParameterSpec& spec, int which) {
  if (spec.positive) return which == 0 ? 2e7 : 3e7;
  if (spec.whole) return spec.lower + which;
  const double upper = std::isfinite(spec.upper) ? spec.upper : spec.lower + 10.0;
  return spec.lower + (which == 0 ? 0.3 : 0.6) * (upper - spec.lower);
}

}  // namespace

TEST(RunIdentity, RowsReadBackAsWrittenAndExactly) {
  RunIdentity id;
  id.add("spacing_m", 0.1);
  id.add("seed", std::uint64_t(18446744073709551615ull));
  id.add("sleeping", true);
  id.add("law", "elastic-brittle");
  const RunIdentity back = RunIdentity::parse(id.text());
  EXPECT_EQ(back, id);
  EXPECT_EQ(std::stod(*back.find("spacing_m")), 0.1);  // %.17g: the double itself
  EXPECT_EQ(*back.find("seed"), "18446744073709551615");
  EXPECT_EQ(id.hash().size(), 16u);
  EXPECT_EQ(back.hash(), id.hash());
  EXPECT_THROW(id.add("seed", 2), std::logic_error);     // a key twice
  EXPECT_THROW(id.add("a = b", 1.0), std::logic_error);  // would not read back
  EXPECT_THROW(id.add("name", "two\nlines"), std::logic_error);
  EXPECT_THROW(RunIdentity::parse("no equals sign\n"), std::invalid_argument);
}

TEST(RunIdentity, FirstDifferenceNamesTheRow) {
  RunIdentity a, b;
  a.add("friction", 0.5);
  a.add("seed", 1);
  b.add("friction", 0.4);
  b.add("seed", 1);
  EXPECT_EQ(a.first_difference(b, "in the checkpoint", "now"),
            "friction = 0.5 in the checkpoint, 0.40000000000000002 now");
  EXPECT_EQ(a.first_difference(a), "");
  RunIdentity c = a;
  c.add("graded_block", true);
  EXPECT_EQ(a.first_difference(c), "graded_block = true there, absent here");
  EXPECT_NE(a.hash(), b.hash());
}

// A change of any one parameter of any registered law changes the law's identity: no
// micro-parameter can be left out of a cut's identity (or its checkpoint's).
TEST(RunIdentity, EveryParameterOfEveryRegisteredLawIsInItsIdentity) {
  for (const LawDescriptor* law : contact_laws()) {
    LawParameters base;
    for (const auto& spec : law->parameters)
      if (!spec.default_value && spec.default_from.empty()) base[spec.key] = inside(spec, 0);
    const RunIdentity base_id = make_contact_law(law->name, base)->identity();
    EXPECT_EQ(*base_id.find("law"), law->name);
    for (const auto& spec : law->parameters) {
      for (int which : {0, 1}) {  // one of two values differs from the base's (given or defaulted)
        LawParameters changed = base;
        changed[spec.key] = inside(spec, which);
        if (base.count(spec.key) && which == 0) continue;
        const RunIdentity id = make_contact_law(law->name, changed)->identity();
        if (!base_id.first_difference(id).empty()) break;
        EXPECT_EQ(which, 0) << law->name << " leaves " << spec.key << " out of its identity";
      }
    }
  }
}

TEST(RunIdentity, LabMaterialHasItsAssemblyAndDamping) {
  const RunIdentity base = granite().identity();
  const std::vector<std::pair<const char*, std::function<void(LabMaterial&)>>> changes = {
      {"radius_mean_m", [](auto& m) { m.assembly.radii.mean = 2e-3; }},
      {"radius_spread", [](auto& m) { m.assembly.radii.relative_spread = 0.2; }},
      {"porosity", [](auto& m) { m.assembly.porosity = 0.35; }},
      {"bond_range", [](auto& m) { m.assembly.bond_range = 1.1; }},
      {"density_kg_m3", [](auto& m) { m.assembly.density = 2700.0; }},
      {"local_damping", [](auto& m) { m.local_damping = 0.5; }},
      {"tensile_strength_Pa",
       [](auto& m) {
         m.law = make_elastic_brittle_law({76.5e9, 0.19, 30e6, 66e6}, {76.5e9, 0.19, 0.879}, {0.05});
       }},
      {"friction",
       [](auto& m) {
         m.law = make_elastic_brittle_law({76.5e9, 0.19, 33e6, 66e6}, {76.5e9, 0.19, 0.5}, {0.05});
       }},
  };
  for (const auto& [key, change] : changes) {
    LabMaterial m = granite();
    change(m);
    const RunIdentity id = m.identity();
    EXPECT_EQ(base.first_difference(id).rfind(key, 0), 0u) << key << ": " << base.first_difference(id);
  }
}

TEST(RunIdentity, EveryCutOptionOfTheTableIsAKeyInAFixedOrder) {
  std::set<std::string> keys;
  for (const auto& field : linear_cutting_option_fields()) {
    EXPECT_TRUE(keys.insert(std::string(field.key)).second) << field.key;
    EXPECT_FALSE(field.meaning.empty()) << field.key;
  }
  const RunIdentity id = linear_cutting_options_identity(LinearCuttingOptions{});
  ASSERT_GE(id.rows().size(), 3u);
  EXPECT_EQ(id.rows()[0].first, "spacing_m");
  EXPECT_EQ(id.rows()[1].first, "penetration_m");
  EXPECT_FALSE(id.find("graded_fine_radius_m"));  // the band's rows only with the band
  EXPECT_FALSE(id.find("spin_inertia_kg_m2"));
}

TEST(RunIdentity, EveryResultDecidingCutOptionChangesIt) {
  const RunIdentity base = linear_cutting_options_identity(LinearCuttingOptions{});
  LinearCuttingOptions paper;
  paper.paper_block = true;
  LinearCuttingOptions graded;
  graded.graded.enabled = true;
  LinearCuttingOptions free_disc;
  free_disc.spin = DiscSpin::Free;
  const std::vector<std::tuple<const char*, LinearCuttingOptions, std::function<void(LinearCuttingOptions&)>>> changes =
      {
          {"spacing_m", {}, [](auto& o) { o.spacing = 0.09; }},
          {"penetration_m", {}, [](auto& o) { o.penetration = 0.005; }},
          {"speed_m_s", {}, [](auto& o) { o.speed *= 0.5; }},
          {"paper_block", {}, [](auto& o) { o.paper_block = true; }},
          {"paper_block_length_m", paper, [](auto& o) { o.paper.length = 0.5; }},
          {"paper_block_width_m", paper, [](auto& o) { o.paper.width = 0.3; }},
          {"paper_block_depth_m", paper, [](auto& o) { o.paper.depth = 0.06; }},
          {"steady_length_m", {}, [](auto& o) { o.margins.steady_length *= 0.5; }},
          {"exit_margin_m", {}, [](auto& o) { o.margins.exit = 0.01; }},
          {"side_margin_m", {}, [](auto& o) { o.margins.side = 0.05; }},
          {"below_margin_m", {}, [](auto& o) { o.margins.below = 0.05; }},
          {"graded_block", {}, [](auto& o) { o.graded.enabled = true; }},
          {"graded_fine_radius_m", graded, [](auto& o) { o.graded.fine_radius = 1e-3; }},
          {"graded_penetration_diameters", graded, [](auto& o) { o.graded.penetration_diameters = 2.0; }},
          {"graded_coarse_radius_m", graded, [](auto& o) { o.graded.coarse_radius = 4e-3; }},
          {"graded_band_depth_m", graded, [](auto& o) { o.graded.band_depth = 0.02; }},
          {"graded_band_side_m", graded, [](auto& o) { o.graded.band_side = 0.01; }},
          {"graded_gradient", graded, [](auto& o) { o.graded.gradient = 0.1; }},
          {"free_spin", {}, [](auto& o) { o.spin = DiscSpin::Free; }},
          {"spin_inertia_kg_m2", free_disc, [](auto& o) { o.spin_inertia = 0.5; }},
          {"cutter_youngs_modulus_Pa", {}, [](auto& o) { o.cutter_youngs_modulus = 200e9; }},
          {"cutter_friction", {}, [](auto& o) { o.cutter_friction = 0.1; }},
          {"gravity", {}, [](auto& o) { o.gravity = false; }},
          {"local_damping", {}, [](auto& o) { o.local_damping = 0.5; }},
          {"sleeping", {}, [](auto& o) { o.sleeping = false; }},
          {"second_pass", {}, [](auto& o) { o.second_pass = false; }},
          {"sample_every_steps", {}, [](auto& o) { o.sample_every = 10; }},
          {"seed", {}, [](auto& o) { o.seed = 2; }},
          {"safety_factor", {}, [](auto& o) { o.safety_factor = 0.8; }},
      };
  EXPECT_EQ(changes.size(), linear_cutting_option_fields().size()) << "a row of the table has no test here";
  for (const auto& [key, start, change] : changes) {
    LinearCuttingOptions o = start;
    const RunIdentity before = linear_cutting_options_identity(o);
    change(o);
    const std::string diff = before.first_difference(linear_cutting_options_identity(o));
    EXPECT_EQ(diff.rfind(key, 0), 0u) << key << ": " << diff;
  }
  // What only makes outputs is not in it.
  LinearCuttingOptions outputs;
  outputs.frame_every = 0.01;
  outputs.checkpoint.file = "cut.checkpoint";
  EXPECT_EQ(linear_cutting_options_identity(outputs), base);
}

TEST(RunIdentity, TheCutHasTheDiscsShapeButNotItsRating) {
  const LinearCuttingOptions o;
  const RunIdentity base = linear_cutting_identity(granite(), disc(), o);
  EXPECT_TRUE(base.find("material.tensile_strength_Pa"));
  EXPECT_TRUE(base.find("cutter.diameter_mm"));
  EXPECT_TRUE(base.find("cut.spacing_m"));
  EXPECT_TRUE(base.find("scene_revision"));
  auto rated = disc();
  rated.rated_load = 300e3;
  rated.max_rim_speed = 3.0;
  EXPECT_EQ(linear_cutting_identity(granite(), rated, o), base);
  for (auto change : std::vector<std::function<void(tbmdem::models::DiscCutter&)>>{
           [](auto& c) { c.diameter = 0.483; }, [](auto& c) { c.tip_width = 0.02; },
           [](auto& c) { c.tip_fillet_radius = 0.002; }, [](auto& c) { c.flank_half_angle = 0.3; },
           [](auto& c) { c.bearing_rolling_resistance = 0.01; }}) {
    auto c = disc();
    change(c);
    EXPECT_EQ(base.first_difference(linear_cutting_identity(granite(), c, o)).rfind("cutter.", 0), 0u);
  }
}

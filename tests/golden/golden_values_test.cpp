// Pinned physics: small cases of every contact law and every scene type whose results
// are stored, bit for bit, in golden_values.json. Any change of the physics — a force
// law, the integrator, the packing, a scene's set-up — changes some of them and fails
// here, even when it is deterministic across threads (which the determinism suite
// checks, but which cannot see a change that every thread count makes alike).
//
// A change that is meant to alter results re-pins them on purpose:
//   TBMDEM_WRITE_GOLDEN=1 build/bin/golden_tests
// rewrites tests/golden/golden_values.json; the commit that changes it says why.
//
// The bits belong to one compiler and instruction set (FMA contraction, DESIGN.md);
// the file records the compiler it was pinned with and the cases are skipped, by
// name, under another one.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "common/small_cutting_scene.hpp"
#include "tbmdem/engine/simulation.hpp"
#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/scenes/benchmark_scene.hpp"
#include "tbmdem/scenes/brazilian_disc.hpp"
#include "tbmdem/scenes/disc_indentation.hpp"
#include "tbmdem/scenes/linear_cutting.hpp"
#include "tbmdem/scenes/triaxial_compression.hpp"
#include "tbmdem/scenes/uniaxial_compression.hpp"

namespace golden_values_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using Record = std::map<std::string, std::string>;  ///< value name → exact text (hex float, integer, hash)

namespace {

const std::string kGoldenFile = std::string(TBMDEM_SOURCE_DIR) + "/tests/golden/golden_values.json";

std::string exact(double v) {  // hexadecimal floating point: every bit, round-trips
  char text[64];
  std::snprintf(text, sizeof text, "%a", v);
  return text;
}
std::string exact(std::uint64_t v) { return std::to_string(v); }
std::string hash_text(std::uint64_t h) {
  char text[32];
  std::snprintf(text, sizeof text, "%016" PRIx64, h);
  return text;
}

// ---- the laws, with micro-parameters of the benchmark granite's order ----

LawParameters common_parameters() {
  return {{"youngs_modulus_Pa", 60e9}, {"stiffness_ratio", 0.3}, {"tensile_strength_Pa", 40e6},
          {"shear_strength_Pa", 80e6}, {"friction", 0.879},      {"damping_ratio", 0.05}};
}
ContactLawPtr law_named(const std::string& name) {
  LawParameters p = common_parameters();
  if (name == "mohr-coulomb") p["bond_friction_coefficient"] = 0.6;
  if (name == "parallel-bond-rolling") {
    p["rolling_friction"] = 0.3;
    return make_contact_law("parallel-bond", p);
  }
  if (name == "flat-joint") {  // 2 × 4 elements, a fifth of the joints installed unbonded
    p["bond_friction_coefficient"] = 0.5;
    p["joint_elements_radial"] = 2;
    p["joint_elements_around"] = 4;
    p["bonded_fraction"] = 0.8;
  }
  if (name == "frictional")
    p = {{"youngs_modulus_Pa", 60e9}, {"stiffness_ratio", 0.3}, {"friction", 0.879}, {"damping_ratio", 0.05}};
  return make_contact_law(name, p);
}
const char* const kBondedLaws[] = {"elastic-brittle", "mohr-coulomb", "parallel-bond", "parallel-bond-rolling",
                                   "flat-joint"};

LabMaterial lab_material(const std::string& law) {
  LabMaterial m;
  m.law = law_named(law);
  m.assembly.radii = {2e-3, 0.1};
  m.local_damping = 0.7;
  return m;
}

// ---- the cases ----

/// Two spheres, bonded (or touching), without damping: stretched, sheared, bent and
/// twisted at once within the bond's strength for 600 steps (`elastic`), or sheared
/// under compression past its strength and then sliding (`breaking`, where the laws'
/// strength criteria differ).
Record bond_pair(const std::string& law, bool breaking) {
  constexpr double r = 1e-3, density = 2650.0;
  std::vector<SphereSpec> s(2);
  s[0].position = {0, 0, 0};
  s[1].position = {2 * r - (law == "frictional" ? 1e-6 : 0.0), 0, 0};
  for (auto& p : s) p.radius = r, p.density = density;
  if (breaking) {
    s[1].velocity = {-3.0, 40.0, 0.0};  // m/s: pressed together while sheared past τ_b
  } else {
    s[1].velocity = {0.5, 0.8, -0.3};
    s[1].spin = {2e3, -1e3, 1.5e3};  // rad/s
    s[0].spin = {-1e3, 5e2, 0.0};
  }
  SimulationOptions options;
  options.time_step = 2e-8;  // s, about Δt_crit / 25
  Simulation sim(s, law_named(law), options);
  Record rec;
  if (law != "frictional") rec["bonds"] = exact(std::uint64_t(sim.bond_pairs_within(1.01)));
  sim.run(300);
  rec["force_x_300"] = exact(sim.force(1).x());
  rec["force_y_300"] = exact(sim.force(1).y());
  rec["torque_x_300"] = exact(sim.torque(1).x());
  rec["torque_z_300"] = exact(sim.torque(1).z());
  sim.run(300);
  rec["position_x"] = exact(sim.position(1).x());
  rec["velocity_y"] = exact(sim.velocity(1).y());
  rec["spin_x"] = exact(sim.spin(1).x());
  rec["broken"] = exact(std::uint64_t(sim.bond_counts().broken()));
  rec["state_hash"] = hash_text(sim.state_hash());
  return rec;
}

Record ucs(const std::string& law) {
  UniaxialTestOptions o;
  o.shape.particles_across = 6;
  o.loading.strain_rate = 2.0;
  tbb::task_arena arena(2);
  const auto u = run_uniaxial_compression_test(lab_material(law), o, &arena);
  return {{"ucs_Pa", exact(u.ucs)},
          {"youngs_modulus_Pa", exact(u.youngs_modulus)},
          {"poisson_ratio", exact(u.poisson_ratio)},
          {"broken_tension", exact(std::uint64_t(u.broken_tension))},
          {"broken_shear", exact(std::uint64_t(u.broken_shear))},
          {"particles", exact(std::uint64_t(u.particles))},
          {"steps", exact(std::uint64_t(u.steps))}};
}

Record brazilian(const std::string& law) {
  BrazilianTestOptions o;
  o.shape.particles_across = 6;
  o.loading.strain_rate = 2.0;
  tbb::task_arena arena(2);
  const auto b = run_brazilian_test(lab_material(law), o, &arena);
  return {{"bts_Pa", exact(b.bts)},
          {"peak_load_N", exact(b.peak_load)},
          {"broken_tension", exact(std::uint64_t(b.broken_tension))},
          {"particles", exact(std::uint64_t(b.particles))}};
}

Record triaxial(const std::string& law) {
  TriaxialTestOptions o;
  o.shape.particles_across = 6;
  o.confining_stress = 5e6;
  o.strain_rate = 2.0;
  tbb::task_arena arena(2);
  const auto t = run_triaxial_test(lab_material(law), o, &arena);
  return {{"peak_axial_stress_Pa", exact(t.peak_axial_stress)},
          {"lateral_stress_at_peak_Pa", exact(t.lateral_stress_at_peak)},
          {"deviatoric_modulus_Pa", exact(t.deviatoric_modulus)},
          {"steps", exact(std::uint64_t(t.steps))}};
}

LinearCuttingOptions small_cut_scene() {
  LinearCuttingOptions o;
  o.spacing = 0.03;
  o.penetration = 0.004;
  o.speed = 10.0;
  o.margins.steady_length = 0.03;
  o.margins.side = 0.02;
  o.margins.below = 0.03;
  return o;
}

/// The linear cutting test's two passes on a block of a few hundred 3 mm spheres.
Record cut(const std::string& law) {
  LabMaterial m = tbmdem::test::small_scene_rock();  // granite-initial for elastic-brittle, else law_named
  if (law != "elastic-brittle") m.law = law_named(law);
  tbb::task_arena arena(2);
  const auto r = run_linear_cutting_test(m, tbmdem::test::small_cutter(), small_cut_scene(), &arena);
  return {{"pass1_normal_N", exact(r.pass1.normal.mean)}, {"pass1_rolling_N", exact(r.pass1.rolling.mean)},
          {"pass2_normal_N", exact(r.pass2.normal.mean)}, {"pass2_rolling_N", exact(r.pass2.rolling.mean)},
          {"pass2_side_N", exact(r.pass2.side.mean)},     {"steps", exact(std::uint64_t(r.steps))},
          {"state_hash", hash_text(r.state_hash)}};
}

Record indentation(const std::string& law) {
  DiscIndentationOptions o;
  o.scene = small_cut_scene();
  o.speed = 0.5;
  LabMaterial m = tbmdem::test::small_scene_rock();
  if (law != "elastic-brittle") m.law = law_named(law);
  tbb::task_arena arena(2);
  const auto d = run_disc_indentation(m, tbmdem::test::small_cutter(), o, &arena);
  return {{"force_at_depth_N", exact(d.force_at_depth)},
          {"peak_force_N", exact(d.peak_force)},
          {"broken_bonds", exact(std::uint64_t(d.broken_bonds))},
          {"steps", exact(std::uint64_t(d.steps))}};
}

/// `tbm bench`'s scene (bonded block, top layer pressed down) with 1,500 spheres, 1,500 steps.
Record bench(const std::string& law) {
  tbb::task_arena arena(2);
  BenchmarkSceneOptions options;
  options.particles = 1500;
  options.platen_speed = 1.0;
  options.law = law_named(law);
  BenchmarkScene scene;
  arena.execute([&] { scene = build_benchmark_scene(options); });
  scene.simulation->run(1500, arena);
  const auto counts = scene.simulation->bond_counts();
  return {{"bonds", exact(std::uint64_t(scene.bonds))},
          {"broken_tension", exact(std::uint64_t(counts.broken_tension))},
          {"broken_shear", exact(std::uint64_t(counts.broken_shear))},
          {"state_hash", hash_text(scene.simulation->state_hash())}};
}

// ---- the file ----

nlohmann::json read_golden() {
  std::ifstream in(kGoldenFile);
  if (!in) return nlohmann::json::object();
  return nlohmann::json::parse(in);
}

bool writing() {
  const char* w = std::getenv("TBMDEM_WRITE_GOLDEN");
  return w && std::string(w) == "1";
}

/// Compares a case's record with the pinned one, or stores it when re-pinning.
void check(const std::string& name, const Record& computed) {
  static nlohmann::json golden = read_golden();
  if (writing()) {
    golden["compiler"] = __VERSION__;
    golden["cases"][name] = computed;
    std::ofstream(kGoldenFile) << golden.dump(2) << '\n';
    std::printf("re-pinned %s in %s\n", name.c_str(), kGoldenFile.c_str());
    return;
  }
  ASSERT_TRUE(golden.contains("cases")) << kGoldenFile << " is missing or has no cases";
  if (golden.value("compiler", std::string()) != __VERSION__)
    GTEST_SKIP() << "pinned with compiler " << golden.value("compiler", std::string("?")) << ", built with "
                 << __VERSION__ << ": the bits of another compiler differ";
  ASSERT_TRUE(golden["cases"].contains(name)) << name << " is not pinned: run with TBMDEM_WRITE_GOLDEN=1";
  const Record pinned = golden["cases"][name].get<Record>();
  EXPECT_EQ(pinned.size(), computed.size()) << name << ": another set of values than pinned";
  for (const auto& [key, value] : computed) {
    const auto it = pinned.find(key);
    ASSERT_NE(it, pinned.end()) << name << "." << key << " is not pinned";
    EXPECT_EQ(value, it->second) << name << "." << key << " changed";
  }
}

}  // namespace

TEST(GoldenValues, BondPairOfEveryLaw) {
  for (const char* law : kBondedLaws) {
    check(std::string("bond_pair_elastic/") + law, bond_pair(law, false));
    const Record broken = bond_pair(law, true);
    EXPECT_EQ(broken.at("broken"), "1") << law << ": the breaking case must break its bond";
    check(std::string("bond_pair_breaking/") + law, broken);
  }
  check("bond_pair_elastic/frictional", bond_pair("frictional", false));
  check("bond_pair_breaking/frictional", bond_pair("frictional", true));
}

TEST(GoldenValues, UniaxialCompressionOfEveryBondedLaw) {
  for (const char* law : kBondedLaws) check(std::string("ucs/") + law, ucs(law));
}

TEST(GoldenValues, BrazilianOfEveryBondedLaw) {
  for (const char* law : kBondedLaws) check(std::string("brazilian/") + law, brazilian(law));
}

TEST(GoldenValues, TriaxialOfTheElasticBrittleAndParallelBondLaws) {
  for (const char* law : {"elastic-brittle", "parallel-bond"}) check(std::string("triaxial/") + law, triaxial(law));
}

TEST(GoldenValues, SmallCutOfEveryLaw) {
  for (const char* law : {"elastic-brittle", "mohr-coulomb", "parallel-bond", "flat-joint", "frictional"})
    check(std::string("cut/") + law, cut(law));
}

TEST(GoldenValues, SmallIndentation) { check("indentation/elastic-brittle", indentation("elastic-brittle")); }

TEST(GoldenValues, BenchSceneOfEveryBondedLaw) {
  for (const char* law : kBondedLaws) check(std::string("bench/") + law, bench(law));
}

}  // namespace golden_values_test

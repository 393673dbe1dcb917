// The disc pressed straight into the cutting block (small scene, seconds): on rock that
// cannot break, linear elasticity (the force at a depth ∝ every stiffness, the force
// rising with the depth); on breakable rock, damage under the tip; the same run on one
// and two threads; bad options refused by name.
#include "tbmdem/scenes/disc_indentation.hpp"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "common/small_cutting_scene.hpp"
#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/models/validation.hpp"

using namespace tbmdem::dem;
using tbmdem::test::small_cutter;

namespace {
constexpr double kNeverBreaks = 1e15;  // Pa: bonds that never break

LabMaterial indented_rock(double bond_modulus, double strength) {
  LabMaterial m;
  m.law = make_elastic_brittle_law({bond_modulus, 0.19, strength, 2.0 * strength}, {bond_modulus, 0.19, 0.879}, {0.05});
  m.assembly.radii = {3e-3, 0.1};
  m.local_damping = 0.7;
  return m;
}

DiscIndentationOptions indentation_options(double depth, double cutter_modulus) {
  DiscIndentationOptions o;
  o.scene.spacing = 0.03;
  o.scene.penetration = depth;
  o.scene.margins.steady_length = 0.03;
  o.scene.margins.side = 0.02;
  o.scene.margins.below = 0.03;
  o.scene.gravity = false;  // gravity would add a load that does not scale with the stiffness
  o.scene.cutter_youngs_modulus = cutter_modulus;
  o.speed = 0.5;
  return o;
}

DiscIndentationResult indent(const LabMaterial& m, const DiscIndentationOptions& o, int threads = 2) {
  tbb::task_arena arena(threads);
  return run_disc_indentation(m, small_cutter(), o, &arena);
}
}  // namespace

// Elastic rock and an elastic disc, every stiffness doubled: at the same depth the
// force doubles (quasi-static, so the dynamics' share must be small: a slow disc and
// the lab tests' damping). The depth counts from the top face z = 0, as the cut's p
// does; sphere caps stand up to a radius above it, so the disc is already well in.
TEST(DiscIndentation, ElasticForceScalesWithEveryStiffness) {
  const auto soft = indent(indented_rock(40e9, kNeverBreaks), indentation_options(1e-3, 40e9));
  const auto stiff = indent(indented_rock(80e9, kNeverBreaks), indentation_options(1e-3, 80e9));
  EXPECT_EQ(soft.broken_bonds, 0u);
  ASSERT_GT(soft.force_at_depth, 100.0);  // N: the disc is well into the rock
  EXPECT_NEAR(stiff.force_at_depth / soft.force_at_depth, 2.0, 0.1);
  EXPECT_GT(soft.curve.back().contacts, 1u);
  EXPECT_GT(soft.mean_pressure, 0.0);
}

// Breakable granite under the tip: bonds break, most of them in the cutting band.
TEST(DiscIndentation, BreakableRockIsDamagedUnderTheTip) {
  const auto r = indent(indented_rock(tbmdem::test::kSmallSceneBondModulus, tbmdem::test::kSmallSceneBondStrength),
                        indentation_options(3e-3, 0.0));
  EXPECT_GT(r.broken_bonds, 10u);
  EXPECT_LT(r.broken_bonds_outside_band, r.broken_bonds);
  EXPECT_GT(r.peak_force, r.force_at_depth * 0.999);
}

TEST(DiscIndentation, OneAndTwoThreadsGiveTheSameRun) {
  const LabMaterial m = indented_rock(tbmdem::test::kSmallSceneBondModulus, tbmdem::test::kSmallSceneBondStrength);
  const auto one = indent(m, indentation_options(2e-3, 0.0), 1);
  const auto two = indent(m, indentation_options(2e-3, 0.0), 2);
  EXPECT_EQ(one.steps, two.steps);
  EXPECT_EQ(one.force_at_depth, two.force_at_depth);
  EXPECT_EQ(one.broken_bonds, two.broken_bonds);
}

TEST(DiscIndentation, BadOptionsAreRefusedByName) {
  DiscIndentationOptions o = indentation_options(2e-3, 0.0);
  o.speed = 0.0;
  try {
    o.validate(small_cutter());
    FAIL() << "a disc that does not move was accepted";
  } catch (const tbmdem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("indentation speed (m/s) = 0 is not allowed"), std::string::npos) << e.what();
  }
}

// Bond breakage at the strength, at the first step that reaches it and never
// before (paper eqs. 14–15, deferred breakage: DESIGN.md "Physics").
#include <gtest/gtest.h>

#include <cmath>

#include "test_scenes.hpp"

namespace bond_breakage_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using namespace tbmdem::dem::test;

namespace {
constexpr double kRadius = 1e-3, kEc = 50e9, kRatio = 0.3;
constexpr double kStrength = 10e6;  // Pa: the strength under test (σ_b or τ_b)
constexpr double kSpeed = 1.0;      // m/s, prescribed sliding speed
// The threshold falls half-way between two steps, so that the expected step does
// not hinge on the last bit of any product.
constexpr double kStepsToThreshold = 3000.5;

double area() { return kPi * kRadius * kRadius; }
double bond_length() { return 2 * kRadius; }
}  // namespace

// Closed form. Spheres i and j are prescribed to separate along the bond at ±V, so
// at step n (positions after n steps of Δt) the stretch is d(n) − L0 = 2V·nΔt and
// F_n(n) = k_n·2VnΔt with k_n = E_c A/L0. The bond breaks at the first step with
// F_n ≥ R_n = σ_b A, i.e. n_b = ⌈R_n/(2 k_n V Δt)⌉; Δt is chosen so that this
// ratio is 3000.5, hence n_b = 3001. The break is recorded with step n_b (the step
// counter before it advances), mode Tension; after step n_b − 1 the bond is intact,
// and in step n_b the bond force still acts (breakage is applied before step n_b + 1,
// whose force is then zero: an unbonded pair with a gap carries nothing).
TEST(BondBreakage, TensionBreaksAtFirstStepWhereNormalForceReachesStrength) {
  const double kn = normal_stiffness(kEc, kRadius, bond_length());
  const double rn = kStrength * area();
  const double dt = rn / (2.0 * kn * kSpeed * kStepsToThreshold);
  const std::uint64_t expected = std::uint64_t(std::ceil(rn / (2.0 * kn * kSpeed * dt)));
  ASSERT_EQ(expected, 3001u);

  std::vector<SphereSpec> spheres = {
      make_sphere({0, 0, 0}, kRadius, kRockDensity, Motion::Prescribed, {-kSpeed, 0, 0}),
      make_sphere({2 * kRadius, 0, 0}, kRadius, kRockDensity, Motion::Prescribed, {kSpeed, 0, 0})};
  SimulationOptions options;
  options.time_step = dt;
  const auto law = make_elastic_brittle_law({kEc, kRatio, kStrength, kUnbreakable}, {kEc, kRatio, 0.5}, {0.0});
  Simulation sim(spheres, law, options);
  ASSERT_EQ(sim.bond_pairs_within(1.01), 1u);

  sim.run(expected);  // steps 0 … n_b − 1
  EXPECT_EQ(sim.bond_counts().intact, 1u);
  EXPECT_TRUE(sim.broken_bonds().empty());
  const double f_before = sim.force(0).x();  // tension pulls sphere i towards j (+x)
  EXPECT_LT(f_before, rn);
  EXPECT_NEAR(f_before / (kn * 2.0 * kSpeed * dt * double(expected - 1)), 1.0, 1e-6);

  sim.run(1);  // step n_b
  ASSERT_EQ(sim.broken_bonds().size(), 1u);
  const BrokenBond& b = sim.broken_bonds()[0];
  EXPECT_EQ(b.step, expected);
  EXPECT_EQ(b.mode, BreakMode::Tension);
  EXPECT_NEAR(b.time, double(expected) * dt, 1e-9 * dt * double(expected));
  EXPECT_GE(sim.force(0).x(), rn);  // the breaking step's forces still include the bond
  EXPECT_NEAR(b.position.x(), 0.5 * (sim.position(0).x() + sim.position(1).x()), 1e-12);
  const BondCounts counts = sim.bond_counts();
  EXPECT_EQ(counts.intact, 0u);
  EXPECT_EQ(counts.broken_tension, 1u);
  EXPECT_EQ(counts.broken_shear, 0u);

  sim.run(1);  // step n_b + 1: the bond is gone, the spheres do not touch
  EXPECT_EQ(sim.force(0).norm(), 0.0);
  EXPECT_EQ(sim.broken_bonds().size(), 1u);
}

// Closed form. Sphere i is fixed, sphere j slides past it at V along y (prescribed,
// no spin). The tangential relative displacement of the contact surfaces after n
// steps is the slide nVΔt (projected on the tangent plane, which turns by
// θ = y/2r ≤ 7e-4 rad: a change of θ²/6 < 1e-7 relative), so F_t(n) = k_t·nVΔt with
// k_t = (k_t/k_n)·E_c A/L0. The bond breaks at the first step with |F_t| ≥ R_t = τ_b A:
// n_b = ⌈R_t/(k_t V Δt)⌉ = 3001 by the choice of Δt; mode Shear, intact at n_b − 1.
// The normal force stays far below R_n (stretch ≈ y²/4r, and σ_b is unreachable).
//
// This pins the first step of a new bond: the spheres' velocity v(−½) moved them
// before the bond existed, so the tangential spring starts at zero (PairList::fresh);
// without that the bond broke one step early, at 3000.
TEST(BondBreakage, ShearBreaksAtFirstStepWhereTangentialForceReachesStrength) {
  const double kt = kRatio * normal_stiffness(kEc, kRadius, bond_length());
  const double rt = kStrength * area();
  const double dt = rt / (kt * kSpeed * kStepsToThreshold);
  const std::uint64_t expected = std::uint64_t(std::ceil(rt / (kt * kSpeed * dt)));
  ASSERT_EQ(expected, 3001u);

  std::vector<SphereSpec> spheres = {
      make_sphere({0, 0, 0}, kRadius, kRockDensity, Motion::Fixed),
      make_sphere({2 * kRadius, 0, 0}, kRadius, kRockDensity, Motion::Prescribed, {0, kSpeed, 0})};
  SimulationOptions options;
  options.time_step = dt;
  const auto law = make_elastic_brittle_law({kEc, kRatio, kUnbreakable, kStrength}, {kEc, kRatio, 0.5}, {0.0});
  Simulation sim(spheres, law, options);
  ASSERT_EQ(sim.bond_pairs_within(1.01), 1u);

  sim.run(1);  // step 0: nothing has moved, a stress-free bond carries no force
  EXPECT_EQ(sim.force(0).norm(), 0.0);
  sim.run(expected - 1);  // steps 1 … n_b − 1
  EXPECT_EQ(sim.bond_counts().intact, 1u);
  EXPECT_TRUE(sim.broken_bonds().empty());
  // |F_t| on i: the torque on i is a n × F_t with a = r.
  const double ft_before = sim.torque(0).norm() / kRadius;
  EXPECT_LT(ft_before, rt);
  EXPECT_NEAR(ft_before / (kt * kSpeed * dt * double(expected - 1)), 1.0, 1e-6);

  sim.run(1);  // step n_b
  ASSERT_EQ(sim.broken_bonds().size(), 1u);
  EXPECT_EQ(sim.broken_bonds()[0].step, expected);
  EXPECT_EQ(sim.broken_bonds()[0].mode, BreakMode::Shear);
  EXPECT_EQ(sim.bond_counts().broken_shear, 1u);
  EXPECT_EQ(sim.bond_counts().broken_tension, 0u);
}

// The same shear scene, checked against the engine's own force history instead of
// the kinematics: the bond breaks in the first step whose |F_t| (read from the
// torque on i, |T| = r|F_t|) reaches R_t, never in a step below it, mode Shear —
// and that step is within one step of the kinematic n_b above (3000 or 3001), so
// the spring grows at k_t·VΔt per step as the closed form says.
TEST(BondBreakage, ShearBreaksInTheStepItsTangentialForceFirstReachesStrength) {
  const double kt = kRatio * normal_stiffness(kEc, kRadius, bond_length());
  const double rt = kStrength * area();
  const double dt = rt / (kt * kSpeed * kStepsToThreshold);

  std::vector<SphereSpec> spheres = {
      make_sphere({0, 0, 0}, kRadius, kRockDensity, Motion::Fixed),
      make_sphere({2 * kRadius, 0, 0}, kRadius, kRockDensity, Motion::Prescribed, {0, kSpeed, 0})};
  SimulationOptions options;
  options.time_step = dt;
  const auto law = make_elastic_brittle_law({kEc, kRatio, kUnbreakable, kStrength}, {kEc, kRatio, 0.5}, {0.0});
  Simulation sim(spheres, law, options);
  ASSERT_EQ(sim.bond_pairs_within(1.01), 1u);

  double previous_ft = -1.0;
  std::uint64_t first_reaching = 0;
  for (std::uint64_t n = 0; n < 4000 && sim.broken_bonds().empty(); ++n) {
    sim.run(1);
    const double ft = sim.torque(0).norm() / kRadius;
    if (ft >= rt && first_reaching == 0) first_reaching = n;
    if (sim.broken_bonds().empty()) {
      EXPECT_LT(ft, rt) << "step " << n << ": the force reached R_t but the bond held";
    }
    // The spring grows by k_t·VΔt per step (to the θ²/6 of the turning tangent).
    if (previous_ft >= 0.0) {
      EXPECT_NEAR((ft - previous_ft) / (kt * kSpeed * dt), 1.0, 1e-6) << "step " << n;
    }
    previous_ft = ft;
  }
  ASSERT_EQ(sim.broken_bonds().size(), 1u);
  const BrokenBond& b = sim.broken_bonds()[0];
  EXPECT_EQ(b.step, first_reaching);
  EXPECT_EQ(b.mode, BreakMode::Shear);
  EXPECT_GE(b.step, 3000u);
  EXPECT_LE(b.step, 3001u);
  EXPECT_EQ(sim.bond_counts().broken_shear, 1u);
  EXPECT_EQ(sim.bond_counts().broken_tension, 0u);
}

}  // namespace bond_breakage_test

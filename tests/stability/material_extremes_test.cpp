// Micro-parameters at the ends of their ranges: k_t/k_n at 0 and 1,
// friction 0 and 10, and a packing that starts with 10 % overlaps. Each scene checks
// a physical law (energy conservation or balance, Coulomb's limit, rolling) rather
// than only "no crash".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/test_scenes.hpp"
#include "tbmdem/engine/boundary.hpp"

namespace material_extremes_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using namespace tbmdem::dem::test;

namespace {

constexpr double kRadius = 1e-3;   // m
constexpr double kEc = 50e9;       // Pa
constexpr double kGravity = 9.81;  // m/s²

/// Undamped bonded block moving at random: relative change of its total energy over `steps`.
double bonded_block_energy_drift(double stiffness_ratio, std::size_t steps) {
  std::vector<SphereSpec> spheres = make_spheres(cube_packing(60, kRadius), kRockDensity);
  randomize_motion(spheres, 0.01);
  Simulation sim(spheres, unbreakable_bond_law(kEc, stiffness_ratio), {});
  sim.bond_pairs_within(1.05);
  sim.run(1);
  const double e0 = sim.energy().total();
  double worst = 0.0;
  for (std::size_t done = 1; done < steps; done += 1000) {
    sim.run(1000);
    worst = std::max(worst, std::abs(sim.energy().total() / e0 - 1.0));
  }
  return worst;
}

}  // namespace

// k_t/k_n = 0 (bonds with no shear stiffness: spheres may roll and slide freely
// about each other) and 1 (shear as stiff as tension): the critical-step estimate
// covers both modes, and the undamped block conserves its energy within 1 %.
TEST(MaterialExtremes, StiffnessRatioZeroAndOneConserveEnergy) {
  for (double ratio : {0.0, 1.0}) {
    const double drift = bonded_block_energy_drift(ratio, 20000);
    std::printf("k_t/k_n = %.0f: worst relative energy change over 20000 steps %.3g\n", ratio, drift);
    EXPECT_LT(drift, 0.01) << "k_t/k_n = " << ratio;
  }
}

// k_t/k_n = 0: a bond sheared sideways carries no tangential force, only the normal
// one along the line of centres (closed form: F ∥ n).
TEST(MaterialExtremes, ZeroStiffnessRatioBondCarriesNoShearForce) {
  std::vector<SphereSpec> spheres = {
      make_sphere({0, 0, 0}, kRadius, kRockDensity, Motion::Fixed),
      make_sphere({2 * kRadius, 0, 0}, kRadius, kRockDensity, Motion::Free, {0, 0.01, 0})};
  Simulation sim(spheres, unbreakable_bond_law(kEc, 0.0), {});
  ASSERT_EQ(sim.bond_pairs_within(1.05), 1u);
  sim.run(200);
  // force() is that of x(n) = x(n+1) − Δt·v(n+½): the axis there.
  const Eigen::Vector3d x1 = sim.position(1) - sim.time_step() * sim.velocity(1);
  const Eigen::Vector3d n = (x1 - sim.position(0)).normalized();
  const Eigen::Vector3d f = sim.force(1);
  ASSERT_GT(f.norm(), 0.0);  // the bond stretched as the sphere swung out
  EXPECT_LT((f - f.dot(n) * n).norm(), 1e-9 * f.norm()) << "force " << f.transpose() << ", axis " << n.transpose();
  EXPECT_LT(sim.torque(1).norm(), 1e-15);
}

// A sphere launched along a floor at v0 without spin (closed forms, see
// wall_friction_test.cpp). With μ = 0 nothing slows it or spins it up. With μ = 10
// the slip ends almost at once (t_s = 2 v0/(7 μ g) = 3 ms) and the sphere rolls: its
// angular momentum about the contact point, m v d + I ω (d = r − δ), is conserved
// whatever the contact does (the friction force acts at that point), so the rolling
// speed is v = v0 m d²/(m d² + I) ≈ 5/7 v0. The contact's tangential spring then
// rocks the sphere about the rolling state (it has no tangential damping): checked
// are the conserved momentum at every step and v, ω d averaged over the last 1000
// steps (≈ 14 rocking periods).
TEST(MaterialExtremes, FrictionZeroSlidesForeverAndFrictionTenRollsAtFiveSevenths) {
  constexpr double kSoft = 1e6, kV0 = 1.0, kR = 0.01;
  for (double mu : {0.0, 10.0}) {
    const auto law = make_frictional_contact_law({kSoft, 0.3, mu}, {0.2});
    SimulationOptions options;
    options.gravity = {0, 0, -kGravity};
    options.time_step = 5e-5;
    const double m = sphere_mass(kR), inertia = sphere_inertia(kR);
    const double overlap = m * kGravity / normal_stiffness(kSoft, kR, kR), d = kR - overlap;
    Simulation sim({make_sphere({0, 0, kR - overlap}, kR, kRockDensity, Motion::Free, {kV0, 0, 0})}, law, options);
    sim.add_boundary(std::make_unique<PlanarWall>("floor", law, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()));
    const double momentum0 = m * kV0 * d;
    double worst = 0.0, v_mean = 0.0, roll_mean = 0.0;
    for (int k = 0; k < 4000; ++k) {  // 0.2 s
      sim.run(1);
      const double momentum = m * sim.velocity(0).x() * d + inertia * sim.spin(0).y();
      worst = std::max(worst, std::abs(momentum / momentum0 - 1.0));
      if (k >= 3000) v_mean += sim.velocity(0).x() / 1000.0, roll_mean += sim.spin(0).y() * d / 1000.0;
    }
    std::printf("mu = %g: mean v = %.6f m/s, mean omega d = %.6f m/s (5/7 v0 = %.6f), worst momentum change %.2g\n", mu,
                v_mean, roll_mean, 5.0 / 7.0 * kV0, worst);
    EXPECT_LT(worst, 1e-6);
    if (mu == 0.0) {
      EXPECT_NEAR(sim.velocity(0).x(), kV0, 1e-9);
      EXPECT_LT(sim.spin(0).norm(), 1e-9);
      EXPECT_EQ(sim.energy().friction_dissipated, 0.0);  // nothing slid against a force
    } else {
      const double rolling = kV0 * m * d * d / (m * d * d + inertia);
      EXPECT_NEAR(v_mean / rolling, 1.0, 5e-3);     // measured +0.12 %: the rocking does not average out exactly
      EXPECT_NEAR(roll_mean / rolling, 1.0, 5e-3);  // measured −0.37 %
    }
  }
}

// Unbonded spheres poured into a box with μ = 0 and μ = 10 (spheres and walls):
// the heap settles (kinetic energy under 1e-3 of the potential energy released within
// 200,000 steps, checked every 10,000: when a heap comes to rest is chaotic — after
// 60,000 steps the frictionless heap measured 8.6e-4 in Release and the μ = 10 heap
// 1e-7 in Release but 2.7e-3 in the -O1 sanitizer build, whose rounding differs) and
// the energy budget closes — what gravity released is stored, dissipated or still moving —
// within 5 % of it (measured 3.4 % and 2.7 %: the damping is booked at first order
// in Δt). Before the slip energy was booked as μN × slip, the frictionless heap
// "dissipated" ten times what gravity released.
TEST(MaterialExtremes, UnbondedHeapSettlesAndItsEnergyBalanceClosesAtFrictionZeroAndTen) {
  for (double mu : {0.0, 10.0}) {
    std::vector<SphereSpec> spheres = make_spheres(cube_packing(60, kRadius), kRockDensity);
    double side = 0.0;
    for (auto& s : spheres) {
      s.position.z() += 0.5 * kRadius;  // a little above the floor
      side = std::max(side, s.position.x() + s.radius);
    }
    const auto law = make_frictional_contact_law({1e8, 0.5, mu}, {0.3});
    SimulationOptions options;
    options.gravity = {0, 0, -kGravity};
    options.local_damping = 0.3;
    Simulation sim(spheres, law, options);
    sim.add_boundary(std::make_unique<PlanarWall>("floor", law, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()));
    for (int axis = 0; axis < 2; ++axis) {
      const Eigen::Vector3d n = Eigen::Vector3d::Unit(axis);
      sim.add_boundary(std::make_unique<PlanarWall>("low", law, Eigen::Vector3d::Zero(), n));
      sim.add_boundary(std::make_unique<PlanarWall>("high", law, side * n, -n));
    }
    sim.run(1);
    const double e0 = sim.energy().total(), g0 = sim.energy().gravity_potential;
    int steps = 0;
    auto settled = [&] { return sim.energy().kinetic < 1e-3 * (g0 - sim.energy().gravity_potential); };
    while (steps < 60000 || (steps < 200000 && !settled())) {
      sim.run(10000);
      steps += 10000;
    }
    const EnergyBudget& e = sim.energy();
    const double released = g0 - e.gravity_potential;
    std::printf("mu = %g: %d steps, released %.4g J, kinetic %.3g J, dissipated %.4g J, balance error %.3g J\n", mu,
                steps, released, e.kinetic, e.dissipated(), e.total() - e0);
    ASSERT_GT(released, 0.0);
    EXPECT_LT(e.kinetic, 1e-3 * released);
    EXPECT_LT(std::abs(e.total() - e0), 0.05 * released);
    for (std::size_t k = 0; k < sim.size(); ++k) EXPECT_GT(sim.position(k).z(), 0.5 * kRadius);  // none fell through
  }
}

// A packing whose spheres start 10 % too large (overlaps of up to a tenth of the
// radius sum) inside a box: the overlaps push the spheres apart, the contacts'
// released energy is bounded by what was stored (the budget closes within 1 %),
// and the box settles: at the end the kinetic energy is below 1e-4 of the start's
// elastic energy and every sphere is inside the box.
TEST(MaterialExtremes, TenPercentInitialOverlapsSettleWithBoundedEnergy) {
  const Packing packing = cube_packing(60, kRadius);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (std::size_t k = 0; k < packing.size(); ++k) {
    lo = lo.cwiseMin(packing.centres[k] - Eigen::Vector3d::Constant(packing.radii[k]));
    hi = hi.cwiseMax(packing.centres[k] + Eigen::Vector3d::Constant(packing.radii[k]));
  }
  std::vector<SphereSpec> spheres = make_spheres(packing, kRockDensity);
  for (auto& s : spheres) s.radius *= 1.1;
  const auto law = make_frictional_contact_law({kEc, 0.4, 0.5}, {0.2});
  SimulationOptions options;
  options.local_damping = 0.7;
  Simulation sim(spheres, law, options);
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d n = Eigen::Vector3d::Unit(axis);
    sim.add_boundary(std::make_unique<PlanarWall>("low", law, lo, n));
    sim.add_boundary(std::make_unique<PlanarWall>("high", law, hi, -n));
  }
  sim.run(1);
  const double stored = sim.energy().elastic, e0 = sim.energy().total();
  ASSERT_GT(stored, 0.0);
  double peak_kinetic = 0.0;
  for (int chunk = 0; chunk < 200; ++chunk) {  // the energy every 100 steps
    sim.run(100);
    peak_kinetic = std::max(peak_kinetic, sim.energy().kinetic);
    EXPECT_LT(sim.energy().mechanical(), 1.01 * stored) << "at step " << sim.step();
  }
  const EnergyBudget& e = sim.energy();
  std::printf("stored %.4g J; peak kinetic %.3g J; at the end kinetic %.3g J, elastic %.4g J; balance error %.3g J\n",
              stored, peak_kinetic, e.kinetic, e.elastic, e.total() - e0);
  EXPECT_LT(std::abs(e.total() - e0), 0.01 * stored);
  EXPECT_LT(e.kinetic, 1e-4 * stored);
  for (std::size_t k = 0; k < sim.size(); ++k) {
    const Eigen::Vector3d x = sim.position(k);
    EXPECT_TRUE(((x - lo).array() > 0.0).all() && ((hi - x).array() > 0.0).all()) << "sphere " << k;
  }
}

}  // namespace material_extremes_test

// Energy bookkeeping of a bonded block against its conservation laws.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "test_scenes.hpp"

namespace energy_conservation_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using namespace tbmdem::dem::test;

namespace {
constexpr double kRadius = 1e-3, kEc = 50e9, kRatio = 0.3;
constexpr std::size_t kSpheres = 500;
constexpr double kSpeed = 0.05;  // m/s: strains ~1e-5, rotations of pairs ~1e-5 rad
constexpr std::size_t kChunk = 100;

/// A bonded cube of ~500 spheres, no walls, no gravity, random velocities and spins.
std::unique_ptr<Simulation> thermal_block(double damping_ratio) {
  std::vector<SphereSpec> spheres = make_spheres(cube_packing(kSpheres, kRadius), kRockDensity);
  randomize_motion(spheres, kSpeed);
  auto sim = std::make_unique<Simulation>(spheres, unbreakable_bond_law(kEc, kRatio, 0.5, damping_ratio));
  const std::size_t bonds = sim->bond_pairs_within(1.05);
  EXPECT_GT(bonds, 2 * spheres.size());  // coordination above 4: a connected, loaded block
  return sim;
}
}  // namespace

// Closed form. With linear springs and no dissipation, central differences conserve
// exactly the modified energy H(n) = Σ ½m v(n−½)·v(n+½) + ½Iω(n−½)·ω(n+½) + Σ ½k s(n)²
// (energy.hpp); what remains is the geometric non-linearity of the bonds (the pair
// normal turns, the spring is kept in the tangent plane), of relative size
// (rotation)² ≈ 1e-10 here, and round-off. So |H(n) − H(0)|/H(0) must stay far
// below 1e-3 over 20,000 steps at the default Δt = 0.5·Δt_crit. H is energy().total()
// (mechanical + dissipated − work in; dissipation and work are zero here).
// Energy must also really slosh between kinetic and elastic (else the test proves
// nothing): the elastic share reaches well above 10 %.
TEST(EnergyConservation, UndampedBondedBlockDriftsLessThanOnePerMilleOver20000Steps) {
  auto sim = thermal_block(0.0);
  EXPECT_DOUBLE_EQ(sim->time_step(), 0.5 * sim->critical_time_step());
  sim->run(1);
  const double e0 = sim->energy().total();
  ASSERT_GT(e0, 0.0);
  double drift = 0.0, elastic_share = 0.0;
  for (std::size_t c = 0; c < 20000 / kChunk; ++c) {
    sim->run(kChunk);
    const EnergyBudget& e = sim->energy();
    drift = std::max(drift, std::abs(e.total() - e0) / e0);
    elastic_share = std::max(elastic_share, e.elastic / e.total());
    ASSERT_EQ(e.dissipated(), 0.0);
  }
  EXPECT_LT(drift, 1e-3);
  EXPECT_GT(elastic_share, 0.1);
  EXPECT_EQ(sim->bond_counts().broken(), 0u);
  RecordProperty("max_relative_energy_drift", std::to_string(drift));
  std::printf("undamped block: %zu spheres, max |ΔE|/E0 = %.3e over %llu steps, elastic share up to %.2f\n",
              sim->size(), drift, static_cast<unsigned long long>(sim->step()), elastic_share);
}

namespace {
/// The same block at rest, stretched by a uniform strain ε and released: every
/// sphere is prescribed to move at v = ε̇ (x − c) until ε ≈ 1e-5, then set free at
/// rest. A smooth start (no velocity jumps between neighbours).
std::unique_ptr<Simulation> released_stretched_block(double damping_ratio, double safety_factor) {
  const Packing packing = cube_packing(kSpheres, kRadius);
  std::vector<SphereSpec> spheres = make_spheres(packing, kRockDensity);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& c : packing.centres) centre += c / double(packing.size());
  constexpr double kStrainRate = 10.0;  // 1/s
  for (auto& s : spheres) {
    s.motion = Motion::Prescribed;
    s.velocity = kStrainRate * (s.position - centre);
  }
  SimulationOptions options;
  options.safety_factor = safety_factor;
  auto sim = std::make_unique<Simulation>(spheres, unbreakable_bond_law(kEc, kRatio, 0.5, damping_ratio), options);
  EXPECT_GT(sim->bond_pairs_within(1.05), 2 * spheres.size());
  sim->run(std::size_t(std::ceil(1e-5 / kStrainRate / sim->time_step())));
  for (std::size_t k = 0; k < sim->size(); ++k) {
    sim->set_motion(k, Motion::Free);
    sim->set_velocity(k, Eigen::Vector3d::Zero());
  }
  return sim;
}

struct DampedRun {
  double mechanical0 = 0.0;       ///< J, at release
  double largest_rise = 0.0;      ///< largest sample-to-sample rise of the mechanical energy / mechanical0
  double total_error = 0.0;       ///< largest |total − total0| / mechanical0
  double dissipated_share = 0.0;  ///< damping dissipation / mechanical0 at the end
};

/// Runs a released block for `duration` seconds, sampling every 100 steps.
DampedRun run_damped(Simulation& sim, double duration) {
  DampedRun r;
  sim.run(1);
  const double total0 = sim.energy().total(), dissipated0 = sim.energy().damping_dissipated;
  r.mechanical0 = sim.energy().mechanical();
  double previous = r.mechanical0;
  r.largest_rise = -INFINITY;
  const double end = sim.time() + duration;
  while (sim.time() < end) {
    sim.run(kChunk);
    const EnergyBudget& e = sim.energy();
    r.largest_rise = std::max(r.largest_rise, (e.mechanical() - previous) / r.mechanical0);
    previous = e.mechanical();
    r.total_error = std::max(r.total_error, std::abs(e.total() - total0) / r.mechanical0);
    EXPECT_EQ(e.friction_dissipated, 0.0);
  }
  r.dissipated_share = (sim.energy().damping_dissipated - dissipated0) / r.mechanical0;
  return r;
}
}  // namespace

// Closed form. With contact damping F_d = −c v_n and no external work, the
// mechanical energy can only decrease: dH/dt = −Σ c v_n² ≤ 0. For the discrete H,
// H(n+1) − H(n) = −½cΔt·v_n(n+½)·(v_n(n+½) + v_n(n−½)) per pair, negative unless the
// normal velocity flips sign within a step; over a 100-step sample the sum is
// negative. Checked sample to sample with 1e-9 of the initial energy for round-off.
// The total (mechanical + dissipated) is conserved in the limit Δt → 0, but not
// exactly at finite Δt: the engine books c·v_n(n−½)²·Δt per step, while the discrete
// H loses ½cΔt·v_n(n+½)(v_n(n+½) + v_n(n−½)) across the same step; the difference,
// ¼cΔt[(v_n(n+½)² − v_n(n−½)²) + (v_n(n+½) − v_n(n−½))²], is a telescoping part
// (a boundary term ~ ζωΔt·E0 when the start has velocity jumps) plus an O((ωΔt)²)
// relative error that accumulates with the dissipated energy. Measured on this
// block released from rest (no boundary term), ζ = 0.1: 0.80 % of E0 at the default
// Δt = 0.5·Δt_crit, 0.19 % at 0.25·Δt_crit (ratio 4.2) — second order. The test
// asserts the bound (< 1.5 %) and the order (halving Δt divides the error by ≥ 3),
// so a real leak (an unbooked or double-booked dissipation, which is O(1) in Δt)
// fails it. Damping must dissipate most of the energy (> 90 %) in the run.
TEST(EnergyConservation, DampedBondedBlockLosesMechanicalEnergyMonotonicallyAndBooksItToSecondOrder) {
  constexpr double kDamping = 0.1, kDuration = 5e-4;  // s: ≈ 7 decay times of the slowest modes
  auto coarse = released_stretched_block(kDamping, 0.5);
  const DampedRun a = run_damped(*coarse, kDuration);
  EXPECT_LE(a.largest_rise, 1e-9);
  EXPECT_GT(a.dissipated_share, 0.9);
  EXPECT_LT(a.total_error, 0.015);
  auto fine = released_stretched_block(kDamping, 0.25);
  const DampedRun b = run_damped(*fine, kDuration);
  EXPECT_LE(b.largest_rise, 1e-9);
  EXPECT_LT(b.total_error, a.total_error / 3.0);
  std::printf(
      "damped block (released from a stretch): |total − E0|/E0 = %.3e at 0.5·Δt_crit, %.3e at "
      "0.25·Δt_crit (ratio %.2f); dissipated %.3f of E0\n",
      a.total_error, b.total_error, a.total_error / b.total_error, a.dissipated_share);
}

// The same law from a harsh start — random velocities and spins, every mode
// excited, velocity jumps between neighbours: the mechanical energy still never
// rises between samples, and the booked total stays within 2 % of E0 (measured
// 1.18 % at the default Δt, the boundary term ~ζωΔt·E0 of the derivation above
// included).
TEST(EnergyConservation, DampedBondedBlockFromRandomMotionLosesMechanicalEnergyMonotonically) {
  auto sim = thermal_block(0.1);
  const DampedRun r = run_damped(*sim, 7.5e-4);
  EXPECT_LE(r.largest_rise, 1e-9);
  EXPECT_GT(r.dissipated_share, 0.9);
  EXPECT_LT(r.total_error, 0.02);
  std::printf("damped block (random start): |total − E0|/E0 = %.3e, dissipated %.3f of E0\n", r.total_error,
              r.dissipated_share);
}

}  // namespace energy_conservation_test

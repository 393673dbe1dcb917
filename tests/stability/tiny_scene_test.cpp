// Spheres ten times smaller: the same bonded block scaled by 1/10 in every
// length, pulled apart at the same speed. The micro-parameters are resolution-
// independent (k = E_c π r²/L ∝ r, strengths are stresses) and the engine has no
// absolute length or force thresholds that matter, so the scaled block is the same
// dynamical system: Δt_crit scales with r, the same step breaks the first bond, and
// the reaction scales with r² — checked to round-off, not to a tolerance of fit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/test_scenes.hpp"

namespace tiny_scene_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using namespace tbmdem::dem::test;

namespace {

struct PullHistory {
  double time_step = 0.0;
  std::vector<double> reaction;  ///< N, on the pulled layer, every 10 steps
  std::uint64_t first_break = 0;
  std::size_t broken = 0;
};

PullHistory pull(double scale) {
  constexpr double kRadius = 1e-3, kSpeed = 0.05;  // m, m/s
  std::vector<SphereSpec> spheres = make_spheres(cube_packing(60, kRadius), kRockDensity);
  double z_low = INFINITY, z_high = -INFINITY;
  for (auto& s : spheres) {
    s.position *= scale;
    s.radius *= scale;
    z_low = std::min(z_low, s.position.z());
    z_high = std::max(z_high, s.position.z());
  }
  for (auto& s : spheres) {
    if (s.position.z() < z_low + kRadius * scale) s.motion = Motion::Fixed;
    if (s.position.z() > z_high - kRadius * scale) s.motion = Motion::Prescribed, s.velocity = {0, 0, kSpeed};
  }
  const auto law = make_elastic_brittle_law({50e9, 0.3, 20e6, 40e6}, {50e9, 0.3, 0.5}, {0.05});
  Simulation sim(spheres, law, {});
  sim.bond_pairs_within(1.05);
  PullHistory h;
  h.time_step = sim.time_step();
  for (int k = 0; k < 300; ++k) {
    sim.run(10);
    double f = 0.0;
    for (std::size_t i = 0; i < sim.size(); ++i)
      if (sim.motion(i) == Motion::Prescribed) f += sim.force(i).z();
    h.reaction.push_back(f);
    if (h.first_break == 0 && sim.bond_counts().broken() > 0) h.first_break = sim.step();
  }
  h.broken = sim.bond_counts().broken();
  return h;
}

}  // namespace

TEST(TinyScene, SpheresTenTimesSmallerAreTheSameSystemScaled) {
  const PullHistory big = pull(1.0), tiny = pull(0.1);
  double worst = 0.0, peak = 0.0;
  for (std::size_t k = 0; k < big.reaction.size(); ++k) peak = std::max(peak, std::abs(big.reaction[k]));
  const std::size_t before_break = big.first_break / 10;
  for (std::size_t k = 0; k < before_break; ++k)
    worst = std::max(worst, std::abs(tiny.reaction[k] / 0.01 - big.reaction[k]) / peak);
  std::printf(
      "dt %.4g s and %.4g s (ratio %.12f); first break at step %llu and %llu; broken %zu and %zu; "
      "reaction peak %.4g N; worst scaled difference before the break %.2g of it\n",
      big.time_step, tiny.time_step, tiny.time_step / big.time_step, (unsigned long long)big.first_break,
      (unsigned long long)tiny.first_break, big.broken, tiny.broken, peak, worst);
  ASSERT_GT(big.first_break, 0u) << "the pull broke nothing: the test shows nothing";
  EXPECT_NEAR(tiny.time_step / big.time_step, 0.1, 1e-9);
  EXPECT_EQ(tiny.first_break, big.first_break);
  EXPECT_LT(worst, 1e-6);
  for (double f : tiny.reaction) ASSERT_TRUE(std::isfinite(f));
}

}  // namespace tiny_scene_test

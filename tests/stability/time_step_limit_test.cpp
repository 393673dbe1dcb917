// Stability at the time-step limit: a bonded block at 0.95 of the
// estimated critical step stays bounded for 100,000 steps; a step above it is
// refused with a sentence; forced through, the engine stops at the first runaway
// sphere with a sentence naming the step, the sphere and the likely cause, before
// any position becomes non-finite.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "solver/test_scenes.hpp"
#include "tbmdem/models/validation.hpp"

namespace time_step_limit_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using namespace tbmdem::dem::test;

namespace {

constexpr double kRadius = 1e-3;  // m
constexpr double kEc = 50e9;      // Pa
constexpr double kRatio = 0.4;    // k_t/k_n
constexpr double kSpeed = 0.01;   // m/s, thermal speeds of the block

/// About 60 spheres bonded into one block, moving at random (no damping).
std::unique_ptr<Simulation> bonded_block(const SimulationOptions& options) {
  std::vector<SphereSpec> spheres = make_spheres(cube_packing(60, kRadius), kRockDensity);
  randomize_motion(spheres, kSpeed);
  auto sim = std::make_unique<Simulation>(spheres, unbreakable_bond_law(kEc, kRatio), options);
  EXPECT_GT(sim->bond_pairs_within(1.05), sim->size());  // more bonds than spheres: one connected block
  return sim;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

// Central differences are stable below Δt_crit = 2/ω_max; the estimate bounds ω_max
// from above, so 0.95 of it is stable. Undamped, the block's total energy (kinetic +
// bonds) is conserved up to the integrator's bounded oscillation, checked at every
// 10,000 steps: within 1e-4 of the start (measured 1.6e-6), and no sphere leaves the
// block's box by more than a radius.
TEST(TimeStepLimit, BondedBlockAtNinetyFivePercentOfTheCriticalStepStaysBoundedFor100000Steps) {
  SimulationOptions options;
  options.safety_factor = 0.95;
  auto sim = bonded_block(options);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (std::size_t k = 0; k < sim->size(); ++k) lo = lo.cwiseMin(sim->position(k)), hi = hi.cwiseMax(sim->position(k));
  sim->run(1);
  const double e0 = sim->energy().total();
  ASSERT_GT(e0, 0.0);
  EXPECT_NEAR(sim->time_step() / sim->critical_time_step(), 0.95, 1e-12);
  double worst = 0.0;
  for (int chunk = 0; chunk < 10; ++chunk) {
    sim->run(chunk == 0 ? 9999 : 10000);
    worst = std::max(worst, std::abs(sim->energy().total() / e0 - 1.0));
    for (std::size_t k = 0; k < sim->size(); ++k) {
      const Eigen::Vector3d x = sim->position(k);
      ASSERT_TRUE(((x - lo).array() > -kRadius).all() && ((hi - x).array() > -kRadius).all())
          << "sphere " << k << " left the block at step " << sim->step();
    }
  }
  std::printf("100000 steps at 0.95 dt_crit (%.3g s): worst relative energy change %.3g\n", sim->time_step(), worst);
  EXPECT_EQ(sim->step(), 100000u);
  EXPECT_LT(worst, 1e-4);
}

// A safety factor above 1 is refused before any work, naming the field, the value
// and the range; so is an explicit time step above the estimate.
TEST(TimeStepLimit, AStepAboveTheCriticalOneIsRefusedWithASentence) {
  SimulationOptions options;
  options.safety_factor = 1.2;
  try {
    bonded_block(options);
    FAIL() << "safety_factor 1.2 was accepted";
  } catch (const tbmdem::InputError& e) {
    const std::string m = e.what();
    EXPECT_TRUE(contains(m, "safety_factor = 1.2") && contains(m, "(0, 1]")) << m;
  }
  SimulationOptions probe;
  const double critical = bonded_block(probe)->critical_time_step();
  SimulationOptions explicit_step;
  explicit_step.time_step = 1.5 * critical;
  auto sim = bonded_block(explicit_step);
  try {
    sim->run(1);
    FAIL() << "a time step of 1.5 dt_crit was accepted";
  } catch (const tbmdem::InputError& e) {
    const std::string m = e.what();
    EXPECT_TRUE(contains(m, "time_step = ") && contains(m, "above the critical time step")) << m;
  }
  EXPECT_EQ(sim->step(), 0u);
}

// Forced through (allow_unstable_time_step) at twice the critical step, the block's
// highest modes grow every step: the engine stops (measured: at step 12) when a
// sphere moves or turns more than its radius in one step, naming the step, the
// sphere and the cause, while every position is still finite (never a NaN in a
// result).
TEST(TimeStepLimit, ForcedAboveTheCriticalStepTheEngineStopsWithTheStepTheSphereAndTheCause) {
  SimulationOptions options;
  options.safety_factor = 2.0;
  options.allow_unstable_time_step = true;
  auto sim = bonded_block(options);
  std::string message;
  try {
    sim->run(100000);
  } catch (const tbmdem::SimulationError& e) {
    message = e.what();
  }
  std::printf("%s\n", message.c_str());
  ASSERT_FALSE(message.empty()) << "the diverging run was not stopped";
  EXPECT_LT(sim->step(), 1000u);
  EXPECT_TRUE(contains(message, "diverged at step " + std::to_string(sim->step() + 1))) << message;
  EXPECT_TRUE(contains(message, "sphere ")) << message;
  EXPECT_TRUE(contains(message, "above the critical step")) << message;
  for (std::size_t k = 0; k < sim->size(); ++k) ASSERT_TRUE(sim->position(k).allFinite()) << "sphere " << k;
}

// The same detection costs nothing at a stable step: the forced option alone,
// at a safety factor below 1, changes no bit of a run.
TEST(TimeStepLimit, TheForcingOptionChangesNothingBelowTheCriticalStep) {
  SimulationOptions plain;
  SimulationOptions forced;
  forced.allow_unstable_time_step = true;
  auto a = bonded_block(plain);
  auto b = bonded_block(forced);
  a->run(2000);
  b->run(2000);
  EXPECT_EQ(a->state_hash(), b->state_hash());
}

}  // namespace time_step_limit_test

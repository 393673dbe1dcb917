// A sphere on a planar wall under gravity: Coulomb friction while it slides (paper
// eq. 17) and the static overlap at rest (eq. 16).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "tbmdem/engine/boundary.hpp"
#include "test_scenes.hpp"

namespace wall_friction_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using namespace tbmdem::dem::test;

namespace {
constexpr double kRadius = 0.01;  // m
constexpr double kEc = 1e6;       // Pa: a soft contact, so that the steps are long
constexpr double kRatio = 0.3, kFriction = 0.4, kDamping = 0.2;
constexpr double kGravity = 9.81;

ContactLawPtr wall_law() { return make_frictional_contact_law({kEc, kRatio, kFriction}, {kDamping}); }

/// One sphere above a floor z = 0, gravity −z; `gap` is the height of its lowest point.
std::unique_ptr<Simulation> sphere_on_floor(double gap, const Eigen::Vector3d& velocity, double time_step = 0.0) {
  SimulationOptions options;
  options.gravity = {0, 0, -kGravity};
  options.time_step = time_step;
  std::vector<SphereSpec> spheres = {make_sphere({0, 0, kRadius + gap}, kRadius, kRockDensity, Motion::Free, velocity)};
  auto sim = std::make_unique<Simulation>(spheres, wall_law(), options);
  sim->add_boundary(
      std::make_unique<PlanarWall>("floor", wall_law(), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()));
  return sim;
}

double wall_stiffness() { return normal_stiffness(kEc, kRadius, kRadius); }  // k_n = E_c π r²/r
}  // namespace

// Closed form. At rest on the floor the contact carries the weight: k_n δ = m g, so
// δ = m g/k_n with k_n = E_c π r²/r for a sphere–wall contact (L = r, A = π r²);
// here δ = 3.5e-4 r. The sphere is dropped from 1 mm, bounces (restitution
// ≈ 0.53 at 0.2 of critical damping) and settles; then the overlap, the centre
// height r − δ, the wall's load (m g downwards) and the velocity (0) are checked.
// At rest the static solution is exact, so the tolerance, 1e-6 relative, only
// leaves room for the last decay of the bounce.
TEST(WallContact, OverlapAtRestUnderGravityIsWeightOverStiffness) {
  auto sim = sphere_on_floor(1e-3, Eigen::Vector3d::Zero());
  sim->run(4000);  // 2 s at Δt ≈ 0.5 ms: dozens of decay times
  const double m = sphere_mass(kRadius);
  const double overlap = kRadius - sim->position(0).z();
  const double expected = m * kGravity / wall_stiffness();
  EXPECT_NEAR(overlap / expected, 1.0, 1e-6) << "overlap " << overlap << " m, m g/k_n " << expected << " m";
  EXPECT_NEAR(sim->boundary(0).loads().force.z() / (-m * kGravity), 1.0, 1e-6);
  EXPECT_EQ(sim->boundary(0).loads().contacts, 1u);
  EXPECT_LT(sim->velocity(0).norm(), 1e-9);
  EXPECT_GT(sim->statistics().steps, 0u);
}

// Closed form. A sphere set on the floor at its static overlap (no normal motion)
// with velocity v0 x̂ and no spin slides: the contact point moves at v0 − ω d > 0
// (d = r − δ, the centre–wall distance, is the arm), so the spring saturates and
// the friction force is the Coulomb limit |F_t| = μ N, opposing the slip: the load
// on the wall is +μN x̂ − N ẑ with N = m g. Then v̇ = −μ g, ω̇ = μ N d/I, and the
// slip ends at t_s = v0/(μ g (1 + m d²/I)) with v = v0/(1 + I/(m d²)) ≈ 5/7 v0.
// Checked at every step of the slipping phase: F_t/N = μ within 1 %, the direction,
// N = m g; over the phase v̇ and ω̇ within 1 %; and the speed once rolling.
TEST(WallContact, SlidingSphereFrictionForceEqualsMuTimesNormalLoad) {
  constexpr double kSpeed = 1.0;  // m/s
  const double m = sphere_mass(kRadius), inertia = sphere_inertia(kRadius);
  const double overlap = m * kGravity / wall_stiffness();
  auto sim = sphere_on_floor(-overlap, {kSpeed, 0, 0}, 5e-5);
  const double d = kRadius - overlap;
  const double slip_time = kSpeed / (kFriction * kGravity * (1.0 + m * d * d / inertia));
  const auto slip_steps = std::size_t(slip_time / sim->time_step());
  ASSERT_GT(slip_steps, 1000u);

  sim->run(10);  // the spring saturates in the first step (v0 Δt ≫ μ N/k_t)
  const double t1 = sim->time();
  const Eigen::Vector3d v1 = sim->velocity(0), w1 = sim->spin(0);
  double worst_ratio = 0.0;
  for (std::size_t k = 10; k < slip_steps * 9 / 10; ++k) {
    sim->run(1);
    const Eigen::Vector3d f = sim->boundary(0).loads().force;
    const double normal = -f.z();
    ASSERT_NEAR(normal / (m * kGravity), 1.0, 1e-6) << "step " << k;
    ASSERT_GT(f.x(), 0.0) << "friction must oppose the slip (+x on the wall)";
    const double ratio = std::hypot(f.x(), f.y()) / normal / kFriction;
    worst_ratio = std::max(worst_ratio, std::abs(ratio - 1.0));
  }
  EXPECT_LT(worst_ratio, 0.01);
  const double dt_phase = sim->time() - t1;
  const double accel = (sim->velocity(0).x() - v1.x()) / dt_phase;
  const double spin_rate = (sim->spin(0).y() - w1.y()) / dt_phase;
  EXPECT_NEAR(accel / (-kFriction * kGravity), 1.0, 0.01);
  EXPECT_NEAR(spin_rate / (kFriction * m * kGravity * d / inertia), 1.0, 0.01);

  // Rolling: the stick leaves an undamped tangential oscillation (≈ 0.1 % of v);
  // average over a window of many of its periods.
  sim->run(slip_steps / 5 + 200);
  double v_sum = 0.0, w_sum = 0.0;
  constexpr int kSamples = 4000;
  for (int k = 0; k < kSamples; ++k) {
    sim->run(1);
    v_sum += sim->velocity(0).x();
    w_sum += sim->spin(0).y();
  }
  const double v_roll = v_sum / kSamples, w_roll = w_sum / kSamples;
  EXPECT_NEAR(v_roll / (kSpeed / (1.0 + inertia / (m * d * d))), 1.0, 0.002);
  EXPECT_NEAR(v_roll / (w_roll * d), 1.0, 0.002);
  std::printf("sliding: worst |F_t/(μN) − 1| = %.2e, v̇/(−μg) = %.6f, rolling at %.6f of 5/7 v0\n", worst_ratio,
              accel / (-kFriction * kGravity), v_roll / (5.0 / 7.0 * kSpeed));
}

}  // namespace wall_friction_test

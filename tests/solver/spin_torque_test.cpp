// Tangential springs and spin: torques are lever × force, angular momentum is
// conserved, and a spinning sphere set on a wall slips, then rolls.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "tbmdem/engine/boundary.hpp"
#include "test_scenes.hpp"

namespace spin_torque_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using namespace tbmdem::dem::test;

namespace {
constexpr double kGravity = 9.81;

/// Σ m x × v + I ω over the spheres, about the origin.
Eigen::Vector3d angular_momentum(const Simulation& sim) {
  Eigen::Vector3d l = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < sim.size(); ++k) {
    const double m = sim.mass(k), r = sim.radius(k);
    l += m * sim.position(k).cross(sim.velocity(k)) + 0.4 * m * r * r * sim.spin(k);
  }
  return l;
}
}  // namespace

// Closed form. For a bonded pair (i, j), n from i to j, the force on i is F (normal
// and tangential parts), on j −F, and the contact point splits the centre line in
// the ratio of the radii: arms a_i = d r_i/(r_i + r_j), a_j = d r_j/(r_i + r_j). So
// T_i = (a_i n) × F and T_j = (−a_j n) × (−F) = a_j n × F (the normal part has no
// moment). Unequal spheres (1 and 1.5 mm) with random velocities and spins load the
// tangential spring in all directions; checked every 10 steps to 1e-12 relative.
// Consequence: the total angular momentum Σ m x × v + I ω is conserved *exactly* by
// central differences (x(n+1) × v(n+½) = x(n) × v(n+½), and Σ x × F + T =
// −d n × F + (a_i + a_j) n × F_t = 0), so it holds to round-off, 1e-10 relative, over
// 10,000 steps; as does the linear momentum.
TEST(SpinAndTorque, BondedPairTorquesAreLeverCrossForceAndConserveAngularMomentum) {
  constexpr double ri = 1e-3, rj = 1.5e-3, kEc = 50e9;
  std::vector<SphereSpec> spheres = {
      make_sphere({0, 0, 0}, ri, kRockDensity, Motion::Free, {0.01, -0.02, 0.015}, {30, -10, 20}),
      make_sphere({ri + rj, 0, 0}, rj, kRockDensity, Motion::Free, {-0.01, 0.01, -0.02}, {-5, 25, -15})};
  Simulation sim(spheres, unbreakable_bond_law(kEc, 0.5), SimulationOptions{});
  ASSERT_EQ(sim.bond_pairs_within(1.01), 1u);
  sim.run(1);
  const Eigen::Vector3d l0 = angular_momentum(sim);
  const Eigen::Vector3d p0 = sim.mass(0) * sim.velocity(0) + sim.mass(1) * sim.velocity(1);
  double worst_torque = 0.0, worst_l = 0.0, torque_scale = 0.0;
  for (int k = 0; k < 1000; ++k) {
    sim.run(10);
    // Positions have advanced past the force step; rebuild the force step's geometry
    // from x(n) = x(n+1) − Δt v(n+½).
    const Eigen::Vector3d xi = sim.position(0) - sim.time_step() * sim.velocity(0);
    const Eigen::Vector3d xj = sim.position(1) - sim.time_step() * sim.velocity(1);
    const double d = (xj - xi).norm();
    const Eigen::Vector3d n = (xj - xi) / d;
    const Eigen::Vector3d f = sim.force(0);
    ASSERT_NEAR((sim.force(1) + f).norm(), 0.0, 1e-12 * f.norm());
    const Eigen::Vector3d ti = (d * ri / (ri + rj) * n).cross(f), tj = (d * rj / (ri + rj) * n).cross(f);
    torque_scale = std::max(torque_scale, ti.norm());
    worst_torque = std::max(
        worst_torque, std::max((sim.torque(0) - ti).norm(), (sim.torque(1) - tj).norm()) / std::max(ti.norm(), 1e-300));
    worst_l = std::max(worst_l, (angular_momentum(sim) - l0).norm() / l0.norm());
  }
  EXPECT_GT(torque_scale, 0.0);
  EXPECT_LT(worst_torque, 1e-9);
  EXPECT_LT(worst_l, 1e-10);
  const Eigen::Vector3d p = sim.mass(0) * sim.velocity(0) + sim.mass(1) * sim.velocity(1);
  EXPECT_LT((p - p0).norm(), 1e-12 * p0.norm());
  std::printf("bonded pair: worst |T − a n × F|/|T| = %.2e, |ΔL|/|L| = %.2e over %llu steps\n", worst_torque, worst_l,
              static_cast<unsigned long long>(sim.step()));
}

namespace {
constexpr double kRadius = 0.01;  // m
constexpr double kFriction = 0.4, kRatio = 0.3;
// A soft wall: the static overlap is 1 % of the radius, so the arm d = r − δ
// differs measurably from r (the closed forms below use d).
constexpr double kOverlapShare = 0.01;

double soft_wall_modulus() {
  // k_n = E_c π r = m g/δ with δ = kOverlapShare·r.
  return sphere_mass(kRadius) * kGravity / (kOverlapShare * kRadius) / (kPi * kRadius);
}
}  // namespace

// Closed form. A sphere with spin ω0 ŷ and no velocity is set on the floor at its
// static overlap δ = m g/k_n, so its centre is at d = r − δ and N = m g (no normal
// motion). The contact point moves at ω0 ŷ × (−d ẑ) = −ω0 d x̂: the wall's friction
// μN pushes the sphere +x and its moment (−d ẑ) × (μN x̂) = −μ N d ŷ slows the spin:
//   v̇ = μ N/m = μ g,  ω̇ = −μ N d/I,
// until v = ω d: t_r = ω0 d/(μ g (1 + m d²/I)), after which it rolls at
//   v_f = ω0 d/(1 + m d²/I)  (= 2/7 ω0 r for d = r; here 0.43 % above that).
// During the slip the torque is (contact point − centre) × (wall force) exactly,
// checked every step to 1e-12. Rates within 1 %; the rolling speed (averaged over
// many periods of the undamped tangential stick oscillation) within 0.2 % of
// ω0 d/(1 + m d²/I), and v = ω d within 0.2 %.
TEST(SpinAndTorque, SpinningSphereOnWallSlowsAtFrictionTorqueThenRolls) {
  const double m = sphere_mass(kRadius), inertia = sphere_inertia(kRadius);
  const double ec = soft_wall_modulus();
  const double kn = normal_stiffness(ec, kRadius, kRadius);
  const double overlap = m * kGravity / kn;
  ASSERT_NEAR(overlap / kRadius, kOverlapShare, 1e-12);
  const double d = kRadius - overlap;
  const double omega0 = 100.0;  // rad/s: rim speed 1 m/s

  const auto law = make_frictional_contact_law({ec, kRatio, kFriction}, {0.2});
  SimulationOptions options;
  options.gravity = {0, 0, -kGravity};
  options.time_step = 5e-5;  // s, ω_n Δt ≈ 0.016
  std::vector<SphereSpec> spheres = {
      make_sphere({0, 0, d}, kRadius, kRockDensity, Motion::Free, Eigen::Vector3d::Zero(), {0, omega0, 0})};
  Simulation sim(spheres, law, options);
  sim.add_boundary(std::make_unique<PlanarWall>("floor", law, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()));

  const double roll_time = omega0 * d / (kFriction * kGravity * (1.0 + m * d * d / inertia));
  const auto slip_steps = std::size_t(roll_time / sim.time_step());
  ASSERT_GT(slip_steps, 1000u);
  sim.run(10);
  const double t1 = sim.time();
  const double v1 = sim.velocity(0).x(), w1 = sim.spin(0).y();
  double normal_sum = 0.0, worst_torque = 0.0;
  std::size_t samples = 0;
  for (std::size_t k = 10; k < slip_steps * 9 / 10; ++k) {
    sim.run(1);
    const Eigen::Vector3d on_sphere = -sim.boundary(0).loads().force;
    // The force step's centre is x(n) = x(n+1) − Δt v(n+½); the contact point lies
    // on the floor below it.
    const Eigen::Vector3d centre = sim.position(0) - sim.time_step() * sim.velocity(0);
    const Eigen::Vector3d contact(centre.x(), centre.y(), 0.0);
    const Eigen::Vector3d expected = (contact - centre).cross(on_sphere);
    worst_torque = std::max(worst_torque, (sim.torque(0) - expected).norm() / expected.norm());
    ASSERT_NEAR((sim.force(0) - on_sphere - m * Eigen::Vector3d(0, 0, -kGravity)).norm(), 0.0, 1e-12);
    ASSERT_GT(on_sphere.x(), 0.0) << "friction must push the sphere forwards";
    normal_sum += on_sphere.z();
    ++samples;
  }
  const double normal = normal_sum / double(samples);
  EXPECT_NEAR(normal / (m * kGravity), 1.0, 1e-6);
  EXPECT_LT(worst_torque, 1e-12);
  const double phase = sim.time() - t1;
  const double spin_rate = (sim.spin(0).y() - w1) / phase;
  const double accel = (sim.velocity(0).x() - v1) / phase;
  EXPECT_NEAR(spin_rate / (-kFriction * normal * d / inertia), 1.0, 0.01);
  EXPECT_NEAR(accel / (kFriction * kGravity), 1.0, 0.01);

  // Rolling without slipping. The stick leaves an undamped tangential oscillation
  // (≈ 4 % of v): average over 2 s, ≈ 100 of its periods. The mean slip velocity
  // over a window T is (u_end − u_start)/T ≤ 2μN/(k_t T), 5e-4 of v here.
  sim.run(slip_steps / 5 + 500);
  double v_sum = 0.0, w_sum = 0.0;
  constexpr int kSamples = 40000;
  for (int k = 0; k < kSamples; ++k) {
    sim.run(1);
    v_sum += sim.velocity(0).x();
    w_sum += sim.spin(0).y();
  }
  const double v_roll = v_sum / kSamples, w_roll = w_sum / kSamples;
  const double v_expected = omega0 * d / (1.0 + m * d * d / inertia);
  EXPECT_NEAR(v_roll / v_expected, 1.0, 0.002);
  EXPECT_NEAR(v_roll / (w_roll * d), 1.0, 0.002);
  std::printf(
      "spinning sphere: ω̇ ratio %.6f, v̇ ratio %.6f, v_f/(ω0 d/(1+md²/I)) = %.6f, v_f/(2/7 ω0 r) = %.6f, "
      "v/(ω d) = %.6f\n",
      spin_rate / (-kFriction * normal * d / inertia), accel / (kFriction * kGravity), v_roll / v_expected,
      v_roll / (2.0 / 7.0 * omega0 * kRadius), v_roll / (w_roll * d));
}

}  // namespace spin_torque_test

// Two bonded spheres against closed forms: the tangential (shear) mode of a bond.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "test_scenes.hpp"

namespace two_sphere_tangential_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using namespace tbmdem::dem::test;

namespace {
constexpr double kRadius = 1e-3, kEc = 50e9, kRatio = 0.3;
}  // namespace

// Closed form. Spheres i (at 0) and j (at 2r x̂), both free to translate and spin,
// bonded with k_t = (k_t/k_n)·k_n. Let q be the tangential (y) displacement of j's
// contact-point surface relative to i's; with n = x̂ and arms a_i = a_j = a = r
// (touching spheres), q̇ = v_jy − v_iy − a(ω_iz + ω_jz). The spring force on i is
// +k_t q ŷ, on j −k_t q ŷ, and both receive the torque a n × F_t(i) = a k_t q ẑ, so
//   q̈ = −k_t q (1/m_i + 1/m_j + a²/I_i + a²/I_j) = −k_t q (2/m + 5/m) = −7 k_t q / m,
// i.e. ω_t² = 7 k_t/m and T_t = 2π/ω_t. Exciting exactly this mode (v_iy = −u,
// v_jy = +u, ω_iz = ω_jz = −(m a/I)·u = −2.5 u/r, zero total angular momentum, so no
// rigid rotation is mixed in) gives q̇(0) = 7u and the amplitude q_max = 7u/ω_t.
// The torque on i, a k_t q, is read to find the period and the amplitude. The
// leapfrog period error is (ω_t Δt)²/24 ≈ 1e-5 at Δt = T_t/400.
TEST(TwoSphereBond, TangentialOscillationPeriodAndAmplitudeMatchClosedForm) {
  const double m = sphere_mass(kRadius), inertia = sphere_inertia(kRadius);
  const double kn = normal_stiffness(kEc, kRadius, 2 * kRadius);
  const double kt = kRatio * kn;
  const double a = kRadius;
  const double omega_t = std::sqrt(kt * (2.0 / m + 2.0 * a * a / inertia));
  ASSERT_NEAR(omega_t, std::sqrt(7.0 * kt / m), 1e-9 * omega_t);
  const double period = 2 * kPi / omega_t;

  const double u = 0.01;  // m/s: q_max ≈ 2e-8 m, 1e-5 of the radius (small rotation)
  const double spin = -m * a / inertia * u;
  std::vector<SphereSpec> spheres = {
      make_sphere({0, 0, 0}, kRadius, kRockDensity, Motion::Free, {0, -u, 0}, {0, 0, spin}),
      make_sphere({2 * kRadius, 0, 0}, kRadius, kRockDensity, Motion::Free, {0, u, 0}, {0, 0, spin})};
  SimulationOptions options;
  options.time_step = period / 400;
  Simulation sim(spheres, unbreakable_bond_law(kEc, kRatio), options);
  ASSERT_EQ(sim.bond_pairs_within(1.01), 1u);

  ZeroCrossings crossings;
  double torque_max = 0.0, stretch_max = 0.0;
  for (int k = 0; k < 4000; ++k) {  // 10 periods
    sim.run(1);
    const double tz = sim.torque(0).z();
    crossings.add(sim.time(), tz);
    torque_max = std::max(torque_max, std::abs(tz));
    stretch_max = std::max(stretch_max, std::abs((sim.position(1) - sim.position(0)).norm() - 2 * kRadius));
  }
  ASSERT_GE(crossings.times().size(), 9u);
  const double measured = crossings.period();
  EXPECT_NEAR(measured / period, 1.0, 0.005) << "measured " << measured << " s, closed form " << period << " s";
  // Amplitude: |torque| = a k_t q_max = a k_t · 7u/ω_t.
  const double torque_expected = a * kt * 7.0 * u / omega_t;
  EXPECT_NEAR(torque_max / torque_expected, 1.0, 0.01);
  // The shear mode leaves the bond length alone (to second order in q/r).
  const double q_max = 7.0 * u / omega_t;
  EXPECT_LT(stretch_max, 1e-3 * q_max);
  // Both spheres share the mode: equal and opposite velocities, equal spins, and
  // the spin-to-velocity ratio of the mode, ω_z/v_jy = −m a/I, at all times.
  EXPECT_NEAR(sim.velocity(0).y(), -sim.velocity(1).y(), 1e-9 * u);
  EXPECT_NEAR(sim.spin(0).z(), sim.spin(1).z(), 1e-9 * std::abs(spin));
  EXPECT_NEAR(sim.spin(1).z(), -m * a / inertia * sim.velocity(1).y(), 1e-6 * std::abs(spin));
  std::printf("shear mode: period %.3e relative error, amplitude %.3e relative error, stretch/q_max %.1e\n",
              measured / period - 1.0, torque_max / torque_expected - 1.0, stretch_max / q_max);
}

}  // namespace two_sphere_tangential_test

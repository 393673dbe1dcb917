// The critical time step estimate against the exact stability limit of a system
// whose eigenfrequencies are known in closed form: two bonded spheres.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "test_scenes.hpp"

namespace critical_time_step_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using namespace tbmdem::dem::test;

namespace {
constexpr double kRadius = 1e-3, kEc = 50e9;
// k_t = k_n, the largest ratio allowed: the shear mode (ω² = 7k_t/m) is then far
// stiffer than the axial one (2k_n/m), and only an estimate that counts the spins'
// share of the shear mode bounds it.
constexpr double kRatio = 1.0;
}  // namespace

// Closed form. Two equal free spheres bonded (k_n = E_c π r²/2r, k_t = k_n): the
// axial mode has ω_a² = 2k_n/m; each shear mode (see two_sphere_tangential_test)
// ω_s² = k_t(2/m + 2r²/I) = 7k_t/m; all other modes are zero-frequency. Central
// differences are stable iff ω_max Δt < 2, so the exact limit is 2/ω_max with
// ω_max = ω_s here; the estimate must not exceed it (it equals it for this system).
// At Δt = 0.95 × estimate the discrete motion of each mode is x_n = A sin(θn + φ)
// with cos θ = 1 − (ωΔt)²/2, and starting from rest at zero strain with a relative
// rate ẋ its amplitude is A = ẋΔt/sin θ (also for the shear mode, whose spring
// starts one step ahead: that is the same solution shifted by a step). So over
// 100,000 steps the largest stretch and the largest shear displacement must reach
// A and stay there, within 1 %: bounded (an unstable mode grows as e^{n·acosh}),
// and the right discrete frequency. The same run at 0.95 × 2/ω_a (ignoring the
// spins) has ω_s Δt = 3.6 > 2 and would diverge.
TEST(CriticalTimeStep, EstimateBoundsTheExactLimitAndTwoSpheresStayBoundedJustBelowIt) {
  const double m = sphere_mass(kRadius), inertia = sphere_inertia(kRadius);
  const double kn = normal_stiffness(kEc, kRadius, 2 * kRadius), kt = kRatio * kn;
  const double omega_a = std::sqrt(2.0 * kn / m);
  const double omega_s = std::sqrt(kt * (2.0 / m + 2.0 * kRadius * kRadius / inertia));
  const double exact_limit = 2.0 / std::max(omega_a, omega_s);

  // Both modes excited: axial separation rate 2u, shear rate 7u (the pure shear
  // mode of two_sphere_tangential_test, which carries no angular momentum).
  const double u = 0.01;
  const double spin = -m * kRadius / inertia * u;
  std::vector<SphereSpec> spheres = {
      make_sphere({0, 0, 0}, kRadius, kRockDensity, Motion::Free, {-u, -u, 0}, {0, 0, spin}),
      make_sphere({2 * kRadius, 0, 0}, kRadius, kRockDensity, Motion::Free, {u, u, 0}, {0, 0, spin})};
  const auto law = unbreakable_bond_law(kEc, kRatio);

  double estimate = 0.0;
  {
    Simulation probe(spheres, law);
    ASSERT_EQ(probe.bond_pairs_within(1.01), 1u);
    estimate = probe.critical_time_step();
  }
  EXPECT_LE(estimate, exact_limit * (1.0 + 1e-12));
  EXPECT_GE(estimate, 0.5 * exact_limit);  // a bound that is still useful

  SimulationOptions options;
  options.time_step = 0.95 * estimate;
  Simulation sim(spheres, law, options);
  ASSERT_EQ(sim.bond_pairs_within(1.01), 1u);
  const double dt = sim.time_step();
  auto amplitude = [dt](double omega, double rate) {
    const double theta = std::acos(1.0 - 0.5 * omega * omega * dt * dt);
    return rate * dt / std::sin(theta);
  };
  const double stretch_amplitude = amplitude(omega_a, 2.0 * u), shear_amplitude = amplitude(omega_s, 7.0 * u);
  double stretch_max = 0.0, shear_max = 0.0;
  for (int k = 0; k < 100000; ++k) {
    sim.run(1);
    // The force step's geometry: x(n) = x(n+1) − Δt v(n+½).
    const Eigen::Vector3d xi = sim.position(0) - dt * sim.velocity(0), xj = sim.position(1) - dt * sim.velocity(1);
    stretch_max = std::max(stretch_max, std::abs((xj - xi).norm() - 2 * kRadius));
    shear_max = std::max(shear_max, sim.torque(0).norm() / (0.5 * (xj - xi).norm() * kt));  // |T| = a k_t |q|
    ASSERT_LT(stretch_max, 10.0 * stretch_amplitude) << "diverging at step " << k;
  }
  EXPECT_NEAR(stretch_max / stretch_amplitude, 1.0, 0.01);
  EXPECT_NEAR(shear_max / shear_amplitude, 1.0, 0.01);
  std::printf(
      "critical step: estimate/exact = %.12f; at 0.95×: stretch %.4f, shear %.4f of the discrete "
      "amplitudes after %llu steps\n",
      estimate / exact_limit, stretch_max / stretch_amplitude, shear_max / shear_amplitude,
      static_cast<unsigned long long>(sim.step()));
}

}  // namespace critical_time_step_test

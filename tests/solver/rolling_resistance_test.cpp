// Rolling resistance of unbonded contacts (CoulombContact::rolling_friction, the
// parallel-bond law): an elastic-plastic rolling spring, M_r = k_r θ_r up to
// μ_r R_r |F_n|, against the closed form on a pair held at a fixed overlap.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/models/validation.hpp"
#include "test_scenes.hpp"

namespace rolling_resistance_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using namespace tbmdem::dem::test;

namespace {
constexpr double kEc = 40e9, kRatio = 0.25, kFriction = 0.5;
constexpr double kRi = 2e-3, kRj = 3e-3, kOverlap = 1e-6;  // m
constexpr double kSpin = 20.0;                             // rad/s, i about x

ContactLawPtr rolling_law(double rolling_friction) {
  return make_contact_law("parallel-bond", {{"youngs_modulus_Pa", kEc},
                                            {"stiffness_ratio", kRatio},
                                            {"tensile_strength_Pa", 1e7},
                                            {"shear_strength_Pa", 1e7},
                                            {"friction", kFriction},
                                            {"rolling_friction", rolling_friction}});
}

/// Sphere j fixed at the origin, i above it at an overlap of kOverlap, turning at kSpin
/// about x (prescribed): the relative rolling rotation grows at −kSpin about x. Never
/// bonded. Returns |M| (the pair's moment on i) after each of `steps` steps.
std::vector<double> rolling_moments(double rolling_friction, std::size_t steps, double& dt) {
  std::vector<SphereSpec> spheres = {
      make_sphere({0, 0, kRi + kRj - kOverlap}, kRi, kRockDensity, Motion::Prescribed, {0, 0, 0}, {kSpin, 0, 0}),
      make_sphere({0, 0, 0}, kRj, kRockDensity, Motion::Fixed)};
  Simulation sim(spheres, rolling_law(rolling_friction), SimulationOptions{});
  std::vector<double> moments;
  sim.run(steps, [&](const Simulation& s) {
    const auto& p = s.pairs();
    moments.push_back(p.size() == 1 ? std::sqrt(p.mx[0] * p.mx[0] + p.my[0] * p.my[0] + p.mz[0] * p.mz[0]) : -1.0);
  });
  dt = sim.time_step();
  return moments;
}
}  // namespace

// Closed form: k_n = E_c π r_min²/(r_i + r_j), F_n = k_n δ, R_r = r_i r_j/(r_i + r_j),
// k_r = 2.25 k_n μ_r² R_r². The rolling spring winds up by ω Δt a step, |M| = k_r ω t,
// until it reaches μ_r R_r F_n, where it stays (it rolls at the limit moment).
TEST(RollingResistance, ElasticThenPlasticAtTheLimitMoment) {
  constexpr double kMuR = 0.2;
  const double kn = kEc * kPi * kRi * kRi / (kRi + kRj);
  const double r_r = kRi * kRj / (kRi + kRj);
  const double kr = 2.25 * kn * kMuR * kMuR * r_r * r_r;
  const double limit = kMuR * r_r * kn * kOverlap;
  double dt = 0.0;
  // Steps to the limit: μ_r R_r F_n / (k_r ω Δt); run well past it.
  const std::vector<double> probe = rolling_moments(kMuR, 2, dt);
  const auto to_limit = std::size_t(limit / (kr * kSpin * dt));
  ASSERT_GT(to_limit, 20u);
  const std::vector<double> m = rolling_moments(kMuR, 3 * to_limit, dt);
  // Elastic: the increment per step is k_r ω Δt.
  const double per_step = kr * kSpin * dt;
  for (std::size_t k = 2; k < to_limit / 2; ++k) EXPECT_NEAR(m[k] - m[k - 1], per_step, 1e-9 * per_step) << k;
  // Plastic: the cap, exactly.
  for (std::size_t k = 2 * to_limit; k < m.size(); ++k) EXPECT_NEAR(m[k], limit, 1e-9 * limit) << k;
  std::printf("rolling resistance: k_r = %.4e N m/rad, limit %.4e N m reached after ~%zu steps (%.3e per step)\n", kr,
              limit, to_limit, per_step);
}

// Without rolling friction the contact carries no moment at all (the law's bonds do,
// once bonded; this pair never is).
TEST(RollingResistance, NoRollingFrictionNoMoment) {
  double dt = 0.0;
  for (const double m : rolling_moments(0.0, 200, dt)) EXPECT_EQ(m, 0.0);
}

// Only a law whose pairs keep a rotation state takes rolling friction.
TEST(RollingResistance, ALawWithoutMomentsRefusesIt) {
  EXPECT_THROW(make_contact_law("elastic-brittle", {{"youngs_modulus_Pa", kEc},
                                                    {"stiffness_ratio", kRatio},
                                                    {"tensile_strength_Pa", 1e7},
                                                    {"shear_strength_Pa", 1e7},
                                                    {"friction", kFriction},
                                                    {"rolling_friction", 0.1}}),
               tbmdem::InputError);
  EXPECT_THROW(rolling_law(1.5), tbmdem::InputError);  // out of [0, 1]
}

}  // namespace rolling_resistance_test

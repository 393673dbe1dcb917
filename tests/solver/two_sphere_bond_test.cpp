// Two bonded spheres against closed forms: axial oscillation period.
#include <gtest/gtest.h>

#include <cmath>

#include "tbmdem/engine/simulation.hpp"
#include "tbmdem/laws/contact_laws.hpp"

namespace two_sphere_bond_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;

namespace {
constexpr double kRadius = 1e-3, kDensity = 2650.0, kEc = 50e9;

std::vector<SphereSpec> two_spheres(double gap = 0.0) {
  std::vector<SphereSpec> s(2);
  s[0].position = {0, 0, 0};
  s[1].position = {2 * kRadius + gap, 0, 0};
  for (auto& p : s) p.radius = kRadius, p.density = kDensity;
  return s;
}
}  // namespace

TEST(TwoSphereBond, AxialOscillationPeriodMatchesClosedForm) {
  auto spheres = two_spheres();
  spheres[0].velocity = {-0.01, 0, 0};
  spheres[1].velocity = {0.01, 0, 0};
  const auto law = make_elastic_brittle_law({kEc, 0.3, 1e12, 1e12}, {kEc, 0.3, 0.5}, {0.0});
  const double mass = kDensity * 4.0 / 3.0 * kPi * std::pow(kRadius, 3);
  const double kn = kEc * kPi * kRadius * kRadius / (2 * kRadius);  // E_c·A/L0
  const double period = 2 * kPi * std::sqrt(0.5 * mass / kn);       // m_eff = m/2
  SimulationOptions options;
  options.time_step = period / 400;
  Simulation sim(spheres, law, options);
  ASSERT_EQ(sim.bond_pairs_within(1.01), 1u);
  // Upward zero crossings of the stretch d − L0, interpolated linearly.
  std::vector<double> crossings;
  double last = 0.0;
  for (int k = 0; k < 4000; ++k) {
    sim.run(1);
    const double stretch = (sim.position(1) - sim.position(0)).norm() - 2 * kRadius;
    if (k > 0 && last < 0.0 && stretch >= 0.0)
      crossings.push_back(sim.time() - options.time_step * stretch / (stretch - last));
    last = stretch;
  }
  ASSERT_GE(crossings.size(), 5u);
  const double measured = (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  EXPECT_NEAR(measured / period, 1.0, 0.005);
}

}  // namespace two_sphere_bond_test

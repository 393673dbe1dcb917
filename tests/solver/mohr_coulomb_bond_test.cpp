// The Mohr–Coulomb bond: shear strength τ_b + tan φ_b·σ_c, σ_c the bond's compression.
#include <gtest/gtest.h>

#include <cmath>

#include "tbmdem/engine/simulation.hpp"
#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/models/validation.hpp"

namespace mohr_coulomb_bond_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;

namespace {
constexpr double kR = 1e-3, kEc = 50e9, kRatio = 0.5, kSigma = 20e6, kTau = 10e6;

/// Two bonded spheres pushed together by `squeeze` (prescribed, then held), then
/// sheared sideways at constant speed; returns the step at which the bond broke and
/// the tangential force just before.
struct ShearRun {
  std::uint64_t step;
  BreakMode mode;
};

ShearRun shear_after_squeeze(double friction_coefficient, double squeeze) {
  LawParameters p{{"youngs_modulus_Pa", kEc},
                  {"stiffness_ratio", kRatio},
                  {"tensile_strength_Pa", kSigma},
                  {"shear_strength_Pa", kTau},
                  {"bond_friction_coefficient", friction_coefficient},
                  {"friction", 0.5}};
  const auto law = make_contact_law("mohr-coulomb", p);
  std::vector<SphereSpec> s(2);
  s[0].position = {0, 0, 0};
  s[1].position = {2 * kR, 0, 0};
  for (auto& q : s) q.radius = kR, q.density = 2650, q.motion = Motion::Prescribed;
  SimulationOptions o;
  o.time_step = 1e-9;
  Simulation sim(s, law, o);
  EXPECT_EQ(sim.bond_pairs_within(1.01), 1u);
  // Squeeze: sphere 1 moves towards 0 by `squeeze` over 1000 steps, then stops.
  sim.set_velocity(1, Eigen::Vector3d(-squeeze / (1000 * o.time_step), 0, 0));
  sim.run(1000);
  sim.set_velocity(1, Eigen::Vector3d(0, 0.01, 0));  // slide at 1 cm/s
  for (int k = 0; k < 2000000 && sim.bond_counts().broken() == 0; ++k) sim.run(1);
  EXPECT_EQ(sim.bond_counts().broken(), 1u);
  return {sim.broken_bonds().at(0).step, sim.broken_bonds().at(0).mode};
}
}  // namespace

// Without compression the bond breaks in shear at τ_b·A; squeezed by δ, at
// (τ_b + tan φ_b·σ_c)·A with σ_c the compression over A. Sliding sideways by y
// lengthens the pair by y²/(2L0), which eases the compression: k_t·y = τ_b·A +
// tan φ_b·k_n·(δ − y²/(2 L0)), a quadratic in y. With tan φ_b = 0 squeezing changes
// nothing (the paper's law).
TEST(MohrCoulombBond, CompressionRaisesTheShearStrengthByTanPhiTimesTheNormalStress) {
  const double area = kPi * kR * kR, kn = kEc * area / (2 * kR), kt = kRatio * kn;
  const double squeeze = 0.5 * kSigma * area / kn;  // compressive force = half the tensile strength
  const double dt = 1e-9, speed = 0.01;
  const auto plain = shear_after_squeeze(0.0, squeeze);
  const auto mc = shear_after_squeeze(0.8, squeeze);
  EXPECT_EQ(plain.mode, BreakMode::Shear);
  EXPECT_EQ(mc.mode, BreakMode::Shear);
  const double slide_plain = double(plain.step - 1000) * speed * dt;
  const double slide_mc = double(mc.step - 1000) * speed * dt;
  EXPECT_NEAR(slide_plain, kTau * area / kt, 2 * speed * dt);
  // 0.8·k_n/(2 L0)·y² + k_t·y − (τ_b A + 0.8 k_n δ) = 0
  const double a = 0.8 * kn / (4 * kR), c = -(kTau * area + 0.8 * kn * squeeze);
  const double y = (-kt + std::sqrt(kt * kt - 4 * a * c)) / (2 * a);
  EXPECT_NEAR(slide_mc, y, 2 * speed * dt);
  EXPECT_GT(slide_mc, 1.5 * slide_plain);  // the squeeze made the bond far stronger in shear
}

TEST(MohrCoulombBond, BadFrictionCoefficientIsRefused) {
  LawParameters p{{"youngs_modulus_Pa", kEc},  {"stiffness_ratio", kRatio},         {"tensile_strength_Pa", kSigma},
                  {"shear_strength_Pa", kTau}, {"bond_friction_coefficient", -1.0}, {"friction", 0.5}};
  try {
    make_contact_law("mohr-coulomb", p);
    FAIL();
  } catch (const tbmdem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("friction_coefficient"), std::string::npos) << e.what();
  }
}

}  // namespace mohr_coulomb_bond_test

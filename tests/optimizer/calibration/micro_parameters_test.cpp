// Log-space unknowns: the round trip to a material, τ_b following σ_b at a fixed
// ratio, bounds, and laws the calibration does not know refused.
#include "tbmdem/calibration/micro_parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "lab_material.hpp"
#include "tbmdem/laws/parallel_bond.hpp"
#include "tbmdem/models/validation.hpp"

using namespace tbmdem::calibration;
using tbmdem::InputError;

namespace {
tbmdem::models::DemMaterial base() {
  tbmdem::models::DemMaterial m = tbmdem::test::small_granite_like();
  m.law = "mohr-coulomb";
  m.stiffness_ratio = 0.2;
  m.bond_youngs_modulus = 60e9;
  m.bond_tensile_strength = 30e6;
  m.bond_shear_strength = 120e6;
  m.bond_friction_coefficient = 1.0;
  m.bond_range = 1.4;
  return m;
}
}  // namespace

TEST(MicroParameters, LogValuesRoundTripAndShearFollowsTension) {
  const MicroParameters p(base(), default_unknowns("mohr-coulomb", false, true));
  ASSERT_EQ(p.size(), 6u);  // E_c, ξ, σ_b, τ_b/σ_b, tan φ_b, bond range
  std::vector<double> x = p.log_values();
  EXPECT_EQ(x[3], 0.0);  // x = ln(value/start)
  EXPECT_NEAR(p.log_upper()[3], std::log(20.0 / 4.0), 1e-15);
  const auto same = p.material(x);
  EXPECT_NEAR(same.bond_youngs_modulus, 60e9, 60e9 * 1e-14);
  EXPECT_NEAR(same.bond_shear_strength, 120e6, 120e6 * 1e-14);
  x[2] += std::log(2.0);  // σ_b doubles: τ_b doubles with it at fixed τ_b/σ_b
  const auto doubled = p.material(x);
  EXPECT_NEAR(doubled.bond_tensile_strength, 60e6, 60e6 * 1e-14);
  EXPECT_NEAR(doubled.bond_shear_strength, 240e6, 240e6 * 1e-14);
  x[5] = p.log_upper()[5] + 1e-15;  // at the bound: clamped, never outside the material's range
  EXPECT_LE(p.material(x).bond_range, 2.0);
}

TEST(MicroParameters, UnknownsPerLaw) {
  EXPECT_EQ(default_unknowns("elastic-brittle", false, false).size(), 4u);
  EXPECT_EQ(default_unknowns("mohr-coulomb", true, false).size(), 6u);  // + tan φ_b, μ
  // parallel-bond adds λ and β; β's bounds keep the specimens out of the damage-dominated range.
  const auto pb = default_unknowns("parallel-bond", false, false);
  ASSERT_EQ(pb.size(), 6u);
  EXPECT_EQ(pb[4].unknown, Unknown::BondRadiusFactor);
  EXPECT_EQ(pb[5].unknown, Unknown::BondMomentFactor);
  EXPECT_EQ(pb[5].lower, tbmdem::dem::kLowestBondMomentFactor);
  EXPECT_EQ(pb[5].lower, 0.6);
  EXPECT_EQ(pb[4].lower, 0.1);  // λ over the material file's whole range
  EXPECT_EQ(pb[4].upper, 2.0);
  EXPECT_EQ(pb[5].upper, 1.0);
  EXPECT_EQ(unknown_key(Unknown::BondMomentFactor), "bond_moment_factor");
  try {
    default_unknowns("no-such-law", false, false);
    FAIL() << "unknown law accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("law 'no-such-law' is not allowed", 0), 0u) << e.what();
  }
}

TEST(MicroParameters, BadBoundsAndStartOutsideBoundsRefused) {
  EXPECT_THROW(MicroParameters(base(), {{Unknown::StiffnessRatio, 0.5, 0.4}}), InputError);
  EXPECT_THROW(MicroParameters(base(), {{Unknown::StiffnessRatio, 0.3, 0.4}}), InputError);  // start 0.2
  EXPECT_THROW(MicroParameters(base(), {{Unknown::StiffnessRatio, 0.1, 0.4}, {Unknown::StiffnessRatio, 0.1, 0.4}}),
               InputError);
}

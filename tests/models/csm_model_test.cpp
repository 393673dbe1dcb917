// CSM/CFM model (paper eq. 18) against a hand calculation, its options, its valid
// range, and the trends every cutting test shows: forces rise with p and with S.
#include "tbmdem/models/csm_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "model_fixtures.hpp"
#include "tbmdem/models/specific_energy.hpp"

using namespace tbmdem::models;
using namespace tbmdem::models::testing;

namespace {
CuttingGeometry geometry_mm(double spacing_mm, double penetration_mm) {
  return {units::from_mm(spacing_mm), units::from_mm(penetration_mm)};
}
}  // namespace

TEST(CsmModel, MatchesHandCalculationForGraniteAt80By6) {
  // Granite σc = 147.3 MPa, σt = 10.2 MPa; 17-inch disc R = 0.216 m, T = 0.019 m;
  // S = 0.080 m, p = 0.006 m; C = 2.12, ψ = 0, β = φ/2.
  //   (R − p)/R = 0.210/0.216 = 0.972222
  //   φ = acos(0.972222) = 0.236251 rad = 13.5362°
  //   √(RT) = √(0.216 · 0.019) = √0.004104 = 0.0640625 m
  //   S/(φ√(RT)) = 0.080/(0.236251 · 0.0640625) = 0.080/0.0151348 = 5.28582
  //   σc²σt = (147.3e6)² · 10.2e6 = 2.169729e16 · 10.2e6 = 2.213124e23 Pa³
  //   ∛(5.28582 · 2.213124e23) = ∛1.169817e24 = 1.053673e8 Pa
  //   P0 = 2.12 · 105.3673 MPa = 223.379 MPa
  //   F_t = P0 φ R T = 223.379e6 · 0.236251 · 0.004104 = 216.58 kN
  //   β = φ/2 = 0.118126 rad: F_N = 216.58 · cos β = 215.07 kN, F_R = 216.58 · sin β = 25.524 kN
  const CsmForces f = csm_forces(granite(), cutter_17in(), geometry_mm(80, 6));
  EXPECT_NEAR(f.contact_angle, 0.236251, 1e-6);
  EXPECT_NEAR(units::to_deg(f.contact_angle), 13.5362, 1e-4);
  EXPECT_NEAR(units::to_MPa(f.crushed_zone_pressure), 223.379, 1e-3);
  EXPECT_NEAR(units::to_kN(f.resultant), 216.58, 0.01);
  EXPECT_NEAR(f.resultant_angle, 0.118126, 1e-6);
  EXPECT_NEAR(units::to_kN(f.normal), 215.07, 0.01);
  EXPECT_NEAR(units::to_kN(f.rolling), 25.524, 0.001);
  // F_R/F_N = tan β = tan 0.118126 = 0.118678.
  EXPECT_NEAR(f.cutting_coefficient(), 0.118678, 1e-6);
  // The known magnitude: a 17-inch cutter in ~150 MPa granite carries 200–300 kN.
  EXPECT_GT(units::to_kN(f.normal), 200.0);
  EXPECT_LT(units::to_kN(f.normal), 300.0);
  // Resultant is the vector sum of its components.
  EXPECT_NEAR(std::hypot(f.normal, f.rolling), f.resultant, 1e-9 * f.resultant);
}

TEST(CsmModel, PsiDividesTheResultant) {
  // F_t(ψ) = F_t(0)/(1 + ψ): ψ = 0.2 gives 216.58/1.2 = 180.49 kN, ψ = −0.2 gives 216.58/0.8 = 270.73 kN.
  CsmOptions o;
  o.psi = 0.2;
  EXPECT_NEAR(units::to_kN(csm_forces(granite(), cutter_17in(), geometry_mm(80, 6), o).resultant), 180.485, 0.001);
  o.psi = -0.2;
  EXPECT_NEAR(units::to_kN(csm_forces(granite(), cutter_17in(), geometry_mm(80, 6), o).resultant), 270.728, 0.001);
}

TEST(CsmModel, PressureDistributionRuleMovesTheResultant) {
  // β = φ/(2 + ψ) = 0.236251/2.2 = 0.107387 rad with ψ = 0.2; F_t = 180.485 kN:
  //   F_N = 180.485 · cos 0.107387 = 179.446 kN, F_R = 180.485 · sin 0.107387 = 19.345 kN.
  CsmOptions o;
  o.psi = 0.2;
  o.beta_rule = ResultantAngleRule::PressureDistribution;
  const CsmForces f = csm_forces(granite(), cutter_17in(), geometry_mm(80, 6), o);
  EXPECT_NEAR(f.resultant_angle, 0.107387, 1e-6);
  EXPECT_NEAR(units::to_kN(f.normal), 179.446, 0.001);
  EXPECT_NEAR(units::to_kN(f.rolling), 19.345, 0.001);
  // With ψ = 0 both rules agree: φ/(2 + 0) = φ/2.
  o.psi = 0.0;
  const CsmForces g = csm_forces(granite(), cutter_17in(), geometry_mm(80, 6), o);
  const CsmForces h = csm_forces(granite(), cutter_17in(), geometry_mm(80, 6));
  EXPECT_DOUBLE_EQ(g.normal, h.normal);
  EXPECT_DOUBLE_EQ(g.rolling, h.rolling);
}

TEST(CsmModel, ScalesAsTheFormulaSays) {
  // P0 ∝ ∛(σc²): doubling σc (and keeping σt) multiplies every force by 2^(2/3) = 1.587401.
  Rock strong = granite();
  strong.ucs *= 2.0;
  const double ratio = csm_forces(strong, cutter_17in(), geometry_mm(80, 6)).normal /
                       csm_forces(granite(), cutter_17in(), geometry_mm(80, 6)).normal;
  EXPECT_NEAR(ratio, std::cbrt(4.0), 1e-12);
  // P0 ∝ ∛S: eight times the spacing doubles the forces (S = 20 mm → 160 mm).
  const double spacing_ratio = csm_forces(granite(), cutter_17in(), geometry_mm(160, 6)).rolling /
                               csm_forces(granite(), cutter_17in(), geometry_mm(20, 6)).rolling;
  EXPECT_NEAR(spacing_ratio, 2.0, 1e-12);
}

TEST(CsmModel, ForcesRiseWithPenetrationAndSpacingOverTheValidRange) {
  // Property: over the whole valid range of the 17-inch disc (T = 19 <= S <= 432 mm,
  // 0.01 mm <= p <= R/4 = 54 mm), for every ψ and β rule, F_N and F_R grow strictly with p and S.
  const Rock rock = granite();
  const DiscCutter cutter = cutter_17in();
  for (const double psi : {-0.2, 0.0, 0.2}) {
    for (const auto rule : {ResultantAngleRule::HalfContactAngle, ResultantAngleRule::PressureDistribution}) {
      CsmOptions o;
      o.psi = psi;
      o.beta_rule = rule;
      for (double s = 19.0; s <= 432.0; s += 17.0) {
        CsmForces previous = csm_forces(rock, cutter, geometry_mm(s, 0.5), o);
        for (double p = 1.0; p <= 54.0; p += 0.5) {
          const CsmForces f = csm_forces(rock, cutter, geometry_mm(s, p), o);
          ASSERT_GT(f.normal, previous.normal) << "S " << s << " p " << p;
          ASSERT_GT(f.rolling, previous.rolling) << "S " << s << " p " << p;
          ASSERT_TRUE(std::isfinite(f.normal) && std::isfinite(f.rolling));
          previous = f;
        }
      }
      for (double p = 0.5; p <= 54.0; p += 1.5) {
        CsmForces previous = csm_forces(rock, cutter, geometry_mm(19.0, p), o);
        for (double s = 25.0; s <= 432.0; s += 6.0) {
          const CsmForces f = csm_forces(rock, cutter, geometry_mm(s, p), o);
          ASSERT_GT(f.normal, previous.normal) << "S " << s << " p " << p;
          ASSERT_GT(f.rolling, previous.rolling) << "S " << s << " p " << p;
          previous = f;
        }
      }
    }
  }
}

TEST(CsmModel, RefusesPenetrationOutsideTheValidRange) {
  const DiscCutter c = cutter_17in();
  EXPECT_EQ(input_error([&] { csm_forces(granite(), c, geometry_mm(80, 0)); }),
            "penetration_mm (penetration) = 0 is not allowed: it must be in [0.01, 54], at most a quarter of the "
            "disc radius R = 216 mm.");
  EXPECT_NO_THROW(csm_forces(granite(), c, geometry_mm(80, 0.01)));
  EXPECT_THROW(csm_forces(granite(), c, geometry_mm(80, 0.0099)), tbmdem::InputError);
  EXPECT_NO_THROW(csm_forces(granite(), c, geometry_mm(80, 54)));
  const std::string deep = input_error([&] { csm_forces(granite(), c, geometry_mm(80, 54.5)); });
  EXPECT_NE(deep.find("penetration_mm (penetration) = 54.5 "), std::string::npos) << deep;
  const std::string negative = input_error([&] { csm_forces(granite(), c, geometry_mm(80, -1)); });
  EXPECT_NE(negative.find("= -1 "), std::string::npos) << negative;
  const std::string nan = input_error([&] { csm_forces(granite(), c, geometry_mm(80, NAN)); });
  EXPECT_NE(nan.find("= NaN "), std::string::npos) << nan;
}

TEST(CsmModel, RefusesSpacingBelowTheTipWidthOrAboveTheDiameter) {
  const DiscCutter c = cutter_17in();
  EXPECT_EQ(input_error([&] { csm_forces(granite(), c, geometry_mm(18, 6)); }),
            "spacing_mm (spacing) = 18 is not allowed: it must be in [19, 432], from the tip width T = 19 mm to the "
            "disc diameter 2R = 432 mm.");
  EXPECT_NO_THROW(csm_forces(granite(), c, geometry_mm(19, 6)));
  EXPECT_NO_THROW(csm_forces(granite(), c, geometry_mm(432, 6)));
  const std::string wide = input_error([&] { csm_forces(granite(), c, geometry_mm(433, 6)); });
  EXPECT_NE(wide.find("spacing_mm (spacing) = 433 "), std::string::npos) << wide;
  // Commands pass their flags as the labels.
  const std::string flag = input_error([&] { geometry_mm(5, 6).validate(c, "--spacing-mm", "--penetration-mm"); });
  EXPECT_EQ(flag.rfind("--spacing-mm (spacing) = 5 is not allowed", 0), 0u) << flag;
}

TEST(CsmModel, RefusesOptionsOutsideTheirRange) {
  CsmOptions o;
  o.psi = 0.3;
  EXPECT_EQ(input_error([&] { csm_forces(granite(), cutter_17in(), geometry_mm(80, 6), o); }),
            "psi (pressure distribution constant) = 0.3 is not allowed: it must be in [-0.2, 0.2].");
  o.psi = 0.0;
  o.coefficient = 0.0;
  EXPECT_EQ(input_error([&] { o.validate(); }),
            "coefficient (crushed-zone pressure constant C) = 0 is not allowed: it must be in [0.1, 10].");
  EXPECT_EQ(input_error([&] { parse_resultant_angle_rule("third", "--beta-rule"); }),
            "--beta-rule = 'third' is not allowed: it must be 'half' (beta = phi/2) or 'psi' (beta = phi/(2 + psi)).");
  EXPECT_EQ(parse_resultant_angle_rule("psi"), ResultantAngleRule::PressureDistribution);
  EXPECT_EQ(resultant_angle_rule_key(ResultantAngleRule::HalfContactAngle), "half");
}

TEST(CsmModel, ValidatesRockAndCutterFirst) {
  Rock r = granite();
  r.bts = r.ucs * 2.0;
  const std::string m = input_error([&] { csm_forces(r, cutter_17in(), geometry_mm(80, 6)); });
  EXPECT_NE(m.find("bts_MPa"), std::string::npos) << m;
}

TEST(SpecificEnergy, IsRollingForceOverCutArea) {
  // SE = F_R/(p S) = 25 524.49 N / (0.006 m · 0.080 m) = 25 524.49/4.8e-4 = 5.317602e7 J/m³
  //    = 5.317602e7/3.6e6 = 14.7711 kWh/m³.
  const CuttingGeometry g = geometry_mm(80, 6);
  const double se = specific_energy(25524.49, g);
  EXPECT_NEAR(se, 5.317602e7, 1.0);
  EXPECT_NEAR(units::to_kWh_per_m3(se), 14.7711, 1e-4);
  // Same through the CSM forces.
  EXPECT_NEAR(units::to_kWh_per_m3(specific_energy(csm_forces(granite(), cutter_17in(), g).rolling, g)), 14.7711, 1e-4);
  EXPECT_EQ(specific_energy(0.0, g), 0.0);
}

TEST(SpecificEnergy, RefusesBadInput) {
  EXPECT_EQ(input_error([&] { specific_energy(-1000.0, geometry_mm(80, 6)); }),
            "rolling_kN (rolling force) = -1 is not allowed: it must be finite and at least 0.");
  EXPECT_EQ(input_error([&] { specific_energy(1000.0, geometry_mm(80, 0)); }),
            "penetration_mm (penetration) = 0 is not allowed: it must be finite and greater than 0.");
  EXPECT_EQ(input_error([&] { specific_energy(1000.0, geometry_mm(0, 6)); }),
            "spacing_mm (spacing) = 0 is not allowed: it must be finite and greater than 0.");
}

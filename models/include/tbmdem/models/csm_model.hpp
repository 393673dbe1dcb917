#pragma once
// CSM/CFM cutter forces (Colorado School of Mines model, Rostami 1997; paper §4.4,
// eq. 18): the zero-cost fidelity level and the cross-check for every DEM result.
//
//   φ  = acos((R − p)/R)                         contact angle, rad
//   P0 = C · ∛(S σc² σt / (φ √(R T)))           crushed-zone pressure, Pa (C = 2.12)
//   F_t = P0 φ R T / (1 + ψ)                     resultant force, N (eq. 18)
//   F_N = F_t cos β,  F_R = F_t sin β            normal and rolling force, N
//   β  = φ/2 (default) or φ/(2 + ψ)              angle of F_t from the vertical
//
// S/√(RT) is dimensionless, so P0 carries the unit of ∛(σc² σt): the formula holds
// in any consistent unit system and C = 2.12 is dimensionless; here everything is SI.
// The model gives no side force (F_S = 0).

#include <string_view>

#include "tbmdem/models/cutting_geometry.hpp"
#include "tbmdem/models/disc_cutter.hpp"
#include "tbmdem/models/rock.hpp"

namespace tbmdem::models {

/// Where the resultant F_t points inside the contact arc, measured from the vertical.
enum class ResultantAngleRule {
  HalfContactAngle,      ///< β = φ/2: F_t through the middle of the arc (DESIGN.md default)
  PressureDistribution,  ///< β = φ/(2 + ψ): shifted by the pressure distribution (Rostami 1997)
};

/// "half" or "psi", as the command line spells them.
std::string_view resultant_angle_rule_key(ResultantAngleRule rule);
/// Inverse of resultant_angle_rule_key(); throws InputError naming `label` otherwise.
ResultantAngleRule parse_resultant_angle_rule(std::string_view text, std::string_view label = "beta_rule");

/// Rostami's constant C of the crushed-zone pressure, dimensionless.
inline constexpr double kCrushedZonePressureCoefficient = 2.12;
/// Default ψ: a uniform pressure over the contact arc. The paper gives ψ from −0.2
/// to 0.2, decreasing as the tip widens; a 19–20 mm tip is the middle of the CCS
/// range (12.7 to 25.4 mm), and ψ = 0 lies in the middle of ψ's range. It is also the
/// cautious choice for sizing: ψ = +0.2 would cut every force by 1/1.2.
inline constexpr double kDefaultPressureDistributionPsi = 0.0;
/// The range the paper gives for ψ; the model is not used outside it.
inline constexpr double kMinPressureDistributionPsi = -0.2;
inline constexpr double kMaxPressureDistributionPsi = 0.2;

struct CsmOptions {
  double psi = kDefaultPressureDistributionPsi;  ///< ψ, in [−0.2, 0.2]
  ResultantAngleRule beta_rule = ResultantAngleRule::HalfContactAngle;
  double coefficient = kCrushedZonePressureCoefficient;  ///< C, in [0.1, 10]

  /// Throws InputError naming the option (psi, coefficient), its value and range.
  void validate() const;
};

/// One cutter's forces from the CSM model, SI.
struct CsmForces {
  double contact_angle = 0.0;          ///< φ, rad, at most acos(3/4) = 0.7227 for p <= R/4
  double crushed_zone_pressure = 0.0;  ///< P0, Pa
  double resultant = 0.0;              ///< F_t, N (eq. 18)
  double resultant_angle = 0.0;        ///< β, rad from the vertical
  double normal = 0.0;                 ///< F_N = F_t cos β, N (upward reaction on the cutter)
  double rolling = 0.0;                ///< F_R = F_t sin β, N (against the cutting direction)

  double cutting_coefficient() const { return rolling / normal; }  ///< F_R/F_N = tan β
};

/// The CSM forces for `rock` cut by `cutter` at `geometry`. Validates all four
/// inputs first (InputError): rock and cutter fields, 0.01 mm <= p <= R/4, T <= S <= 2R, ψ.
CsmForces csm_forces(const Rock& rock, const DiscCutter& cutter, const CuttingGeometry& geometry,
                     const CsmOptions& options = {});

}  // namespace tbmdem::models

#include "tbmdem/models/csm_model.hpp"

#include <cmath>
#include <string>

namespace tbmdem::models {

std::string_view resultant_angle_rule_key(ResultantAngleRule rule) {
  return rule == ResultantAngleRule::HalfContactAngle ? "half" : "psi";
}

ResultantAngleRule parse_resultant_angle_rule(std::string_view text, std::string_view label) {
  if (text == "half") return ResultantAngleRule::HalfContactAngle;
  if (text == "psi") return ResultantAngleRule::PressureDistribution;
  throw InputError(std::string(label) + " = '" + std::string(text) +
                   "' is not allowed: it must be 'half' (beta = phi/2) or 'psi' (beta = phi/(2 + psi)).");
}

void CsmOptions::validate() const {
  require_in_range("psi (pressure distribution constant)", psi, kMinPressureDistributionPsi,
                   kMaxPressureDistributionPsi);
  require_in_range("coefficient (crushed-zone pressure constant C)", coefficient, 0.1, 10.0);
  if (beta_rule != ResultantAngleRule::HalfContactAngle && beta_rule != ResultantAngleRule::PressureDistribution)
    throw InputError("beta_rule = " + std::to_string(int(beta_rule)) + " is not allowed: it must be 'half' or 'psi'.");
}

CsmForces csm_forces(const Rock& rock, const DiscCutter& cutter, const CuttingGeometry& geometry,
                     const CsmOptions& options) {
  rock.validate();
  cutter.validate();
  geometry.validate(cutter);
  options.validate();

  const double R = cutter.radius();
  const double T = cutter.tip_width;
  const double S = geometry.spacing;
  const double p = geometry.penetration;

  CsmForces f;
  // φ = acos((R − p)/R), written as 2·asin(√(p/2R)) (1 − cos φ = 2 sin²(φ/2) = p/R),
  // which stays exact for p << R where (R − p)/R rounds towards 1.
  f.contact_angle = 2.0 * std::asin(std::sqrt(p / (2.0 * R)));
  const double phi = f.contact_angle;
  f.crushed_zone_pressure =
      options.coefficient * std::cbrt(S * rock.ucs * rock.ucs * rock.bts / (phi * std::sqrt(R * T)));
  f.resultant = f.crushed_zone_pressure * phi * R * T / (1.0 + options.psi);  // eq. 18
  f.resultant_angle = options.beta_rule == ResultantAngleRule::HalfContactAngle ? phi / 2.0 : phi / (2.0 + options.psi);
  f.normal = f.resultant * std::cos(f.resultant_angle);
  f.rolling = f.resultant * std::sin(f.resultant_angle);
  return f;
}

}  // namespace tbmdem::models

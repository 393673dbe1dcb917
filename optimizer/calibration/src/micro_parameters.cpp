#include "tbmdem/calibration/micro_parameters.hpp"

#include <algorithm>
#include <cmath>

#include "tbmdem/laws/law_registry.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::calibration {

namespace {

double& member(models::DemMaterial& m, Unknown u) {
  switch (u) {
    case Unknown::BondModulus:
      return m.bond_youngs_modulus;
    case Unknown::StiffnessRatio:
      return m.stiffness_ratio;
    case Unknown::TensileStrength:
      return m.bond_tensile_strength;
    case Unknown::BondFriction:
      return m.bond_friction_coefficient;
    case Unknown::ContactFriction:
      return m.friction;
    case Unknown::BondRange:
      return m.bond_range;
    case Unknown::BondRadiusFactor:
      return m.bond_radius_factor;
    case Unknown::BondMomentFactor:
      return m.bond_moment_factor;
    case Unknown::ShearToTensile:
      break;  // a ratio, no member
  }
  throw std::logic_error("unknown without a material member");
}

}  // namespace

std::string unknown_key(Unknown u) {
  switch (u) {
    case Unknown::BondModulus:
      return "bond_youngs_modulus_GPa";
    case Unknown::StiffnessRatio:
      return "stiffness_ratio";
    case Unknown::TensileStrength:
      return "bond_tensile_strength_MPa";
    case Unknown::ShearToTensile:
      return "shear_to_tensile_ratio";
    case Unknown::BondFriction:
      return "bond_friction_coefficient";
    case Unknown::ContactFriction:
      return "friction";
    case Unknown::BondRange:
      return "bond_range";
    case Unknown::BondRadiusFactor:
      return "bond_radius_factor";
    case Unknown::BondMomentFactor:
      return "bond_moment_factor";
  }
  return "";
}

double unknown_in_key_unit(Unknown u, double value) {
  if (u == Unknown::BondModulus) return value / 1e9;
  if (u == Unknown::TensileStrength) return value / 1e6;
  return value;
}

double unknown_value(const models::DemMaterial& m, Unknown u) {
  if (u == Unknown::ShearToTensile) return m.bond_shear_strength / m.bond_tensile_strength;
  return member(const_cast<models::DemMaterial&>(m), u);
}

MicroParameters::MicroParameters(models::DemMaterial base, std::vector<UnknownSpec> free)
    : base_(std::move(base)), free_(std::move(free)) {
  for (std::size_t i = 0; i < free_.size(); ++i) {
    const auto& s = free_[i];
    const std::string key = unknown_key(s.unknown);
    if (!(s.lower > 0.0 && s.upper > s.lower && std::isfinite(s.upper)))
      throw InputError("bounds of " + key + " [" + format_number(unknown_in_key_unit(s.unknown, s.lower)) + ", " +
                       format_number(unknown_in_key_unit(s.unknown, s.upper)) +
                       "] are not allowed: they must satisfy 0 < lower < upper.");
    for (std::size_t j = 0; j < i; ++j)
      if (free_[j].unknown == s.unknown) throw InputError(key + " is listed twice: each unknown may be free once.");
    const double v = unknown_value(base_, s.unknown);
    if (!(v >= s.lower && v <= s.upper))
      throw InputError("start value " + key + " = " + format_number(unknown_in_key_unit(s.unknown, v)) +
                       " is not allowed: it must be within its bounds [" +
                       format_number(unknown_in_key_unit(s.unknown, s.lower)) + ", " +
                       format_number(unknown_in_key_unit(s.unknown, s.upper)) + "].");
  }
}

std::vector<double> MicroParameters::log_values() const { return std::vector<double>(free_.size(), 0.0); }
std::vector<double> MicroParameters::log_lower() const {
  std::vector<double> x;
  for (const auto& s : free_) x.push_back(std::log(s.lower / unknown_value(base_, s.unknown)));
  return x;
}
std::vector<double> MicroParameters::log_upper() const {
  std::vector<double> x;
  for (const auto& s : free_) x.push_back(std::log(s.upper / unknown_value(base_, s.unknown)));
  return x;
}

models::DemMaterial MicroParameters::material(const std::vector<double>& log_values) const {
  if (log_values.size() != free_.size()) throw std::logic_error("MicroParameters: wrong number of values");
  models::DemMaterial m = base_;
  double shear_to_tensile = base_.bond_shear_strength / base_.bond_tensile_strength;
  for (std::size_t i = 0; i < free_.size(); ++i) {
    const double v = std::clamp(unknown_value(base_, free_[i].unknown) * std::exp(log_values[i]), free_[i].lower,
                                free_[i].upper);  // exp may miss a bound by an ulp
    if (free_[i].unknown == Unknown::ShearToTensile)
      shear_to_tensile = v;
    else
      member(m, free_[i].unknown) = v;
  }
  m.bond_shear_strength = shear_to_tensile * m.bond_tensile_strength;
  return m;
}

std::vector<std::string> calibratable_laws() {
  std::vector<std::string> names;
  for (const auto* law : dem::contact_laws())
    if (law->bonds) names.push_back(law->name);
  return names;
}

namespace {
/// The unknown that fits a law's parameter `key`.
Unknown unknown_of_law_parameter(const std::string& law, const std::string& key) {
  if (key == "bond_friction_coefficient") return Unknown::BondFriction;
  if (key == "bond_radius_factor") return Unknown::BondRadiusFactor;
  if (key == "bond_moment_factor") return Unknown::BondMomentFactor;
  throw InputError("law '" + law + "' asks the calibration to fit " + key + ", which it cannot: it fits " +
                   "bond_friction_coefficient, bond_radius_factor and bond_moment_factor besides E_c, k_t/k_n, " +
                   "σ_b and τ_b/σ_b.");
}
}  // namespace

std::vector<UnknownSpec> default_unknowns(const std::string& law, bool free_friction, bool free_bond_range) {
  const auto laws = calibratable_laws();
  if (std::find(laws.begin(), laws.end(), law) == laws.end()) {
    std::string known;
    for (const auto& l : laws) known += (known.empty() ? "" : ", ") + l;
    throw InputError("law '" + law + "' is not allowed: the calibration knows " + known + ".");
  }
  // Bounds wide enough for any rock, narrow enough to keep the lab tests meaningful
  // (ξ ≤ 1: a bond stiffer in shear than in tension has no use; ν > 0 needs ξ < 1).
  std::vector<UnknownSpec> u{{Unknown::BondModulus, 0.1e9, 2000e9},
                             {Unknown::StiffnessRatio, 0.01, 1.0},
                             {Unknown::TensileStrength, 0.01e6, 10000e6},
                             {Unknown::ShearToTensile, 0.25, 20.0}};
  // The law's own unknowns, in its table's order, with its table's bounds.
  for (const auto& p : dem::contact_law(law).parameters)
    if (p.calibration && p.calibration->fitted)
      u.push_back({unknown_of_law_parameter(law, p.key), p.calibration->lower, p.calibration->upper});
  if (free_friction) u.push_back({Unknown::ContactFriction, 0.05, 5.0});
  if (free_bond_range) u.push_back({Unknown::BondRange, 1.0, 2.0});
  return u;
}

}  // namespace tbmdem::calibration

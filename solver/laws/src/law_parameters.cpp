#include "tbmdem/laws/law_parameters.hpp"

#include <limits>

namespace tbmdem::dem::law_rows {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();

LawParameterSpec ranged(std::string key, std::string unit, std::string meaning, std::string label, double lower,
                        double upper, std::optional<double> fallback = std::nullopt) {
  LawParameterSpec s;
  s.key = std::move(key);
  s.unit = std::move(unit);
  s.meaning = std::move(meaning);
  s.label = std::move(label);
  s.lower = lower;
  s.upper = upper;
  s.default_value = fallback;
  return s;
}
LawParameterSpec positive(std::string key, std::string unit, std::string meaning, std::string label) {
  LawParameterSpec s = ranged(std::move(key), std::move(unit), std::move(meaning), std::move(label), 0.0, kInfinity);
  s.positive = true;
  return s;
}
}  // namespace

LawParameterSpec bond_youngs_modulus() {
  return positive("youngs_modulus_Pa", "Pa", "bond modulus E_c: k_n = E_c·A/L", "youngs_modulus (Pa)");
}
LawParameterSpec bond_stiffness_ratio() {
  return ranged("stiffness_ratio", "1", "shear to normal stiffness k_t/k_n", "stiffness_ratio (k_t/k_n)", 0.0, 1.0);
}
LawParameterSpec bond_tensile_strength() {
  return positive("tensile_strength_Pa", "Pa", "bond tensile strength σ_b: R_n = σ_b·A (eq. 14)",
                  "tensile_strength (Pa)");
}
LawParameterSpec bond_shear_strength() {
  return positive("shear_strength_Pa", "Pa", "bond shear strength τ_b: R_t = τ_b·A (eq. 15)", "shear_strength (Pa)");
}
LawParameterSpec bond_friction_coefficient(std::optional<double> fallback) {
  return ranged("bond_friction_coefficient", "1", "bond friction coefficient tan φ_b: R_t grows by tan φ_b·σ_c",
                "friction_coefficient (tan of the bond friction angle)", 0.0, 10.0, fallback);
}
LawParameterSpec contact_youngs_modulus() {
  LawParameterSpec s =
      positive("contact_youngs_modulus_Pa", "Pa", "modulus of unbonded contacts (default: E_c)", "youngs_modulus (Pa)");
  s.default_from = "youngs_modulus_Pa";
  return s;
}
LawParameterSpec contact_stiffness_ratio() {
  LawParameterSpec s = ranged("contact_stiffness_ratio", "1", "k_t/k_n of unbonded contacts (default: the bond's)",
                              "stiffness_ratio (k_t/k_n)", 0.0, 1.0);
  s.default_from = "stiffness_ratio";
  return s;
}
LawParameterSpec contact_friction() {
  return ranged("friction", "1", "friction coefficient μ of unbonded contacts (eq. 17)", "friction", 0.0, 100.0);
}
LawParameterSpec rolling_friction() {
  return ranged("rolling_friction", "1", "rolling-resistance coefficient μ_r of unbonded contacts",
                "rolling_friction (rolling-resistance coefficient)", 0.0, 1.0, 0.0);
}
LawParameterSpec damping_ratio() {
  return ranged("damping_ratio", "1", "contact damping c_n, fraction of critical", "ratio (fraction of critical)", 0.0,
                1.0, 0.0);
}

LawParameterSpec own_row(std::string key, std::string unit, std::string meaning, std::string label, double lower,
                         double upper, double fallback, CalibrationRange calibration) {
  LawParameterSpec s =
      ranged(std::move(key), std::move(unit), std::move(meaning), std::move(label), lower, upper, fallback);
  s.calibration = calibration;
  return s;
}

}  // namespace tbmdem::dem::law_rows

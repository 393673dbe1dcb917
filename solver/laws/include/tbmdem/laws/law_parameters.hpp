#pragma once
// The rows of the parameter tables that several laws share: a bond's E_c, k_t/k_n,
// σ_b, τ_b and tan φ_b, an unbonded contact's E_c, k_t/k_n, μ and μ_r, the contact
// damping's ratio. Each range is written here once; the pieces' validate() and the
// laws' tables both use these rows.

#include "tbmdem/laws/law_registry.hpp"

namespace tbmdem::dem::law_rows {

LawParameterSpec bond_youngs_modulus();    ///< youngs_modulus_Pa, E_c > 0
LawParameterSpec bond_stiffness_ratio();   ///< stiffness_ratio, k_t/k_n in [0, 1]
LawParameterSpec bond_tensile_strength();  ///< tensile_strength_Pa, σ_b > 0
LawParameterSpec bond_shear_strength();    ///< shear_strength_Pa, τ_b > 0
/// bond_friction_coefficient, tan φ_b in [0, 10]; `fallback` its default (none: required).
LawParameterSpec bond_friction_coefficient(std::optional<double> fallback);
LawParameterSpec contact_youngs_modulus();   ///< contact_youngs_modulus_Pa, default: the bond's
LawParameterSpec contact_stiffness_ratio();  ///< contact_stiffness_ratio, default: the bond's
LawParameterSpec contact_friction();         ///< friction, μ in [0, 100]
LawParameterSpec rolling_friction();         ///< rolling_friction, μ_r in [0, 1], default 0
LawParameterSpec damping_ratio();            ///< damping_ratio, c_n in [0, 1], default 0

/// A row of a law's own parameter: range [lower, upper], its default, and the range a
/// calibration starts in (and whether it fits it).
LawParameterSpec own_row(std::string key, std::string unit, std::string meaning, std::string label, double lower,
                         double upper, double fallback, CalibrationRange calibration);

/// Checks the fields every bond has (E_c, k_t/k_n, σ_b, τ_b) against their rows.
template <class Bond>
void check_bond_fields(const Bond& bond, const std::string& prefix) {
  bond_youngs_modulus().check(prefix, bond.youngs_modulus);
  bond_stiffness_ratio().check(prefix, bond.stiffness_ratio);
  bond_tensile_strength().check(prefix, bond.tensile_strength);
  bond_shear_strength().check(prefix, bond.shear_strength);
}

/// Lists the fields every bond has (E_c, k_t/k_n, σ_b, τ_b) under their rows' keys.
template <class Bond>
void describe_bond_fields(const Bond& bond, RunIdentity& id) {
  id.add(bond_youngs_modulus().key, bond.youngs_modulus);
  id.add(bond_stiffness_ratio().key, bond.stiffness_ratio);
  id.add(bond_tensile_strength().key, bond.tensile_strength);
  id.add(bond_shear_strength().key, bond.shear_strength);
}

}  // namespace tbmdem::dem::law_rows

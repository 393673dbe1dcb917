#pragma once
// The unknowns of a calibration and where they live in a material. Every unknown is
// searched as x = ln(value/start value) between bounds, so a step means the same
// relative change for a modulus in GPa and a ratio near 1, and x = 0 at the start
// (Ceres' parameter tolerance is relative to |x|: no offset from the units).
//
// Dimensional analysis (data/materials/granite-initial.md): at fixed geometry the
// lab properties are E = E_c·f(ξ, …), ν = h(ξ, …), UCS, BTS = σ_b·g(ξ, τ_b/σ_b,
// tan φ_b, μ, …). So the bond strengths are unknowns σ_b (a *scale*) and τ_b/σ_b (a
// *shape*), and E_c and σ_b are pure scales: E ∝ E_c, UCS and BTS ∝ σ_b, and
// nothing else moves with them. The solver may use that to get their derivatives
// without a simulation (Calibration "dimensional" Jacobian).

#include <string>
#include <vector>

#include "tbmdem/models/dem_material.hpp"

namespace tbmdem::calibration {

enum class Unknown {
  BondModulus,       ///< E_c, Pa — scale of E
  StiffnessRatio,    ///< ξ = k_t/k_n — shape: sets ν (and E/E_c)
  TensileStrength,   ///< σ_b, Pa — scale of UCS and BTS (τ_b follows at fixed τ_b/σ_b)
  ShearToTensile,    ///< τ_b/σ_b — shape
  BondFriction,      ///< tan φ_b of the mohr-coulomb law — shape
  ContactFriction,   ///< μ of unbonded contacts — shape (fixed from the rock unless freed)
  BondRange,         ///< bonding distance factor — shape (changes the bond network)
  BondRadiusFactor,  ///< λ of the parallel-bond law (bond radius λ·r_min) — shape
  BondMomentFactor,  ///< β of the parallel-bond law (share of the moments in the strength) — shape:
                     ///< lower β raises UCS/BTS, below ≈ 0.55 the specimens turn damage-dominated
};


struct UnknownSpec {
  Unknown unknown;
  double lower, upper;  ///< bounds, in the value's own unit (SI or dimensionless)
};

/// A material with some of its micro-parameters free.
class MicroParameters {
 public:
  /// `base` supplies everything that is not free. Throws InputError for bounds that
  /// are not 0 < lower < upper, an unknown listed twice, or a base value outside
  /// its bounds.
  MicroParameters(models::DemMaterial base, std::vector<UnknownSpec> free);

  std::size_t size() const { return free_.size(); }
  const std::vector<UnknownSpec>& unknowns() const { return free_; }
  const models::DemMaterial& base() const { return base_; }

  /// x of the base material: zeros.
  std::vector<double> log_values() const;
  /// ln(bound/start value).
  std::vector<double> log_lower() const;
  std::vector<double> log_upper() const;
  /// The material at x: value = start·exp(x) (τ_b = (τ_b/σ_b)·σ_b).
  models::DemMaterial material(const std::vector<double>& log_values) const;

  /// Unknown is a pure scale of the lab properties (E_c or σ_b).
  static bool is_scale(Unknown u) { return u == Unknown::BondModulus || u == Unknown::TensileStrength; }

 private:
  models::DemMaterial base_;
  std::vector<UnknownSpec> free_;
};

/// "bond_youngs_modulus_GPa", "stiffness_ratio", ... the material-file key (or
/// "shear_to_tensile_ratio" for τ_b/σ_b).
std::string unknown_key(Unknown u);
/// The value in the key's unit.
double unknown_in_key_unit(Unknown u, double value);
/// The unknown's value in a material.
double unknown_value(const models::DemMaterial& m, Unknown u);

/// The default unknowns and bounds of a registered bond law: E_c, ξ, σ_b, τ_b/σ_b, then
/// the parameters its table marks as fitted, with the table's bounds (tan φ_b for
/// mohr-coulomb; λ and β for parallel-bond); μ and the bond range when asked. InputError
/// for a law the calibration does not know.
std::vector<UnknownSpec> default_unknowns(const std::string& law, bool free_friction, bool free_bond_range);
/// Laws that can be calibrated: every registered law that bonds.
std::vector<std::string> calibratable_laws();

}  // namespace tbmdem::calibration

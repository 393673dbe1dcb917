#pragma once
// What a calibration aims at: a rock's UCS, BTS, E and ν (paper Table 1), how much
// each counts (weights) and how close is close enough (tolerances). The residuals
// are relative, r_i = w_i·(achieved_i/target_i − 1), so the four properties are
// comparable whatever their units.

#include <array>
#include <string>

#include "tbmdem/models/rock.hpp"
#include "tbmdem/scenes/lab_properties.hpp"

namespace tbmdem::calibration {

/// The four fitted properties, in residual order.
enum class Property : int { Ucs = 0, Bts = 1, YoungsModulus = 2, PoissonRatio = 3 };
inline constexpr int kPropertyCount = 4;
/// JSON/TOML keys with units: ucs_MPa, bts_MPa, youngs_modulus_GPa, poisson_ratio.
const std::array<std::string, kPropertyCount>& property_keys();
/// The property in its key's unit (MPa, MPa, GPa, 1).
double in_key_unit(const dem::LabProperties& p, Property property);
std::array<double, kPropertyCount> in_key_units(const dem::LabProperties& p);

struct CalibrationTargets {
  dem::LabProperties target;  ///< SI (ucs, bts, youngs_modulus in Pa)
  /// w_i of the relative residuals; 0 drops a property from the fit. Defaults: all 1.
  std::array<double, kPropertyCount> weights{1.0, 1.0, 1.0, 1.0};
  /// Calibration stops early once every |achieved/target − 1| ≤ relative_tolerance
  /// (UCS, BTS, E) and |ν − ν_target| ≤ poisson_tolerance (absolute).
  double relative_tolerance = 0.02;
  double poisson_tolerance = 0.01;

  /// Refuses, with one sentence, ν ≥ 0.5, BTS ≥ UCS, a negative or all-zero weight,
  /// a tolerance out of range.
  void validate() const;
  /// r_i = w_i·(a_i/t_i − 1).
  std::array<double, kPropertyCount> residuals(const dem::LabProperties& achieved) const;
  /// a_i/t_i − 1 (unweighted).
  std::array<double, kPropertyCount> relative_errors(const dem::LabProperties& achieved) const;
  /// Every property within its tolerance (weight-0 properties ignored).
  bool within_tolerance(const dem::LabProperties& achieved) const;
};

/// Targets from a validated rock (its UCS, BTS, E, ν) with default weights.
CalibrationTargets targets_from_rock(const models::Rock& rock);

}  // namespace tbmdem::calibration

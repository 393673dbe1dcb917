#pragma once
// Specific energy (paper eq. 1): the energy to excavate a unit volume of rock,
// SE = F_R·l / (p·S·l) = F_R / (p·S). Only the rolling force does work along the
// cut; the normal force moves the cutter p per pass and is left out (paper §2.1).
// SI: J/m³ (= Pa). Reports use kWh/m³ = J/m³ / 3.6e6 (units::to_kWh_per_m3).

#include "tbmdem/models/cutting_geometry.hpp"

namespace tbmdem::models {

/// SE = F_R/(p·S) in J/m³ for a rolling force in N. Throws InputError unless
/// F_R >= 0 and S, p > 0 (all finite).
double specific_energy(double rolling_force, const CuttingGeometry& geometry);

}  // namespace tbmdem::models

#include "tbmdem/models/specific_energy.hpp"

#include "tbmdem/models/units.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::models {

double specific_energy(double rolling_force, const CuttingGeometry& geometry) {
  require_non_negative("rolling_kN (rolling force)", units::to_kN(rolling_force));
  require_positive("spacing_mm (spacing)", units::to_mm(geometry.spacing));
  require_positive("penetration_mm (penetration)", units::to_mm(geometry.penetration));
  return rolling_force / (geometry.penetration * geometry.spacing);  // eq. 1
}

}  // namespace tbmdem::models

#include "tbmdem/scenes/cutting_speed.hpp"

#include <cmath>

namespace tbmdem::dem {

double bond_strength_wave_speed(const models::DemMaterial& material) {
  return material.bond_tensile_strength / std::sqrt(material.density * material.bond_youngs_modulus);
}

double cutting_speed_number(double speed, const models::DemMaterial& material) {
  return speed / bond_strength_wave_speed(material);
}

}  // namespace tbmdem::dem

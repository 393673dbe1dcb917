#pragma once
// The small elastic-brittle material the calibration lab tests start from.
#include "tbmdem/models/dem_material.hpp"

namespace tbmdem::test {

inline models::DemMaterial small_granite_like() {
  models::DemMaterial m;
  m.name = "known";
  m.law = "elastic-brittle";
  m.bond_youngs_modulus = 50e9;
  m.stiffness_ratio = 0.25;
  m.bond_tensile_strength = 20e6;
  m.bond_shear_strength = 40e6;
  m.friction = 0.879;
  m.density = 2650;
  m.damping_ratio = 0.05;
  m.local_damping = 0.7;
  m.radius_mean = 4e-3;
  m.radius_spread = 0.1;
  m.porosity = 0.4;
  m.bond_range = 1.05;
  return m;
}

}  // namespace tbmdem::test

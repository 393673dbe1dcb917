#pragma once
// A small disc and granite-initial's micro-parameters on 3 mm spheres: a linear cut
// of a few hundred to a thousand spheres, seconds in Release (tests/stability; the
// same scene as tests/lab/linear_cutting_test.cpp, which may use this header).

#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/models/disc_cutter.hpp"
#include "tbmdem/scenes/platen_loading.hpp"

namespace tbmdem::test {

/// A 100 mm disc with a 10 mm tip (the smallest the cutter file accepts).
inline models::DiscCutter small_cutter() {
  models::DiscCutter c;
  c.name = "test disc";
  c.diameter = 0.100;
  c.tip_width = 0.010;
  c.tip_fillet_radius = 0.002;
  c.flank_half_angle = 20.0 * dem::kPi / 180.0;
  c.rated_load = 100e3;
  c.max_rim_speed = 165.0 / 60.0;
  return c;
}

/// granite-initial's bond modulus E_c and tensile strength σ_b, Pa.
inline constexpr double kSmallSceneBondModulus = 76.5e9, kSmallSceneBondStrength = 33e6;

/// granite-initial on 3 mm spheres; without bonds (sand) when `bonded` is false.
inline dem::LabMaterial small_scene_rock(bool bonded = true) {
  dem::LabMaterial m;
  constexpr double E = kSmallSceneBondModulus;
  if (bonded)
    m.law = dem::make_elastic_brittle_law({E, 0.19, kSmallSceneBondStrength, 2.0 * kSmallSceneBondStrength},
                                          {E, 0.19, 0.879}, {0.05});
  else
    m.law = dem::make_frictional_contact_law({E, 0.19, 0.879}, {0.05});
  m.assembly.radii = {3e-3, 0.1};
  m.local_damping = 0.7;
  return m;
}

}  // namespace tbmdem::test

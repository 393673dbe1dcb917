#pragma once
// Fidelity presets of the linear cutting test (DESIGN.md "Fidelity"): the sphere
// radius, the cutter speed and the steady length of each pass. The micro-parameters
// are resolution-independent by construction, so a preset may re-size a material's
// spheres; a calibration per resolution (issue 6) makes each preset match the rock.
// The numbers are first choices, to be re-derived from `tbm study fidelity` (issue 8).

#include <string>
#include <vector>

namespace tbmdem::dem {

struct CuttingPreset {
  std::string name;
  double radius;         ///< mean sphere radius, m (0: the material's own)
  double speed;          ///< cutter speed, m/s
  double steady_length;  ///< steady part of each pass, m
  std::string purpose;
};

/// coarse (4 mm spheres, 5 m/s, 30 mm steady: a minute on two cores), paper (the
/// material's 2.7 mm, 5 m/s, 120 mm), fine (2 mm, 2 m/s, 120 mm).
const std::vector<CuttingPreset>& cutting_presets();
/// The preset of that name; InputError naming the known ones otherwise.
const CuttingPreset& cutting_preset(const std::string& name);

}  // namespace tbmdem::dem

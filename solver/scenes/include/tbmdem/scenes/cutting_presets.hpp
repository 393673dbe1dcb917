#pragma once
// Fidelity presets of the linear cutting test (DESIGN.md "Fidelity"): the sphere
// radius, the cutter speed, the steady length of each pass and the time step (every
// preset cuts the block's default margins). The micro-parameters are resolution-independent
// by construction, so a preset may re-size a material's spheres; a calibration per resolution makes
// each preset match the rock. `paper`'s steady length is the setting the paper-case
// fidelity table allows and the relieved-pass check confirms (docs/studies/2026-12-12-fidelity/README.md "The
// presets"). A preset's cutter speed is either fixed in m/s or a cutting speed number v/v* that the material turns into
// m/s (cutting_speed.hpp): `paper` and `fine` cut at the speed-number bound 0.27 v* for any rock (converged at the
// paper case, not quasi-static on every scene); `coarse` is the quick look at a fixed 5 m/s, whose speed error is
// measured (docs/studies/2026-12-12-cut-shortcuts/README.md, "Cutter speed").

#include <string>
#include <vector>

#include "tbmdem/models/dem_material.hpp"

namespace tbmdem::dem {

struct CuttingPreset {
  std::string name;
  double radius;         ///< mean sphere radius, m (0: the material's own)
  double speed;          ///< cutter speed, m/s, when speed_number is 0
  double speed_number;   ///< cutter speed as v/v* of the material (0: `speed` in m/s)
  double steady_length;  ///< steady part of each pass, m
  double
      safety_factor;  ///< Δt / Δt_crit (docs/studies/2026-12-12-cut-shortcuts/README.md, "The quasi-static paper case")
  std::string purpose;  ///< what it is for and what it costs, as `--preset`'s help says it
};

/// coarse (4 mm spheres, 5 m/s, 30 mm steady, Δt 0.5 Δt_crit), paper (the material's
/// 2.7 mm, 0.27 v*, 60 mm, Δt 0.8 Δt_crit), fine (2 mm, 0.27 v*, 120 mm, 0.8: the table's
/// reference settings at 2 mm); all with the default margins.
const std::vector<CuttingPreset>& cutting_presets();
/// The preset of that name; InputError naming the known ones otherwise.
const CuttingPreset& cutting_preset(const std::string& name);
/// "coarse (its purpose), paper (…) or fine (…)": the `--preset` help of the commands that cut.
std::string cutting_presets_help();

/// The sphere radius a material is calibrated at for this preset (tbm calibrate), m: the
/// preset's radius, or the paper's 2.7 mm for `paper`, whose cuts take the radius of the
/// material they are given (a material calibrated with `--preset paper` carries 2.7 mm).
double preset_calibration_radius(const CuttingPreset& preset);

/// The preset's cutter speed for this material, m/s: speed_number·v* or the fixed speed.
double preset_cutter_speed(const CuttingPreset& preset, const models::DemMaterial& material);

struct LinearCuttingOptions;
/// Puts the preset's cut settings into `options`: its cutter speed for this material,
/// its steady length and its time step. (Its radius re-sizes the material, which the
/// caller does.) Callers override these with their own flags afterwards.
void apply_cutting_preset(const CuttingPreset& preset, const models::DemMaterial& material,
                          LinearCuttingOptions& options);

}  // namespace tbmdem::dem

#include "tbmdem/dem/cutting_presets.hpp"

#include "tbmdem/dem/cutting_speed.hpp"
#include "tbmdem/dem/linear_cutting_test.hpp"
#include "tbmdem/dem/packing.hpp"

#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

const std::vector<CuttingPreset>& cutting_presets() {
  // Δt: 0.8 Δt_crit against 0.5 at the quasi-static speed, for 1.6× fewer steps: the
  // paper case's pass work −1.6 % and its mean forces within one standard error; three
  // seeds of the coarse paper case within their scatter (pass work +1.4 %; mean F_N
  // +8 %, F_R +15 % against seed sds of 6 % and 35 %) — docs/cut-shortcuts.md. coarse
  // keeps 0.5, the figures its users and tests have compared since session 1 (at 5 m/s
  // its speed error dwarfs Δt's).
  //
  // paper: the paper-case fidelity table (tbm study fidelity --preset paper --case 80,6,
  // granite-paper; docs/fidelity.md "The paper case") measured one knob at a time from
  // 2.7 mm, 0.27 v*, 120 mm steady, margins ×1, Δt 0.8 against three packings. Its rule
  // allows two knobs, each in scatter on F_N, F_R and SE: the steady part 60 mm (run 15,
  // 54 % of the reference's CPU) and the margins ×0.5 (run 12: side 40, below 22.5 mm at
  // S 80, p 6; 45 %). Both together were cut on three packings of their own (docs/fidelity.md
  // "The presets"). The table is of the unrelieved pass (--single-pass): the half margins
  // apply to that cut alone, because a shallow base props the relieved pass (30 mm: +14 %,
  // docs/cut-shortcuts.md "Block size") and no relieved-pass table exists yet. Speed ×2
  // and Δt 0.95 were beyond the scatter, and a finer Δt or a slower cutter moved nothing
  // beyond it: the speed and Δt stay. fine keeps the table's reference settings at 2 mm:
  // it is what errors are measured against.
  static const std::vector<CuttingPreset> presets = {
      {"coarse", 4.0e-3, 5.0, 0.0, 0.03, 1.0, 0.5,
       "quick look and tests: 4 mm spheres, 5 m/s (not quasi-static: forces high), about a minute on two cores"},
      {"paper", 0.0, 0.0, kQuasiStaticSpeedNumber, 0.06, 0.5, 0.8,
       "the paper's resolution (the material's radius, 2.7 mm for granite) at the quasi-static cutter speed, "
       "60 mm steady (half margins for the unrelieved pass alone): within three packings' scatter of the 120 mm, "
       "full-margin cut"},
      {"fine", 2.0e-3, 0.0, kQuasiStaticSpeedNumber, 0.12, 1.0, 0.8,
       "reference for error estimates: 2 mm spheres, quasi-static, 120 mm steady, full margins"},
  };
  return presets;
}

const CuttingPreset& cutting_preset(const std::string& name) {
  for (const auto& p : cutting_presets())
    if (p.name == name) return p;
  std::string known;
  for (const auto& p : cutting_presets()) known += (known.empty() ? "" : ", ") + p.name;
  throw InputError("preset '" + name + "' is unknown: it must be one of " + known + ".");
}

double preset_calibration_radius(const CuttingPreset& preset) {
  return preset.radius > 0.0 ? preset.radius : RadiusDistribution{}.mean;  // packing.hpp: the paper's 2.7 mm
}

double preset_cutter_speed(const CuttingPreset& preset, const models::DemMaterial& material) {
  return preset.speed_number > 0.0 ? preset.speed_number * bond_strength_wave_speed(material) : preset.speed;
}

void apply_cutting_preset(const CuttingPreset& preset, const models::DemMaterial& material,
                          LinearCuttingOptions& options) {
  options.speed = preset_cutter_speed(preset, material);
  options.margins.steady_length = preset.steady_length;
  options.margins.single_pass_scale = preset.single_pass_margin_scale;
  options.safety_factor = preset.safety_factor;
}

}  // namespace tbmdem::dem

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
  static const std::vector<CuttingPreset> presets = {
      {"coarse", 4.0e-3, 5.0, 0.0, 0.03, 0.5,
       "quick look and tests: 4 mm spheres, 5 m/s (not quasi-static: forces high), about a minute on two cores"},
      {"paper", 0.0, 0.0, kQuasiStaticSpeedNumber, 0.12, 0.8,
       "the paper's resolution (the material's radius, 2.7 mm for granite) at the quasi-static cutter speed"},
      {"fine", 2.0e-3, 0.0, kQuasiStaticSpeedNumber, 0.12, 0.8,
       "reference for error estimates: 2 mm spheres, quasi-static"},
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
  options.safety_factor = preset.safety_factor;
}

}  // namespace tbmdem::dem

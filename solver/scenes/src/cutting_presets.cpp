#include "tbmdem/scenes/cutting_presets.hpp"

#include "tbmdem/models/validation.hpp"
#include "tbmdem/scenes/cutting_speed.hpp"
#include "tbmdem/scenes/linear_cutting.hpp"
#include "tbmdem/scenes/packing.hpp"

namespace tbmdem::dem {

const std::vector<CuttingPreset>& cutting_presets() {
  // Δt: 0.8 Δt_crit against 0.5 at the quasi-static speed, for 1.6× fewer steps: the
  // paper case's pass work −1.6 % and its mean forces within one standard error; three
  // seeds of the coarse paper case within their scatter (pass work +1.4 %; mean F_N
  // +8 %, F_R +15 % against seed sds of 6 % and 35 %) — docs/studies/2026-12-12-cut-shortcuts/README.md. coarse
  // keeps 0.5, the figures its users and tests have always compared (at 5 m/s
  // its speed error dwarfs Δt's).
  //
  // paper: the paper-case fidelity table (tbm study fidelity --preset paper --case 80,6,
  // granite-paper; docs/studies/2026-12-12-fidelity/README.md "The paper case") measured one knob at a time from
  // 2.7 mm, 0.27 v*, 120 mm steady, margins ×1, Δt 0.8 against three packings. Its rule
  // allows two knobs, each in scatter on F_N, F_R and SE: the steady part 60 mm (run 15,
  // 54 % of the reference's CPU) and the margins ×0.5 (run 12: side 40, below 22.5 mm at
  // S 80, p 6; 45 %). The table is of the unrelieved pass; the relieved-pass check (
  // docs/studies/2026-12-12-fidelity/README.md "The presets": both passes, three packings an arm) kept the first and
  // not the second: 60 mm with full margins reads the relieved pass within the 120 mm cut's
  // scatter and its standard error (F_N +4 %, F_R −10 %, at 52 % of the CPU); 60 mm with half
  // margins reads it F_N −22 % (beyond the ±17 % scatter band) and F_R −25 %, 2.5 standard
  // errors low, as the same blocks' unrelieved pass read −20 % and −18 % (1.65 and 1.0 s.e.).
  // Low on both passes: every preset cuts the full default margins. Speed ×2
  // and Δt 0.95 were beyond the scatter, and a finer Δt or a slower cutter moved nothing
  // beyond it: the speed and Δt stay. fine keeps the table's reference settings at 2 mm:
  // the resolution check (run 5: one packing +17 %, +11 %, +11 % on the 2.7 mm packings'
  // mean, at 3.4× the CPU); the table's errors are against the 2.7 mm reference.
  static const std::vector<CuttingPreset> presets = {
      {"coarse", 4.0e-3, 5.0, 0.0, 0.03, 0.5,
       "4 mm spheres; 5 m/s; 30 mm steady; dt 0.5 dt_crit; the quick look and the tests; not quasi-static, so its "
       "forces are upper bounds, the relieved F_N about 2.7x the 0.27 v* cut's"},
      {"paper", 0.0, 0.0, kQuasiStaticSpeedNumber, 0.06, 0.8,
       "the paper's resolution: the material's radius, 2.7 mm for granite; 0.27 v*, within the paper case's "
       "scatter of half that speed (on a small scene F_N and F_R read a third less 100x slower); dt 0.8 dt_crit; "
       "60 mm steady; within three packings' scatter of the 120 mm cut at half its CPU; both passes at S 80, p 6 "
       "about 2,600 CPU-s"},
      {"fine", 2.0e-3, 0.0, kQuasiStaticSpeedNumber, 0.12, 0.8,
       "2 mm spheres; 0.27 v*; dt 0.8 dt_crit; 120 mm steady; the resolution check, "
       "3.4x the CPU of the 2.7 mm, 120 mm cut"},
  };
  return presets;
}

std::string cutting_presets_help() {
  const auto& presets = cutting_presets();
  std::string help;
  for (std::size_t i = 0; i < presets.size(); ++i)
    help += (i == 0 ? "" : i + 1 == presets.size() ? " or " : ", ") + presets[i].name + " (" + presets[i].purpose + ")";
  return help;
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

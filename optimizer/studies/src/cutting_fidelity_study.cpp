#include "tbmdem/studies/cutting_fidelity_study.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

namespace {

constexpr double kJoulesPerKwh = 3.6e6;

std::string text(double value, const char* unit) {
  std::ostringstream s;
  s << value << (unit[0] ? " " : "") << unit;
  return s.str();
}

/// One setting: the options of its cut and the radius of its spheres.
struct Setting {
  std::string knob, label;
  LinearCuttingOptions options;
  double radius;
};

}  // namespace

void CuttingFidelityOptions::validate(const models::DiscCutter& cutter) const {
  reference.validate(cutter);
  require_in_range("reference radius (m)", reference_radius, 1e-4, 0.05);
  for (double r : radii) require_in_range("study radius (m)", r, 1e-4, 0.05);
  for (double f : safety_factors) require_in_range("study safety factor", f, 0.0, 1.0, false, true);
  for (double v : speeds) require_in_range("study cutter speed (m/s)", v, 1e-3, 50.0);
  for (double a : dampings) require_in_range("study local damping", a, 0.0, 1.0, true, false);
  for (double f : margin_factors) require_in_range("study margin factor", f, 0.1, 10.0);
  for (double l : steady_lengths) require_in_range("study steady length (m)", l, 0.005, 10.0);
  require_in_range("study seeds", double(seeds), 1.0, 100.0);
  if (!checkpoint_dir.empty()) require_positive("study checkpoint interval (s)", checkpoint_every_seconds);
  if (reference.paper_block && !margin_factors.empty())
    throw InputError("the block margins were varied on the paper's fixed block: margins apply to a scene-sized block.");
}

FidelityTable make_cutting_fidelity_table() { return FidelityTable({"F_N", "F_R", "SE"}, {"kN", "kN", "kWh/m3"}); }

namespace {

/// The study's runs: the reference, its other seeds, then one knob at a time.
std::vector<Setting> study_settings(const CuttingFidelityOptions& o, const models::DiscCutter& cutter) {
  const LinearCuttingOptions& ref = o.reference;
  std::vector<Setting> settings;
  settings.push_back({"reference", "", ref, o.reference_radius});
  for (std::size_t k = 1; k < o.seeds; ++k) {
    Setting s{"seed", std::to_string(ref.seed + k), ref, o.reference_radius};
    s.options.seed = ref.seed + k;
    settings.push_back(s);
  }
  for (double r : o.radii) settings.push_back({"radius", text(r * 1e3, "mm"), ref, r});
  for (double f : o.safety_factors) {
    Setting s{"safety factor", text(f, ""), ref, o.reference_radius};
    s.options.safety_factor = f;
    settings.push_back(s);
  }
  for (double v : o.speeds) {
    Setting s{"cutter speed", text(v, "m/s"), ref, o.reference_radius};
    s.options.speed = v;
    settings.push_back(s);
  }
  for (double a : o.dampings) {
    Setting s{"local damping", text(a, ""), ref, o.reference_radius};
    s.options.local_damping = a;
    settings.push_back(s);
  }
  if (!o.margin_factors.empty()) {
    const BlockMargins base = effective_margins(ref, cutter);
    for (double f : o.margin_factors) {
      std::ostringstream label;
      label << "x" << f << " (side " << f * base.side * 1e3 << " mm, below " << f * base.below * 1e3 << " mm)";
      Setting s{"margins", label.str(), ref, o.reference_radius};
      s.options.margins.side = f * base.side;
      s.options.margins.below = f * base.below;
      settings.push_back(s);
    }
  }
  if (o.vary_sleeping) {
    Setting s{"sleeping", ref.sleeping ? "off" : "on", ref, o.reference_radius};
    s.options.sleeping = !ref.sleeping;
    settings.push_back(s);
  }
  for (double l : o.steady_lengths) {
    Setting s{"steady length", text(l * 1e3, "mm"), ref, o.reference_radius};
    s.options.margins.steady_length = l;
    settings.push_back(s);
  }
  if (settings.size() != o.run_count())
    throw std::logic_error("cutting fidelity study: run_count() disagrees with its runs");
  return settings;
}

/// One run of the study: its cut (resumed from its checkpoint, or started again when
/// that checkpoint cannot be resumed), reduced to the table's F_N, F_R and SE.
FidelityRun run_setting(const Setting& s, std::size_t k, const MaterialForRadius& material_for,
                        const models::DiscCutter& cutter, const CuttingFidelityOptions& o, tbb::task_arena* arena) {
  const ResolutionMaterial m = material_for(s.radius);
  LinearCuttingOptions options = s.options;
  if (!o.checkpoint_dir.empty()) {
    std::filesystem::create_directories(o.checkpoint_dir);
    options.checkpoint.file = o.checkpoint_dir / ("run-" + std::to_string(k) + ".checkpoint");
    options.checkpoint.every_seconds = o.checkpoint_every_seconds;
    options.checkpoint.resume = o.resume_checkpoints;
  }
  auto cut = [&] { return run_linear_cutting_test(m.material, cutter, options, arena); };
  LinearCuttingResult r;
  try {
    r = cut();
  } catch (const InputError&) {
    // A checkpoint this program cannot resume (written by another version, or damaged)
    // holds no result, only time: the run starts again from nothing. A cut that is
    // refused for another reason is refused again, without it.
    if (!options.checkpoint.resume || !std::filesystem::exists(options.checkpoint.file)) throw;
    std::filesystem::remove(options.checkpoint.file);
    r = cut();
  }
  if (r.interrupted)  // the reference's stop_after_step (tests): the checkpoint stays for a resume
    throw SimulationError("the fidelity run " + s.knob + " " + s.label + " stopped at its checkpoint at step " +
                          std::to_string(options.checkpoint.stop_after_step) + ": resume the study to finish it.");
  if (!options.checkpoint.file.empty()) std::filesystem::remove(options.checkpoint.file);  // the cut is done
  const PassResult& pass = s.options.second_pass ? r.pass2 : r.pass1;
  FidelityRun run;
  run.knob = s.knob;
  run.setting = s.label.empty() ? text(s.radius * 1e3, "mm") : s.label;
  run.seed = s.options.seed;
  run.particles = r.particles;
  run.steps = r.steps;
  run.wall_seconds = r.wall_seconds;
  run.cpu_seconds = r.cpu_seconds;
  run.values = {pass.normal.mean / 1e3, pass.rolling.mean / 1e3, pass.specific_energy / kJoulesPerKwh};
  run.note = m.note;
  for (double v : run.values)
    if (!std::isfinite(v))
      throw SimulationError("the fidelity run " + run.knob + " " + run.setting + " gave a non-finite force.");
  return run;
}

}  // namespace

FidelityTable run_cutting_fidelity_study(const MaterialForRadius& material_for, const models::DiscCutter& cutter,
                                         const CuttingFidelityOptions& o, tbb::task_arena* arena,
                                         const std::function<void(const FidelityRun&, std::size_t, std::size_t)>& done,
                                         const FidelityRunMapper& map) {
  o.validate(cutter);
  const std::vector<Setting> settings = study_settings(o, cutter);
  auto run_one = [&](std::size_t k) { return run_setting(settings[k], k, material_for, cutter, o, arena); };
  FidelityTable table = make_cutting_fidelity_table();
  for (auto& run : map_fidelity_runs(settings.size(), run_one, map, done)) table.add(std::move(run));
  table.finish();
  return table;
}

}  // namespace tbmdem::dem

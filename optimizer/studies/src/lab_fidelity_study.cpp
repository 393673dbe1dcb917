#include "tbmdem/studies/lab_fidelity_study.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "tbmdem/engine/cpu_time.hpp"
#include "tbmdem/models/validation.hpp"
#include "tbmdem/scenes/lab_properties.hpp"
#include "tbmdem/scenes/specimen.hpp"

namespace tbmdem::dem {

namespace {
std::string text(double value, const char* unit) {
  std::ostringstream s;
  s << value << unit;
  return s.str();
}
}  // namespace

void LabFidelityOptions::validate() const {
  require_in_range("particles across", particles_across, kMinParticlesAcross, 200.0);
  require_in_range("strain rate (1/s)", strain_rate, 1e-3, 1e3);
  for (double n : resolutions) require_in_range("study particles across", n, kMinParticlesAcross, 200.0);
  for (double e : strain_rates) require_in_range("study strain rate (1/s)", e, 1e-3, 1e3);
  require_in_range("study seeds", double(seeds), 1.0, 100.0);
}

FidelityTable make_lab_fidelity_table() { return FidelityTable({"UCS", "BTS", "E", "nu"}, {"MPa", "MPa", "GPa", "-"}); }

FidelityTable run_lab_fidelity_study(const LabMaterial& material, const LabFidelityOptions& o, tbb::task_arena* arena,
                                     const std::function<void(const FidelityRun&, std::size_t, std::size_t)>& done,
                                     const FidelityRunMapper& map) {
  o.validate();
  material.validate();
  struct Setting {
    std::string knob, label;
    LabPropertiesOptions options;
  };
  const LabPropertiesOptions ref{o.particles_across, o.strain_rate, o.seed};
  std::ostringstream reference_label;
  reference_label << o.particles_across << " across, " << o.strain_rate << " 1/s";
  std::vector<Setting> settings{{"reference", reference_label.str(), ref}};
  for (std::size_t k = 1; k < o.seeds; ++k) {
    Setting s{"seed", std::to_string(o.seed + k), ref};
    s.options.seed = o.seed + k;
    settings.push_back(s);
  }
  for (double n : o.resolutions) {
    Setting s{"particles across", text(n, ""), ref};
    s.options.particles_across = n;
    settings.push_back(s);
  }
  for (double e : o.strain_rates) {
    Setting s{"strain rate", text(e, " 1/s"), ref};
    s.options.strain_rate = e;
    settings.push_back(s);
  }
  if (settings.size() != o.run_count())
    throw std::logic_error("lab fidelity study: run_count() disagrees with its runs");
  FidelityTable table = make_lab_fidelity_table();
  auto run_one = [&](std::size_t k) {
    const double cpu0 = process_cpu_seconds();
    const LabProperties p = measure_lab_properties(material, settings[k].options, arena);
    FidelityRun run;
    run.knob = settings[k].knob;
    run.setting = settings[k].label;
    run.seed = settings[k].options.seed;
    run.particles = p.ucs_particles + p.brazilian_particles;
    run.steps = p.steps;
    run.wall_seconds = p.wall_seconds;
    run.cpu_seconds = process_cpu_seconds() - cpu0;
    run.values = {p.ucs / 1e6, p.bts / 1e6, p.youngs_modulus / 1e9, p.poisson_ratio};
    return run;
  };
  for (auto& run : map_fidelity_runs(settings.size(), run_one, map, done)) table.add(std::move(run));
  table.finish();
  return table;
}

}  // namespace tbmdem::dem

#include "tbmdem/studies/fidelity_table.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

namespace {
bool in_scatter(const FidelityRun& r) { return r.knob == "reference" || r.knob == "seed"; }

/// Text as one CSV field: commas become semicolons.
std::string csv_field(std::string text) {
  std::replace(text.begin(), text.end(), ',', ';');
  return text;
}

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}
}  // namespace

FidelityTable::FidelityTable(std::vector<std::string> metrics, std::vector<std::string> units)
    : metrics_(std::move(metrics)), units_(std::move(units)) {
  if (metrics_.empty() || metrics_.size() != units_.size())
    throw InputError("a fidelity table needs at least one metric and one unit per metric.");
}

void FidelityTable::add(FidelityRun run) {
  if (run.values.size() != metrics_.size())
    throw InputError("fidelity run '" + run.knob + " " + run.setting + "' has " + std::to_string(run.values.size()) +
                     " values: it must have one per metric, " + std::to_string(metrics_.size()) + ".");
  runs_.push_back(std::move(run));
  finished_ = false;
}

const FidelityRun& FidelityTable::reference() const {
  for (const auto& r : runs_)
    if (r.knob == "reference") return r;
  throw InputError("the fidelity table has no reference run: add one with knob \"reference\".");
}

std::size_t FidelityTable::seeds() const { return std::size_t(std::count_if(runs_.begin(), runs_.end(), in_scatter)); }

void FidelityTable::finish() {
  const FidelityRun ref = reference();
  const std::size_t m = metrics_.size();
  mean_.assign(m, 0.0);
  scatter_.assign(m, NAN);
  const double n = double(seeds());
  for (const auto& r : runs_)
    if (in_scatter(r))
      for (std::size_t k = 0; k < m; ++k) mean_[k] += r.values[k] / n;
  if (n > 1.0)
    for (std::size_t k = 0; k < m; ++k) {
      double var = 0.0;
      for (const auto& r : runs_)
        if (in_scatter(r)) var += (r.values[k] - mean_[k]) * (r.values[k] - mean_[k]);
      scatter_[k] = std::sqrt(var / (n - 1.0)) / std::abs(mean_[k]);
    }
  for (auto& r : runs_) {
    r.errors.assign(m, 0.0);
    r.within_scatter.assign(m, false);
    r.max_error = 0.0;
    for (std::size_t k = 0; k < m; ++k) {
      r.errors[k] = ref.values[k] != 0.0 ? (r.values[k] - ref.values[k]) / std::abs(ref.values[k]) : NAN;
      r.within_scatter[k] = std::isfinite(scatter_[k]) && std::abs(r.errors[k]) <= kScatterMultiple * scatter_[k];
      r.max_error = std::max(r.max_error, std::abs(r.errors[k]));
    }
  }
  // Pareto front over CPU time and max error (the seed runs are not settings).
  front_.clear();
  for (std::size_t a = 0; a < runs_.size(); ++a) {
    if (runs_[a].knob == "seed") continue;
    bool beaten = false;
    for (std::size_t b = 0; b < runs_.size() && !beaten; ++b) {
      if (b == a || runs_[b].knob == "seed") continue;
      const auto &x = runs_[a], &y = runs_[b];
      beaten = y.cpu_seconds <= x.cpu_seconds && y.max_error <= x.max_error &&
               (y.cpu_seconds < x.cpu_seconds || y.max_error < x.max_error);
    }
    if (!beaten) front_.push_back(a);
  }
  std::sort(front_.begin(), front_.end(),
            [&](std::size_t a, std::size_t b) { return runs_[a].cpu_seconds < runs_[b].cpu_seconds; });
  find_allowances();
  finished_ = true;
}

void FidelityTable::find_allowances() {
  allowances_.clear();
  double scatter_cpu = INFINITY;  // the cheapest of the runs that do the reference's work
  for (const auto& r : runs_)
    if (in_scatter(r)) scatter_cpu = std::min(scatter_cpu, r.cpu_seconds);
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    const auto& r = runs_[i];
    if (in_scatter(r)) continue;
    auto a = std::find_if(allowances_.begin(), allowances_.end(), [&](const auto& k) { return k.knob == r.knob; });
    if (a == allowances_.end()) a = allowances_.insert(allowances_.end(), KnobAllowance{r.knob, std::nullopt});
    // Within on every metric needs every metric's scatter: with one packing nothing is.
    const bool within = std::all_of(r.within_scatter.begin(), r.within_scatter.end(), [](bool w) { return w; });
    const bool saves = r.cpu_seconds <= (1.0 - kMinSaving) * scatter_cpu;
    if (within && saves && (!a->run || r.cpu_seconds < runs_[*a->run].cpu_seconds)) a->run = i;
  }
}

bool FidelityTable::bounded() const {
  return !scatter_.empty() && std::all_of(scatter_.begin(), scatter_.end(), [](double s) { return std::isfinite(s); });
}

std::string FidelityTable::csv() const {
  std::ostringstream out;
  out << std::setprecision(8) << "knob,setting,seed,particles,steps,wall_s,cpu_s";
  for (std::size_t k = 0; k < metrics_.size(); ++k) out << ',' << metrics_[k] << '_' << units_[k];
  for (const auto& name : metrics_) out << ',' << name << "_error";
  for (const auto& name : metrics_) out << ',' << name << "_within_scatter";
  out << ",max_error,pareto,note\n";
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    const auto& r = runs_[i];
    out << csv_field(r.knob) << ',' << csv_field(r.setting) << ',' << r.seed << ',' << r.particles << ',' << r.steps
        << ',' << r.wall_seconds << ',' << r.cpu_seconds;
    for (double v : r.values) out << ',' << v;
    for (double e : r.errors) out << ',' << e;
    for (bool w : r.within_scatter) out << ',' << (w ? 1 : 0);
    const bool front = std::find(front_.begin(), front_.end(), i) != front_.end();
    out << ',' << r.max_error << ',' << (front ? 1 : 0) << ',' << csv_field(r.note) << '\n';
  }
  return out.str();
}

std::string FidelityTable::markdown(const std::string& title) const {
  std::ostringstream out;
  out << "## " << title << "\n\n| knob | setting | seed | spheres | steps | wall s | CPU s |";
  for (std::size_t k = 0; k < metrics_.size(); ++k) out << ' ' << metrics_[k] << " (" << units_[k] << ") | error |";
  out << " Pareto |\n|---|---|---|---|---|---|---|";
  for (std::size_t k = 0; k < metrics_.size(); ++k) out << "---|---|";
  out << "---|\n";
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    const auto& r = runs_[i];
    out << "| " << r.knob << " | " << r.setting << " | " << r.seed << " | " << r.particles << " | " << r.steps << " | "
        << fixed(r.wall_seconds, 1) << " | " << fixed(r.cpu_seconds, 1) << " |";
    for (std::size_t k = 0; k < metrics_.size(); ++k) {
      out << ' ' << fixed(r.values[k], 3) << " | ";
      if (r.knob == "reference")
        out << "ref |";
      else
        out << (r.errors[k] >= 0 ? "+" : "") << fixed(100.0 * r.errors[k], 1) << " %"
            << (r.within_scatter[k] ? " (in scatter)" : "") << " |";
    }
    const bool front = std::find(front_.begin(), front_.end(), i) != front_.end();
    out << (front ? " yes" : "") << " |\n";
  }
  out << "\nSeed scatter (relative standard deviation of " << seeds() << " packings at the reference):";
  for (std::size_t k = 0; k < metrics_.size(); ++k)
    out << ' ' << metrics_[k] << ' ' << fixed(100.0 * scatter_[k], 1) << " %" << (k + 1 < metrics_.size() ? "," : ".");
  out << " An error marked \"in scatter\" is within " << kScatterMultiple
      << " of it: no different from changing the packing.\n";
  if (!allowances_.empty()) {
    out << "\nWhat the table allows, knob by knob: the cheapest setting in scatter on every metric that saves at "
           "least "
        << fixed(100.0 * kMinSaving, 0)
        << " % of the CPU time of the cheapest reference-and-seed run, from which a preset is read. Each was "
           "measured alone: a preset of several needs its own run.\n\n";
    if (!bounded())
      out << "No bound: one packing gives no seed scatter (run at least 2 seeds).\n";
    else
      for (const auto& a : allowances_) {
        out << "- " << a.knob << ": ";
        if (!a.run) {
          out << "nothing cheaper is in scatter: the reference's setting\n";
          continue;
        }
        const auto& r = runs_[*a.run];
        out << r.setting << " (run " << *a.run + 1 << ", CPU " << fixed(r.cpu_seconds, 1) << " s, "
            << fixed(100.0 * r.cpu_seconds / reference().cpu_seconds, 1) << " % of the reference's)\n";
      }
  }
  std::vector<std::string> notes;
  for (const auto& r : runs_)
    if (!r.note.empty() && std::find(notes.begin(), notes.end(), r.note) == notes.end()) notes.push_back(r.note);
  if (!notes.empty()) out << "\nNotes:\n";
  for (const auto& n : notes) out << "\n- " << n;
  if (!notes.empty()) out << '\n';
  return out.str();
}

std::string FidelityTable::gnuplot_data() const {
  const auto point = [](double cpu_seconds, double error) {
    std::ostringstream p;
    p << std::setprecision(8) << cpu_seconds << ' ' << 100.0 * error;
    return p.str();
  };
  std::string settings, front, packings;
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    const auto& r = runs_[i];
    if (r.knob == "seed" || r.knob == "reference") continue;  // the reference: a vertical line (log scale)
    const bool on_front = std::find(front_.begin(), front_.end(), i) != front_.end();
    std::string label = r.knob + " " + r.setting;
    std::replace(label.begin(), label.end(), '"', '\'');
    settings += point(r.cpu_seconds, r.max_error) + (on_front ? " 1" : " 0") + " \"" + label + "\"\n";
  }
  for (std::size_t i : front_)
    if (runs_[i].max_error > 0.0) front += point(runs_[i].cpu_seconds, runs_[i].max_error) + '\n';
  // The other packings at the reference: what a setting's error is read against, and
  // the plot's only points when a study varies no knob (seeds only).
  for (const auto& r : runs_)
    if (r.knob == "seed" && r.max_error > 0.0) packings += point(r.cpu_seconds, r.max_error) + '\n';
  // Three blocks (gnuplot's `index` 0, 1, 2). gnuplot merges an empty block into the
  // separators around it, which would shift the next block's index, so an empty block
  // holds one missing point ("?", `set datafile missing` in the script).
  return "# settings: cpu_s max_error_percent pareto label\n" + (settings.empty() ? "? ? 0 \"\"\n" : settings) +
         "\n\n# Pareto front, by CPU time\n" + (front.empty() ? "? ?\n" : front) +
         "\n\n# packings at the reference (seeds)\n" + (packings.empty() ? "? ?\n" : packings);
}

bool FidelityTable::has_plot_points() const {
  return std::any_of(runs_.begin(), runs_.end(),
                     [](const FidelityRun& r) { return r.knob != "reference" && r.max_error > 0.0; });
}

std::string FidelityTable::gnuplot_script(const std::string& data_file, const std::string& svg_file,
                                          const std::string& title) const {
  double scatter = 0.0;
  for (double s : scatter_)
    if (std::isfinite(s)) scatter = std::max(scatter, s);
  std::ostringstream g;
  g << "set terminal svg size 900,600 dynamic enhanced font 'sans,11'\n"
    << "set output '" << svg_file << "'\n"
    << "set title '" << title << "' noenhanced font ',9'\n"
    << "set xlabel 'CPU time per run (all threads), s'\nset ylabel 'largest |error| against the reference, %'\n"
    << "set datafile missing '?'\nset logscale xy\nset grid\nset key top right\n"
    << "set arrow from " << reference().cpu_seconds << ", graph 0 to " << reference().cpu_seconds
    << ", graph 1 nohead lw 2 lc rgb '#2ca02c'\n"
    << "set label 'reference' at " << reference().cpu_seconds << ", graph 0.95 offset 0.5,0 tc rgb '#2ca02c'\n";
  if (scatter > 0.0)
    g << "set arrow from graph 0, first " << 100.0 * kScatterMultiple * scatter << " to graph 1, first "
      << 100.0 * kScatterMultiple * scatter << " nohead dt 2 lc rgb '#888888'\n"
      << "set label 'seed scatter x" << kScatterMultiple << " (largest metric)' at graph 0.02, first "
      << 100.0 * kScatterMultiple * scatter << " offset 0,0.6 tc rgb '#888888'\n";
  g << "plot '" << data_file << "' index 0 using 1:2 with points pt 7 ps 1 lc rgb '#1f77b4' title 'settings', \\\n"
    << "     '' index 0 using 1:2:4 with labels offset 0.8,0.6 left font ',8' noenhanced notitle, \\\n"
    << "     '' index 1 using 1:2 with linespoints pt 6 ps 1.6 lw 2 lc rgb '#d62728' title 'Pareto front', \\\n"
    << "     '' index 2 using 1:2 with points pt 2 ps 1.2 lc rgb '#888888' title 'other packings (seeds)'\n";
  return g.str();
}

}  // namespace tbmdem::dem

namespace tbmdem::dem {

std::vector<FidelityRun> map_fidelity_runs(
    std::size_t count, const std::function<FidelityRun(std::size_t)>& run, const FidelityRunMapper& map,
    const std::function<void(const FidelityRun&, std::size_t, std::size_t)>& done) {
  std::vector<FidelityRun> runs;
  if (map) {
    runs = map(count, run);
    if (done)
      for (std::size_t k = 0; k < runs.size(); ++k) done(runs[k], k, count);
    return runs;
  }
  for (std::size_t k = 0; k < count; ++k) {
    runs.push_back(run(k));
    if (done) done(runs.back(), k, count);
  }
  return runs;
}

}  // namespace tbmdem::dem

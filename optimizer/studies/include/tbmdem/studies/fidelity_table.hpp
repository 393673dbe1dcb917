#pragma once
// The table of a fidelity study: runs that vary one knob at a time from a
// reference, each with its cost (spheres, steps, wall and CPU time) and its results; their
// errors against the reference run; the packing-seed scatter measured at the
// reference, so that an error smaller than the scatter is called what it is; and the
// Pareto front of CPU time against error.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace tbmdem::dem {

struct FidelityRun {
  std::string knob;        ///< "reference", "seed", "radius", "safety factor", ...
  std::string setting;     ///< the knob's value as text, with its unit
  std::uint64_t seed = 1;  ///< packing seed
  std::size_t particles = 0, steps = 0;
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;    ///< process CPU time of the run, all threads: its cost on a shared machine
  std::vector<double> values;  ///< one per metric
  std::string note;            ///< e.g. which material a resolution used
  // Filled by FidelityTable::finish():
  std::vector<double> errors;        ///< (value − reference)/reference, per metric
  std::vector<bool> within_scatter;  ///< |error| ≤ kScatterMultiple × the seed scatter
  double max_error = 0.0;            ///< largest |error| over the metrics
};

/// Runs `count` independent study runs, `run(k)` for k in [0, count), wherever and
/// in whatever order it likes (one after the other here; round the MPI ranks in
/// `tbm study` under mpirun), and returns them in k order.
using FidelityRunMapper =
    std::function<std::vector<FidelityRun>(std::size_t count, const std::function<FidelityRun(std::size_t)>& run)>;

/// What the table allows of one knob: its cheapest setting that is within the seed
/// scatter (kScatterMultiple × it) on every metric and saves at least kMinSaving of the
/// CPU time of the cheapest reference-and-seed run, if any.
struct KnobAllowance {
  std::string knob;
  std::optional<std::size_t> run;  ///< index into runs() (0-based); none: the reference's setting
};

class FidelityTable {
 public:
  /// An error within this multiple of the seeds' relative standard deviation is
  /// indistinguishable from a change of packing (the difference of two runs has √2
  /// times their scatter; two of it cover most of its range).
  static constexpr double kScatterMultiple = 2.0;
  /// A setting saves time when it costs at most 90 % of the cheapest run that does the
  /// reference's work (the reference and its seeds): the packings alone moved the paper
  /// case's CPU time by 10 % (2,052–2,259 s), so a knob that changes no work (damping,
  /// say) would otherwise come out "cheaper" by chance.
  static constexpr double kMinSaving = 0.10;

  FidelityTable(std::vector<std::string> metrics, std::vector<std::string> units);
  const std::vector<std::string>& metrics() const { return metrics_; }
  const std::vector<std::string>& units() const { return units_; }

  /// The first run added with knob "reference" is the reference; it and the runs
  /// with knob "seed" give the scatter.
  void add(FidelityRun run);
  /// Errors, scatter and the front; throws InputError without a reference run.
  void finish();

  const std::vector<FidelityRun>& runs() const { return runs_; }
  const FidelityRun& reference() const;
  std::size_t seeds() const;  ///< runs in the scatter (reference + seeds)
  const std::vector<double>& seed_mean() const { return mean_; }
  const std::vector<double>& seed_scatter() const { return scatter_; }  ///< relative sample SD per metric
  /// Indices of the runs no other run beats on both CPU time and max error. CPU time,
  /// not wall time: a long study shares its machine, and the wall time of a run carries
  /// whatever else ran beside it; the CPU time is the run's own work.
  const std::vector<std::size_t>& pareto_front() const { return front_; }
  /// Per knob (in the order the knobs first appear; not the reference or the seeds):
  /// its allowance (KnobAllowance), from which a preset is read. Each setting was
  /// measured alone: settings taken together may add their errors, so a preset of
  /// several needs its own run. With one packing (no scatter) no setting is allowed.
  const std::vector<KnobAllowance>& allowances() const { return allowances_; }
  /// Whether the seed scatter of every metric is known (at least two packings).
  bool bounded() const;

  std::string csv() const;
  std::string markdown(const std::string& title) const;
  /// A gnuplot script drawing max |error| (%) against CPU time (s) into `svg_file`,
  /// with the Pareto front and the seed scatter; `data_file` is written by data().
  std::string gnuplot_script(const std::string& data_file, const std::string& svg_file, const std::string& title) const;
  /// The plot's points: settings, the front, the other packings (three blocks).
  std::string gnuplot_data() const;
  /// Whether the plot has a point (a run besides the reference, with a positive error
  /// for the log scale): a study of the reference alone draws none.
  bool has_plot_points() const;

 private:
  void find_allowances();

  std::vector<std::string> metrics_, units_;
  std::vector<FidelityRun> runs_;
  std::vector<double> mean_, scatter_;
  std::vector<std::size_t> front_;
  std::vector<KnobAllowance> allowances_;
  bool finished_ = false;
};

/// The runs of a study through `map` (or one after the other), `done` after each.
std::vector<FidelityRun> map_fidelity_runs(
    std::size_t count, const std::function<FidelityRun(std::size_t)>& run, const FidelityRunMapper& map,
    const std::function<void(const FidelityRun&, std::size_t, std::size_t)>& done);

}  // namespace tbmdem::dem

// tbm study: speed against accuracy, measured. `tbm study fidelity` repeats
// one linear cut while one knob at a time moves from a reference preset; `tbm study
// lab` does the same for the virtual laboratory (resolution, strain rate). Each writes
// a table (CSV, JSON, markdown) and a plot of CPU time against error with its Pareto
// front.

#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>

#include "command.hpp"
#include "command_line.hpp"
#include "job_ranks.hpp"
#include "model_inputs.hpp"
#include "tbmdem/design/objective.hpp"
#include "tbmdem/distributed/case_distribution.hpp"
#include "tbmdem/models/atomic_write.hpp"
#include "tbmdem/models/data_files.hpp"
#include "tbmdem/models/fnv1a.hpp"
#include "tbmdem/models/preset_files.hpp"
#include "tbmdem/models/units.hpp"
#include "tbmdem/scenes/cutting_presets.hpp"
#include "tbmdem/scenes/material.hpp"
#include "tbmdem/studies/cutting_fidelity_study.hpp"
#include "tbmdem/studies/lab_fidelity_study.hpp"
#include "tbmdem/studies/study_runs.hpp"

namespace tbmdem::app {

namespace po = boost::program_options;
using namespace tbmdem::dem;

namespace {

constexpr double kSameRadius = 0.02;  // a calibrated material serves a resolution within 2 % of its radius

nlohmann::ordered_json table_json(const FidelityTable& t) {
  nlohmann::ordered_json j;
  j["metrics"] = t.metrics();
  j["units"] = t.units();
  j["seeds"] = t.seeds();
  j["seed_mean"] = t.seed_mean();
  j["seed_scatter"] = t.seed_scatter();
  j["scatter_multiple"] = FidelityTable::kScatterMultiple;
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < t.runs().size(); ++i) {
    const auto& r = t.runs()[i];
    nlohmann::ordered_json row = fidelity_run_json(r);
    row["errors"] = r.errors;
    row["within_scatter"] = r.within_scatter;
    row["max_error"] = r.max_error;
    row["pareto"] = std::find(t.pareto_front().begin(), t.pareto_front().end(), i) != t.pareto_front().end();
    if (!r.note.empty()) row["note"] = r.note;
    rows.push_back(row);
  }
  j["runs"] = rows;
  // What the table allows per knob (FidelityTable::allowances); null without a bound
  // (one packing). "run" is the 1-based run number, as --runs and the progress lines count.
  nlohmann::ordered_json allowed = nlohmann::ordered_json::array();
  for (const auto& a : t.allowances()) {
    nlohmann::ordered_json k;
    k["knob"] = a.knob;
    k["run"] = a.run ? nlohmann::ordered_json(*a.run + 1) : nlohmann::ordered_json();  // null: the reference's
    k["setting"] = a.run ? nlohmann::ordered_json(t.runs()[*a.run].setting) : nlohmann::ordered_json();
    allowed.push_back(k);
  }
  j["min_saving"] = FidelityTable::kMinSaving;
  j["cheapest_in_scatter"] = t.bounded() ? allowed : nlohmann::ordered_json();
  return j;
}

/// Writes name.csv/.json/.md/.dat/.gp and, when gnuplot draws it, name.svg into `dir`; a
/// failed or empty drawing is removed (gnuplot once left an empty svg for a study of seeds
/// only), so an svg beside the table is its plot.
void write_study(const std::filesystem::path& dir, const std::string& name, const FidelityTable& t,
                 const nlohmann::ordered_json& j, const std::string& title) {
  write_file_atomically(dir / (name + ".csv"), t.csv());
  write_file_atomically(dir / (name + ".json"), j.dump(2) + "\n");
  write_file_atomically(dir / (name + ".md"), t.markdown(title));
  const auto data = dir / (name + ".dat"), script = dir / (name + ".gp"), svg = dir / (name + ".svg");
  write_file_atomically(data, t.gnuplot_data());
  write_file_atomically(script, t.gnuplot_script(data.string(), svg.string(), title));
  std::error_code ec;
  std::filesystem::remove(svg, ec);  // no plot of an earlier table beside this one
  if (!t.has_plot_points()) {
    std::fprintf(stderr, "tbm study: no plot: no run besides the reference has a nonzero error\n");
    return;
  }
  const std::string command = "gnuplot '" + script.string() + "' 2>/dev/null";
  const bool drawn = std::system(command.c_str()) == 0 && std::filesystem::file_size(svg, ec) > 0 && !ec;
  if (!drawn) {
    std::filesystem::remove(svg, ec);
    std::fprintf(stderr, "tbm study: gnuplot did not draw %s (is gnuplot installed?); the script is %s\n",
                 svg.string().c_str(), script.string().c_str());
  }
}

/// Writes the study's files when `out_dir` is given; prints JSON or the markdown table.
int finish_study(const std::string& out_dir, const std::string& name, const FidelityTable& t,
                 const nlohmann::ordered_json& j, const std::string& title, bool json) {
  if (!out_dir.empty() && job_ranks().is_root()) write_study(out_dir, name, t, j, title);  // rank 0 writes
  if (json)
    std::cout << j.dump(2) << "\n";
  else
    std::cout << t.markdown(title);
  return kExitOk;
}

/// Under mpirun: the study's runs round the ranks, each with its share of the
/// threads; a run travels as JSON (doubles in their shortest exact form). Alone:
/// none (the runs go one after the other, progress after each).
FidelityRunMapper rank_mapper() {
  if (job_ranks().size() <= 1) return {};
  return [](std::size_t count, const std::function<FidelityRun(std::size_t)>& run) {
    const auto texts = distributed::evaluate_cases(job_ranks(), count, [&](std::size_t k) {
      const FidelityRun r = run(k);
      nlohmann::ordered_json j = fidelity_run_json(r);
      j["note"] = r.note;
      return j.dump();
    });
    std::vector<FidelityRun> runs;
    for (const auto& t : texts) runs.push_back(fidelity_run_from_json(nlohmann::json::parse(t)));
    return runs;
  };
}

void print_run(const FidelityRun& r, std::size_t k, std::size_t n, const char* how) {
  std::fprintf(stderr, "tbm study: run %zu of %zu%s: %s %s (seed %llu): %zu spheres, %zu steps, %.1f s (CPU %.1f s);",
               k + 1, n, how, r.knob.c_str(), r.setting.c_str(), (unsigned long long)r.seed, r.particles, r.steps,
               r.wall_seconds, r.cpu_seconds);
  for (double v : r.values) std::fprintf(stderr, " %.4g", v);
  std::fprintf(stderr, "\n");
}
void report_run(const FidelityRun& r, std::size_t k, std::size_t n) { print_run(r, k, n, ""); }
using RunProgress = std::function<void(const FidelityRun&, std::size_t, std::size_t)>;

/// A saved run's progress line, and the sentence when its file is run again.
StudyRunNotices saved_run_notices() {
  StudyRunNotices n;
  n.run = print_run;
  n.rerun = [](const std::filesystem::path& file, std::size_t k) {
    std::fprintf(stderr, "tbm study: %s was made with other inputs or is damaged: run %zu is run again.\n",
                 file.string().c_str(), k + 1);
  };
  return n;
}

void require_out_for_saved_runs(bool resume, const po::variables_map& vm, const std::string& runs,
                                const std::string& out_dir) {
  if (resume && out_dir.empty())
    throw InputError("--resume was given without --out: it continues the study kept in the --out folder.");
  if (vm.count("runs") && out_dir.empty())
    throw InputError("--runs = " + runs + " was given without --out: the runs it makes are kept in the --out folder.");
}

constexpr const char* kRunsHelp =
    "with --out: make only these runs (numbered as the progress lines number them: 1-3,7; a run whose file is "
    "there is read with --resume, made again without), e.g. a share of the study on one machine or in one "
    "run; the others are read from DIR/runs, and the table is written once every run is there. none: make "
    "nothing, put the table together from DIR/runs or say which runs are missing";

/// --runs, checked against the study's run count before anything runs; nullopt: not given (all).
std::optional<std::vector<std::size_t>> selected_runs(const po::variables_map& vm, const std::string& text,
                                                      std::size_t count) {
  if (!vm.count("runs")) return std::nullopt;
  return run_numbers(text, count);
}

/// A study's table from `make`, or (--runs left some runs to make) a sentence on what is
/// still to make, on stderr, and as JSON with --json: exit 0 either way, for the runs
/// asked for were made.
std::optional<FidelityTable> table_or_progress(const std::function<FidelityTable()>& make, bool json) {
  try {
    return make();
  } catch (const StudyIncomplete& s) {
    if (job_ranks().is_root()) {
      std::string other;
      if (!s.other_inputs.empty())
        other =
            " (the files of runs " + run_ranges(s.other_inputs) + " were made with other inputs: they are made again)";
      std::fprintf(stderr,
                   "tbm study: %zu of %zu runs are in %s; still to make: --runs %s%s; the table is written once "
                   "every run is there.\n",
                   s.count - s.missing.size(), s.count, s.dir.string().c_str(), run_ranges(s.missing).c_str(),
                   other.c_str());
      if (json) {
        const auto numbers = [](const std::vector<std::size_t>& runs) {
          std::vector<std::size_t> out;
          for (std::size_t k : runs) out.push_back(k + 1);
          return out;
        };
        nlohmann::ordered_json j;
        j["complete"] = false;
        j["runs"] = s.count;
        j["runs_missing"] = numbers(s.missing);
        j["runs_other_inputs"] = numbers(s.other_inputs);
        std::cout << j.dump(2) << "\n";
      }
    }
    return std::nullopt;
  }
}

struct FidelityFlags {
  std::string material_file = kDefaultDemMaterial, preset_name = "coarse", case_text = "80,6", out_dir;
  std::string calibrated = "granite-coarse,granite-paper,granite-fine", knobs_text = "all";
  std::string radii_text, safety_text, speeds_text, dampings_text = "0.5,0.85", margins_text = "0.5,1.5", steady_text;
  std::size_t seeds = 3;
  double steady_mm = 0.0, side_mm = 0.0, below_mm = 0.0;
  int threads = tbb::info::default_concurrency();
  std::string runs_text;
  bool json = false, single_pass = false, resume = false;
  CutterFlags cutter;
};

/// The materials of a cutting study: the base (re-sized for a resolution without a
/// calibrated one) and those calibrated at their own radius.
struct StudyMaterials {
  std::filesystem::path base_path;
  models::DemMaterial base;
  std::vector<models::DemMaterial> calibrated;
  std::vector<std::string> missing;               ///< warned about once the inputs are accepted
  std::vector<std::filesystem::path> read_files;  ///< what the results depend on (the resume key)
};

po::options_description fidelity_options(FidelityFlags& f) {
  po::options_description options(
      "tbm study fidelity: one linear cut repeated while one knob at a time moves from the reference (a preset):\n"
      "sphere radius (each with its calibrated material when there is one), Δt safety factor, cutter speed, local\n"
      "damping, block margins, sleeping, steady length; plus packing seeds at the reference for the scatter. For each\n"
      "run: spheres, steps, wall and CPU time, mean F_N, F_R and SE of the relieved pass, their errors against\n"
      "the reference, marked when within the seed scatter; the Pareto front of CPU time against error.\n\noptions");
  add_cutter_options(options, f.cutter);
  // clang-format off
  options.add_options()
      ("case", po::value(&f.case_text)->default_value(f.case_text), "S,p: spacing and penetration, mm")
      ("preset", po::value(&f.preset_name)->default_value(f.preset_name),
       ("the reference: " + cutting_presets_help()).c_str())
      ("material", po::value(&f.material_file)->default_value(f.material_file),
       "material for resolutions without a calibrated one (file or name in data/materials)")
      ("calibrated", po::value(&f.calibrated)->default_value(f.calibrated),
       "materials calibrated at their own radius, comma-separated: a resolution uses the one at its radius")
      ("knobs", po::value(&f.knobs_text)->default_value(f.knobs_text),
       "all, or some of radius,safety,speed,damping,margins,sleeping,steady")
      ("radii-mm", po::value(&f.radii_text), "other sphere radii, mm (default: the reference's x 1.25, 0.8, 0.675)")
      ("safety-factors", po::value(&f.safety_text), "other Δt/Δt_crit (default: the reference's x 0.5 and x 1.6, at most 0.95)")
      ("speeds-m-s", po::value(&f.speeds_text), "other cutter speeds, m/s (default: the reference's x 0.5, 2)")
      ("dampings", po::value(&f.dampings_text)->default_value(f.dampings_text), "other local damping α")
      ("margin-factors", po::value(&f.margins_text)->default_value(f.margins_text), "the reference's side and below margins x these")
      ("steady-mm", po::value(&f.steady_text), "other steady lengths, mm (default: the reference's x 0.5, 2)")
      ("seeds", po::value(&f.seeds)->default_value(f.seeds), "packings at the reference (>= 3 for a scatter)")
      ("reference-steady-mm", po::value(&f.steady_mm), "the reference's steady length, mm (default: the preset's)")
      ("reference-side-margin-mm", po::value(&f.side_mm), "the reference's side margin, mm (default max(S, 40))")
      ("reference-depth-margin-mm", po::value(&f.below_mm), "the reference's rock below the cut, mm (default max(5p, 45))")
      ("single-pass", po::bool_switch(&f.single_pass), "the unrelieved pass only (half the cost)")
      ("threads", po::value(&f.threads)->default_value(f.threads), "TBB threads")
      ("out", po::value(&f.out_dir),
       "write fidelity.csv/.json/.md and the plot fidelity.svg into DIR; each finished run is kept in DIR/runs, and "
       "the running cut checkpoints there every 5 minutes")
      ("resume", po::bool_switch(&f.resume),
       "with --out: read the runs DIR/runs holds for the same inputs, continue a cut from its checkpoint")
      ("runs", po::value(&f.runs_text), kRunsHelp)
      ("json", po::bool_switch(&f.json), "print one JSON object on stdout")
      ("help,h", "show this help");
  // clang-format on
  return options;
}

/// --case: S and p, mm.
std::vector<double> study_case(const std::string& case_text) {
  const std::vector<double> sp = number_list(case_text, "--case");
  if (sp.size() != 2) throw InputError("--case = " + case_text + " is not allowed: it must be S,p in mm (e.g. 80,6).");
  return sp;
}

/// The base material and the calibrated ones that are there (the others: `missing`).
StudyMaterials load_study_materials(const FidelityFlags& f) {
  StudyMaterials m;
  m.base_path = models::resolve_preset_file(f.material_file, models::PresetKind::Material);
  m.base = models::load_dem_material(m.base_path);
  m.read_files = {m.base_path};
  for (const auto& name : comma_words(f.calibrated)) {
    try {
      const auto file = models::resolve_preset_file(name, models::PresetKind::Material);
      m.calibrated.push_back(models::load_dem_material(file));
      m.read_files.push_back(file);
    } catch (const InputError&) {
      m.missing.push_back(name);
    }
  }
  return m;
}

/// A resolution's material: the calibrated one at its radius, or the base re-sized (with a note).
MaterialForRadius material_for_radius(const StudyMaterials& materials) {
  return [&materials](double r) {
    for (const auto& m : materials.calibrated)
      if (std::abs(m.radius_mean - r) <= kSameRadius * r) return ResolutionMaterial{make_lab_material(m), m.name, ""};
    const models::DemMaterial& base = materials.base;
    models::DemMaterial m = base;
    m.radius_mean = r;
    std::ostringstream note;
    note << "no calibrated material at " << r * 1e3 << " mm: " << base.name << " (calibrated at "
         << base.radius_mean * 1e3 << " mm) re-sized";
    return ResolutionMaterial{make_lab_material(m), base.name, note.str()};
  };
}

/// --knobs: all, or the knobs named (checked).
std::vector<std::string> study_knobs(const std::string& knobs_text) {
  std::vector<std::string> knobs = comma_words(knobs_text);
  const std::vector<std::string> all = {"radius", "safety", "speed", "damping", "margins", "sleeping", "steady"};
  if (knobs == std::vector<std::string>{"all"}) knobs = all;
  for (const auto& k : knobs)
    if (std::find(all.begin(), all.end(), k) == all.end())
      throw InputError("--knobs = " + knobs_text +
                       " is not allowed: it must be all or some of radius, safety, speed, "
                       "damping, margins, sleeping, steady.");
  return knobs;
}

/// The settings each knob moves to: the flag's, or the reference's scaled.
void add_knob_settings(const FidelityFlags& f, CuttingFidelityOptions& o) {
  const LinearCuttingOptions& ref = o.reference;
  const std::vector<std::string> knobs = study_knobs(f.knobs_text);
  auto wants = [&](const char* k) { return std::find(knobs.begin(), knobs.end(), k) != knobs.end(); };
  auto scaled = [](double v, std::initializer_list<double> factors) {
    std::vector<double> out;
    for (double x : factors) out.push_back(v * x);
    return out;
  };
  if (wants("radius")) {
    o.radii =
        f.radii_text.empty() ? scaled(o.reference_radius, {1.25, 0.8, 0.675}) : number_list(f.radii_text, "--radii-mm");
    if (!f.radii_text.empty())
      for (double& r : o.radii) r = models::units::from_mm(r);
  }
  if (wants("safety"))
    o.safety_factors = f.safety_text.empty()
                           ? std::vector<double>{0.5 * ref.safety_factor, std::min(0.95, 1.6 * ref.safety_factor)}
                           : number_list(f.safety_text, "--safety-factors");
  if (wants("speed"))
    o.speeds = f.speeds_text.empty() ? scaled(ref.speed, {0.5, 2.0}) : number_list(f.speeds_text, "--speeds-m-s");
  if (wants("damping")) o.dampings = number_list(f.dampings_text, "--dampings");
  if (wants("margins")) o.margin_factors = number_list(f.margins_text, "--margin-factors");
  o.vary_sleeping = wants("sleeping");
  if (wants("steady")) {
    o.steady_lengths = f.steady_text.empty() ? scaled(ref.margins.steady_length, {0.5, 2.0})
                                             : number_list(f.steady_text, "--steady-mm");
    if (!f.steady_text.empty())
      for (double& l : o.steady_lengths) l = models::units::from_mm(l);
  }
}

/// The reference cut (the preset's, with the reference flags) and the knobs' settings.
CuttingFidelityOptions cutting_study_options(const po::variables_map& vm, const FidelityFlags& f,
                                             const std::vector<double>& sp, const CuttingPreset& preset,
                                             const models::DemMaterial& base) {
  CuttingFidelityOptions o;
  LinearCuttingOptions& ref = o.reference;
  ref.spacing = models::units::from_mm(sp[0]);
  ref.penetration = models::units::from_mm(sp[1]);
  apply_cutting_preset(preset, base, ref);
  if (vm.count("reference-steady-mm")) ref.margins.steady_length = models::units::from_mm(f.steady_mm);
  set_positive_mm(vm, "reference-side-margin-mm", f.side_mm, ref.margins.side);
  set_positive_mm(vm, "reference-depth-margin-mm", f.below_mm, ref.margins.below);
  ref.second_pass = !f.single_pass;
  o.reference_radius = preset.radius > 0.0 ? preset.radius : base.radius_mean;
  o.seeds = f.seeds;
  add_knob_settings(f, o);
  return o;
}

/// With --out: the runs kept in DIR/runs under the key of these inputs, and the cuts'
/// checkpoints beside them (set in `o`).
std::optional<SavedRuns> fidelity_saved_runs(const std::vector<std::string>& args, const FidelityFlags& f,
                                             std::vector<std::filesystem::path> read_files,
                                             const Loaded<models::DiscCutter>& cutter, CuttingFidelityOptions& o) {
  if (f.out_dir.empty()) return std::nullopt;
  if (!cutter.file.empty()) read_files.push_back(cutter.file);
  const std::string key = study_key(design::code_version(), "fidelity", args, cutting_study_settings(o), read_files);
  SavedRuns saved{std::filesystem::path(f.out_dir) / "runs", "fidelity", key, f.resume, saved_run_notices()};
  // Checkpoints in a folder of their inputs' own: a study started with other flags never
  // meets (and refuses) a cut checkpoint of these.
  o.checkpoint_dir = saved.dir() / ("checkpoints-" + models::fnv1a_hex(key));
  o.resume_checkpoints = f.resume;
  return saved;
}

/// The study's JSON: the table and the reference it was measured against.
nlohmann::ordered_json fidelity_json(const FidelityTable& table, const FidelityFlags& f, const std::vector<double>& sp,
                                     const CuttingPreset& preset, const CuttingFidelityOptions& o,
                                     const BlockMargins& ref_margins, const Loaded<models::DiscCutter>& cutter) {
  nlohmann::ordered_json j = table_json(table);
  j["study"] = "fidelity";
  j["spacing_mm"] = sp[0];
  j["penetration_mm"] = sp[1];
  j["preset"] = preset.name;
  j["reference_radius_mm"] = o.reference_radius * 1e3;
  j["reference_speed_m_s"] = o.reference.speed;
  j["reference_steady_mm"] = o.reference.margins.steady_length * 1e3;
  j["reference_side_margin_mm"] = ref_margins.side * 1e3;
  j["reference_below_margin_mm"] = ref_margins.below * 1e3;
  j["pass"] = f.single_pass ? 1 : 2;
  j["threads"] = f.threads;
  j["cutter"] = cutter_json(cutter);
  return j;
}

int run_fidelity(const std::vector<std::string>& args) {
  FidelityFlags f;
  const po::options_description options = fidelity_options(f);
  po::variables_map vm;
  if (!parse_flags(args, options, vm)) return kExitOk;
  require_in_range("--threads", f.threads, 1, 256);
  require_out_for_saved_runs(f.resume, vm, f.runs_text, f.out_dir);
  const std::vector<double> sp = study_case(f.case_text);
  const CuttingPreset& preset = cutting_preset(f.preset_name);
  const auto cutter = load_cutter_input(vm, f.cutter);
  const StudyMaterials materials = load_study_materials(f);
  const MaterialForRadius material_for = material_for_radius(materials);

  CuttingFidelityOptions o = cutting_study_options(vm, f, sp, preset, materials.base);
  o.validate(cutter.value);
  const auto only = selected_runs(vm, f.runs_text, o.run_count());
  for (const auto& name : materials.missing)
    std::fprintf(stderr, "tbm study: warning: calibrated material '%s' was not found; not used.\n", name.c_str());
  const ResolutionMaterial reference_material = material_for(o.reference_radius);
  if (!reference_material.note.empty())
    std::fprintf(stderr, "tbm study: warning: %s\n", reference_material.note.c_str());

  const std::optional<SavedRuns> saved = fidelity_saved_runs(args, f, materials.read_files, cutter, o);
  tbb::task_arena arena(threads_per_rank(f.threads));
  const RunProgress progress = saved ? RunProgress{} : RunProgress(report_run);  // saved runs report themselves
  const auto made = table_or_progress(
      [&] {
        return run_cutting_fidelity_study(material_for, cutter.value, o, &arena, progress,
                                          saved_runs_mapper(saved, rank_mapper(), only));
      },
      f.json);
  if (!o.checkpoint_dir.empty()) {
    std::error_code ignored;
    std::filesystem::remove(o.checkpoint_dir, ignored);  // the folder, once its cuts are done (empty)
  }
  if (!made) return kExitOk;
  const FidelityTable& table = *made;

  const LinearCuttingOptions& ref = o.reference;
  const BlockMargins ref_margins = effective_margins(ref, cutter.value);
  std::ostringstream title;
  title << "Fidelity of the linear cutting test: S " << sp[0] << " mm, p " << sp[1] << " mm, reference preset "
        << preset.name << " (" << o.reference_radius * 1e3 << " mm spheres, " << ref.speed << " m/s, steady "
        << ref.margins.steady_length * 1e3 << " mm, side " << ref_margins.side * 1e3 << " / below "
        << ref_margins.below * 1e3 << " mm), " << (f.single_pass ? "unrelieved pass" : "relieved pass") << ", "
        << f.threads << " thread(s)";
  const nlohmann::ordered_json j = fidelity_json(table, f, sp, preset, o, ref_margins, cutter);
  return finish_study(f.out_dir, "fidelity", table, j, title.str(), f.json);
}

int run_lab_study(const std::vector<std::string>& args) {
  std::string material_file = kDefaultDemMaterial, out_dir, resolutions_text = "6,8,14", rates_text = "0.25,1,2";
  LabFidelityOptions o;
  int threads = tbb::info::default_concurrency();
  std::string runs_text;
  bool json = false, resume = false;
  po::options_description options(
      "tbm study lab: UCS, BTS, E and ν of a material against the specimens' resolution (particles across) and\n"
      "the strain rate, one at a time from a reference, with packing seeds at the reference for the scatter.\n\n"
      "options");
  // clang-format off
  options.add_options()
      ("material", po::value(&material_file)->default_value(material_file), "DEM material file or name")
      ("particles-across", po::value(&o.particles_across)->default_value(o.particles_across), "reference resolution")
      ("strain-rate", po::value(&o.strain_rate)->default_value(o.strain_rate), "reference strain rate, 1/s")
      ("resolutions", po::value(&resolutions_text)->default_value(resolutions_text), "other particles-across values")
      ("strain-rates", po::value(&rates_text)->default_value(rates_text), "other strain rates, 1/s")
      ("seeds", po::value(&o.seeds)->default_value(o.seeds), "packings at the reference (>= 3 for a scatter)")
      ("threads", po::value(&threads)->default_value(threads), "TBB threads")
      ("out", po::value(&out_dir), "write lab.csv/.json/.md and the plot lab.svg into DIR; each finished run is kept in DIR/runs")
      ("resume", po::bool_switch(&resume), "with --out: read the runs DIR/runs holds for the same inputs")
      ("runs", po::value(&runs_text), kRunsHelp)
      ("json", po::bool_switch(&json), "print one JSON object on stdout")
      ("help,h", "show this help");
  // clang-format on
  po::variables_map vm;
  if (!parse_flags(args, options, vm)) return kExitOk;
  require_in_range("--threads", threads, 1, 256);
  require_out_for_saved_runs(resume, vm, runs_text, out_dir);
  o.resolutions = number_list(resolutions_text, "--resolutions");
  o.strain_rates = number_list(rates_text, "--strain-rates");
  o.validate();
  const auto only = selected_runs(vm, runs_text, o.run_count());
  const auto path = models::resolve_preset_file(material_file, models::PresetKind::Material);
  const models::DemMaterial dem = models::load_dem_material(path);
  std::optional<SavedRuns> saved;
  if (!out_dir.empty())
    saved = SavedRuns{std::filesystem::path(out_dir) / "runs", "lab",
                      study_key(design::code_version(), "lab", args, lab_study_settings(o), {path}), resume,
                      saved_run_notices()};
  tbb::task_arena arena(threads_per_rank(threads));
  const RunProgress progress = saved ? RunProgress{} : RunProgress(report_run);  // saved runs report themselves
  const auto made = table_or_progress(
      [&] {
        return run_lab_fidelity_study(make_lab_material(dem), o, &arena, progress,
                                      saved_runs_mapper(saved, rank_mapper(), only));
      },
      json);
  if (!made) return kExitOk;
  const FidelityTable& table = *made;
  std::ostringstream title;
  title << "Fidelity of the virtual laboratory: " << dem.name << ", reference " << o.particles_across
        << " particles across at " << o.strain_rate << " 1/s, " << threads << " thread(s)";
  nlohmann::ordered_json j = table_json(table);
  j["study"] = "lab";
  j["material"] = dem.name;
  j["material_file"] = models::data_relative_name(path);
  j["threads"] = threads;
  return finish_study(out_dir, "lab", table, j, title.str(), json);
}

int run_study(const std::vector<std::string>& args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << "usage: tbm study fidelity|lab [options]   (tbm study fidelity --help for the options)\n";
    return kExitOk;
  }
  if (args.empty() || (args[0] != "fidelity" && args[0] != "lab"))
    throw InputError("tbm study needs the study as its first word, '" + (args.empty() ? std::string() : args[0]) +
                     "' was given: it must be fidelity or lab.");
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  return args[0] == "fidelity" ? run_fidelity(rest) : run_lab_study(rest);
}

}  // namespace

const CommandRegistration kStudyCommand("study", "speed against accuracy: fidelity tables of the cut and the lab",
                                        run_study, 210);

}  // namespace tbmdem::app

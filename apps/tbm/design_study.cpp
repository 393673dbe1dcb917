#include "design_study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "job_ranks.hpp"
#include "sizing_json.hpp"
#include "tbmdem/design/evaluation_cache.hpp"
#include "tbmdem/models/atomic_write.hpp"
#include "tbmdem/models/units.hpp"
#include "tbmdem/scenes/cutting_speed.hpp"

namespace tbmdem::app {

namespace units = models::units;
using namespace tbmdem::design;

namespace {

/// Grid step of the paper's study, the default first step of the local stage.
constexpr double kDefaultSpacingStep = 0.020;      // m
constexpr double kDefaultPenetrationStep = 0.002;  // m

std::optional<EvaluationCache> study_cache(const DesignSetup& setup) {
  if (setup.out.empty()) return std::nullopt;
  return EvaluationCache(cache_directory(setup.out));
}

/// Mean, mean absolute, smallest and largest DEM − CFM difference of SE, F_N, F_R, %.
nlohmann::ordered_json difference_summary(const std::vector<std::pair<Evaluation, Evaluation>>& pairs) {
  nlohmann::ordered_json j;
  j["points"] = pairs.size();
  if (pairs.empty()) return j;
  auto stats = [&](auto member) {
    double sum = 0.0, abs_sum = 0.0, lo = INFINITY, hi = -INFINITY;
    for (const auto& [d, c] : pairs) {
      const double v = percent_difference(d.*member, c.*member);
      sum += v, abs_sum += std::abs(v), lo = std::min(lo, v), hi = std::max(hi, v);
    }
    const double n = double(pairs.size());
    return nlohmann::ordered_json{{"mean", sum / n}, {"mean_absolute", abs_sum / n}, {"min", lo}, {"max", hi}};
  };
  j["specific_energy"] = stats(&Evaluation::specific_energy);
  j["normal"] = stats(&Evaluation::normal);
  j["rolling"] = stats(&Evaluation::rolling);
  return j;
}

void write_study_file(const DesignSetup& setup, const char* name, const std::string& text) {
  if (setup.out.empty() || !job_ranks().is_root()) return;  // under mpirun rank 0 writes
  write_file_atomically(setup.out / name, text);
}

}  // namespace

nlohmann::ordered_json run_sweep_study(const DesignSetup& setup, const SweepGrid& grid, const char* command) {
  grid.validate(setup.inputs.cutter);
  const Objective cfm(setup.inputs, Fidelity::cfm());
  std::optional<Objective> dem;
  if (setup.fidelity.is_dem()) dem.emplace(setup.inputs, setup.fidelity);
  const auto cache = study_cache(setup);
  if (dem)
    std::fprintf(stderr,
                 "tbm %s: sweep of %zu points, DEM at preset %s beside the CFM (cached cuts are read, not run)\n",
                 command, grid.spacings.size() * grid.penetrations.size(), setup.fidelity.preset.c_str());
  const auto points =
      run_sweep(cfm, dem ? &*dem : nullptr, grid, cache ? &*cache : nullptr, progress_runner(setup.threads, command));

  nlohmann::ordered_json j;
  j["command"] = "sweep";
  j["inputs"] = inputs_json(setup);
  nlohmann::ordered_json s = nlohmann::ordered_json::array(), p = nlohmann::ordered_json::array();
  for (double v : grid.spacings) s.push_back(units::to_mm(v));
  for (double v : grid.penetrations) p.push_back(units::to_mm(v));
  j["spacings_mm"] = s;
  j["penetrations_mm"] = p;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  std::vector<std::pair<Evaluation, Evaluation>> pairs;
  std::ostringstream csv;
  csv << std::setprecision(10)
      << "spacing_mm,penetration_mm,spacing_to_penetration,cfm_normal_kN,cfm_rolling_kN,cfm_side_kN,"
         "cfm_specific_energy_kWh_m3,dem_normal_kN,dem_rolling_kN,dem_side_kN,dem_specific_energy_kWh_m3,"
         "dem_minus_cfm_normal_percent,dem_minus_cfm_rolling_percent,dem_minus_cfm_specific_energy_percent\n";
  for (const auto& pt : points) {
    nlohmann::ordered_json e;
    e["spacing_mm"] = units::to_mm(pt.at.spacing);
    e["penetration_mm"] = units::to_mm(pt.at.penetration);
    e["spacing_to_penetration"] = pt.at.spacing / pt.at.penetration;
    e["cfm"] = evaluation_json(pt.cfm);
    csv << units::to_mm(pt.at.spacing) << ',' << units::to_mm(pt.at.penetration) << ','
        << pt.at.spacing / pt.at.penetration << ',' << units::to_kN(pt.cfm.normal) << ','
        << units::to_kN(pt.cfm.rolling) << ',' << units::to_kN(pt.cfm.side) << ','
        << units::to_kWh_per_m3(pt.cfm.specific_energy);
    if (pt.dem) {
      e["dem"] = evaluation_json(*pt.dem);
      e["dem_minus_cfm_percent"] = difference_json(*pt.dem, pt.cfm);
      pairs.emplace_back(*pt.dem, pt.cfm);
      csv << ',' << units::to_kN(pt.dem->normal) << ',' << units::to_kN(pt.dem->rolling) << ','
          << units::to_kN(pt.dem->side) << ',' << units::to_kWh_per_m3(pt.dem->specific_energy) << ','
          << percent_difference(pt.dem->normal, pt.cfm.normal) << ','
          << percent_difference(pt.dem->rolling, pt.cfm.rolling) << ','
          << percent_difference(pt.dem->specific_energy, pt.cfm.specific_energy);
    } else {
      csv << ",,,,,,,";
    }
    csv << '\n';
    list.push_back(e);
  }
  j["points"] = list;
  j["dem_minus_cfm_percent"] = difference_summary(pairs);
  write_study_file(setup, kSweepTable, csv.str());
  write_study_file(setup, kSweepFile, j.dump(2) + "\n");
  return j;
}

namespace {
/// The local stage: DEM cuts around the CFM optimum (a stencil in one batch, then
/// COBYLA), each point beside the CFM at it; writes the stage into `j`, the DEM–CFM pairs
/// and points, and moves the optimum to the best DEM point that meets the limits.
void run_local_stage(const DesignSetup& setup, const OptimizeSettings& settings, const DesignProblem& problem,
                     const StageReport& global, const char* command, nlohmann::ordered_json& j,
                     std::vector<std::pair<Evaluation, Evaluation>>& pairs, nlohmann::ordered_json& dem_points,
                     DesignPoint& final_point, std::string& final_stage) {
  const Objective dem(setup.inputs, *settings.local);
  const auto cache = study_cache(setup);
  LocalSearchOptions lo;
  lo.start = global.best->evaluation.at;
  lo.spacing_step = settings.spacing_step > 0.0 ? settings.spacing_step : kDefaultSpacingStep;
  lo.penetration_step = settings.penetration_step > 0.0 ? settings.penetration_step : kDefaultPenetrationStep;
  lo.max_evaluations = settings.local_evaluations;
  lo.prefetch_stencil = settings.stencil;
  std::fprintf(stderr,
               "tbm %s: local search on DEM (%s) from the CFM optimum: %s%zu cuts in one batch, then up to %d "
               "COBYLA evaluations\n",
               command, dem.fidelity().key().c_str(), settings.stencil ? "stencil of " : "",
               settings.stencil ? local_stencil(problem.bounds, lo).size() : std::size_t(0), lo.max_evaluations);
  const StageReport local =
      local_search(problem, dem, cache ? &*cache : nullptr, progress_runner(setup.threads, command), lo);
  std::fprintf(stderr, "tbm %s: local stage: %zu DEM points, %zu cuts run, the others read from the cache\n", command,
               local.evaluated.size(), local.simulations);
  j["local"] = stage_json(local, problem.machine, true);
  // How far from quasi-static the DEM cuts ran (cutting_speed.hpp): v/v* of the scene.
  const double speed = dem.cutting_options(lo.start).speed;
  j["local"]["cutter_speed_m_s"] = speed;
  j["local"]["cutting_speed_number"] = dem::cutting_speed_number(speed, setup.inputs.material);
  for (const auto& d : local.evaluated) {
    const Evaluation c = cfm_evaluation(setup.inputs, d.evaluation.at);
    pairs.emplace_back(d.evaluation, c);
    nlohmann::ordered_json p;
    p["dem"] = evaluation_json(d.evaluation);
    p["cfm"] = evaluation_json(c);
    p["dem_feasible"] = d.feasible();
    p["dem_minus_cfm_percent"] = difference_json(d.evaluation, c);
    if (cache)
      p["force_history"] = std::filesystem::relative(cache->history_file(d.evaluation.key), setup.out).string();
    dem_points.push_back(p);
  }
  if (local.best) {
    final_point = *local.best;
    final_stage = "local";
  } else {
    std::fprintf(stderr, "tbm %s: no DEM point of the local stage meets the limits; the optimum stays the CFM one\n",
                 command);
    j["local_note"] = "no DEM-evaluated point meets the cutter's and the machine's limits; the optimum is the CFM one";
  }
}
}  // namespace

nlohmann::ordered_json run_optimize_study(const DesignSetup& setup, const OptimizeSettings& settings,
                                          const char* command) {
  DesignProblem problem;
  problem.machine = setup.machine.value;
  problem.cutter = setup.inputs.cutter;
  problem.bounds = setup.bounds;
  problem.goal = settings.goal;
  const Objective cfm(setup.inputs, Fidelity::cfm());
  // Progress only when a long (DEM) stage follows: the CFM stage takes a fraction of a second.
  const bool verbose = settings.local.has_value();
  if (verbose)
    std::fprintf(stderr, "tbm %s: global search (%s) on the CFM model: GN_ORIG_DIRECT, then LN_COBYLA\n", command,
                 design_goal_key(settings.goal).c_str());
  const StageReport global = global_search(problem, cfm, settings.global);
  if (verbose)
    std::fprintf(stderr, "tbm %s: global optimum S %.2f mm, p %.3f mm after %d CFM evaluations\n", command,
                 units::to_mm(global.best->evaluation.at.spacing), units::to_mm(global.best->evaluation.at.penetration),
                 global.evaluations);

  nlohmann::ordered_json j;
  j["command"] = "optimize";
  j["inputs"] = inputs_json(setup);
  j["goal"] = design_goal_key(settings.goal);
  j["global"] = stage_json(global, problem.machine, false);

  DesignPoint final_point = *global.best;
  std::string final_stage = "global";
  std::vector<std::pair<Evaluation, Evaluation>> pairs;
  nlohmann::ordered_json dem_points = nlohmann::ordered_json::array();
  if (settings.local)
    run_local_stage(setup, settings, problem, global, command, j, pairs, dem_points, final_point, final_stage);
  const Evaluation cfm_at = cfm_evaluation(setup.inputs, final_point.evaluation.at);
  j["optimum_stage"] = final_stage;
  j["optimum"] = point_json(final_point, problem.machine);
  j["cfm_at_optimum"] = point_json(assess(problem, cfm_at), problem.machine);
  for (const auto& [d, c] : pairs)
    if (d.at.spacing == cfm_at.at.spacing && d.at.penetration == cfm_at.at.penetration) {
      j["dem_at_optimum"] = evaluation_json(d);
      j["dem_minus_cfm_percent_at_optimum"] = difference_json(d, c);
      if (!setup.out.empty())
        j["optimum_force_history"] =
            std::filesystem::relative(EvaluationCache(cache_directory(setup.out)).history_file(d.key), setup.out)
                .string();
    }
  j["dem_points"] = dem_points;
  j["dem_minus_cfm_percent"] = difference_summary(pairs);
  write_study_file(setup, kOptimumFile, j.dump(2) + "\n");
  return j;
}

namespace {
/// ", cutter at v m/s = n v*" of a local stage (empty for a file written before the number existed).
std::string local_speed_text(const nlohmann::ordered_json& local) {
  if (!local.contains("cutting_speed_number")) return "";
  const double number = local.at("cutting_speed_number").get<double>();
  return ", cutter at " + table_number(local.at("cutter_speed_m_s").get<double>(), 3) +
         " m/s = " + table_number(number, 3) + " v*" +
         (number > dem::kQuasiStaticSpeedNumber ? " (not quasi-static: the DEM forces are overstated)" : "");
}
}  // namespace

void print_optimum(std::ostream& out, const nlohmann::ordered_json& j, const char* command) {
  const auto& o = j.at("optimum");
  const auto& s = o.at("sizing");
  out << "tbm " << command << ": "
      << (j.at("goal") == "min-se" ? "minimum specific energy" : "maximum penetration rate")
      << " within the cutter's and the machine's limits\n";
  out << "  global stage  " << j.at("global").at("algorithm").get<std::string>() << " on "
      << j.at("global").at("fidelity").get<std::string>() << ", " << j.at("global").at("evaluations").get<int>()
      << " evaluations (" << j.at("global").at("stop_reason").get<std::string>() << ")\n";
  if (j.contains("local"))
    out << "  local stage   " << j.at("local").at("algorithm").get<std::string>() << " on "
        << j.at("local").at("fidelity").get<std::string>() << ", "
        << j.at("local").at("distinct_points").get<std::size_t>() << " points, "
        << j.at("local").at("simulations").get<std::size_t>() << " cuts run ("
        << j.at("local").at("stop_reason").get<std::string>() << ")" << local_speed_text(j.at("local")) << "\n";
  out << "  optimum from  the " << j.at("optimum_stage").get<std::string>() << " stage ("
      << o.at("fidelity").get<std::string>() << " forces)\n\n";
  auto num = [&](const char* name, double v, const std::string& unit) { print_row(out, name, table_number(v), unit); };
  num("spacing S", o.at("spacing_mm"), "mm");
  num("penetration p", o.at("penetration_mm"), "mm");
  num("S/p", o.at("spacing_to_penetration"), "");
  num("specific energy SE (eq. 1)", o.at("specific_energy_kWh_m3"), "kWh/m³");
  num("normal force F_N", o.at("normal_kN"), "kN");
  num("rolling force F_R", o.at("rolling_kN"), "kN");
  print_row(out, "cutters N_c", std::to_string(s.at("cutters").get<int>()), cutter_roles_text(s));
  num("thrust F_T (eq. 2)", s.at("thrust_kN"), "kN");
  num("drive torque f_L·Σ r_k F_R", s.at("drive_torque_kNm"), "kN·m");
  num("power (eq. 5)", s.at("power_kW"), "kW");
  num("cutterhead speed", s.at("rpm"), "rpm");
  num("penetration rate p·RPM", s.at("penetration_rate_m_h"), "m/h");
  num("penetration rate (eq. 6)", s.at("penetration_rate_eq6_m_h"), "m/h");
  num("advance rate", s.at("advance_rate_m_day"), "m/day");
  print_row(out, "binding limit", s.at("binding_limit").get<std::string>(), "");
  if (j.contains("dem_minus_cfm_percent_at_optimum")) {
    const auto& d = j.at("dem_minus_cfm_percent_at_optimum");
    num("DEM − CFM at the optimum: SE", d.at("specific_energy"), "%");
    num("DEM − CFM at the optimum: F_N", d.at("normal"), "%");
    num("DEM − CFM at the optimum: F_R", d.at("rolling"), "%");
  }
  const auto& summary = j.at("dem_minus_cfm_percent");
  if (summary.at("points").get<std::size_t>() > 0)
    num("DEM − CFM over the DEM points: |SE|", summary.at("specific_energy").at("mean_absolute"), "% (mean)");
}

}  // namespace tbmdem::app

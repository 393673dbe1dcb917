#include "design_inputs.hpp"

#include <tbb/info.h>

#include <cstdio>
#include <iostream>
#include <mutex>

#include "command_line.hpp"
#include "job_ranks.hpp"
#include "sizing_json.hpp"
#include "tbmdem/design/distributed_runner.hpp"
#include "tbmdem/models/data_files.hpp"
#include "tbmdem/models/preset_files.hpp"
#include "tbmdem/models/units.hpp"
#include "tbmdem/scenes/cutting_presets.hpp"

namespace tbmdem::app {

namespace po = boost::program_options;
namespace units = models::units;
using namespace tbmdem::design;

void add_design_options(po::options_description& options, DesignFlags& flags, const std::string& default_fidelity,
                        const std::string& fidelity_help) {
  flags.fidelity = default_fidelity;
  add_rock_options(options, flags.rock);
  add_cutter_options(options, flags.cutter);
  add_csm_options(options, flags.csm);
  // clang-format off
  options.add_options()
      ("machine", po::value(&flags.machine)->default_value(flags.machine),
       "machine file (TOML) or preset name under data/machines")
      ("material", po::value(&flags.material)->default_value(flags.material),
       "DEM material file or preset name under data/materials (granite-coarse: the shipped calibration; "
       "granite-initial until it exists)")
      ("fidelity", po::value(&flags.fidelity)->default_value(flags.fidelity), fidelity_help.c_str())
      ("preset", po::value(&flags.preset)->default_value(flags.preset),
       ("cutting preset of --fidelity dem: " + dem::cutting_presets_help()).c_str())
      ("radius-mm", po::value(&flags.radius_mm), "DEM: mean sphere radius, mm (default: the preset's)")
      ("speed-m-s", po::value(&flags.speed_m_s), "DEM: cutter speed, m/s (default: the preset's)")
      ("steady-mm", po::value(&flags.steady_mm), "DEM: steady length of each pass, mm (default: the preset's)")
      ("side-margin-mm", po::value(&flags.side_mm), "DEM: rock beyond each outer groove edge, mm (default max(S, 40))")
      ("depth-margin-mm", po::value(&flags.below_mm), "DEM: rock below the cut, mm (default max(5p, 45))")
      ("block", po::value(&flags.block)->default_value(flags.block),
       "DEM: auto (sized from the scene) or paper (0.4 x 0.2 x 0.05 m)")
      ("no-sleep", po::bool_switch(&flags.no_sleep), "DEM: integrate every sphere every step")
      ("seed", po::value(&flags.seed)->default_value(flags.seed), "DEM: packing seed")
      ("threads", po::value(&flags.threads), "TBB threads for the DEM cuts (default: all cores)")
      ("out", po::value(&flags.out), "study folder: results, and the evaluation cache in DIR/cache");
  // clang-format on
}

void add_bounds_options(po::options_description& options, DesignFlags& flags) {
  // clang-format off
  options.add_options()
      ("spacing-min-mm", po::value(&flags.spacing_min_mm)->default_value(flags.spacing_min_mm), "smallest spacing S, mm")
      ("spacing-max-mm", po::value(&flags.spacing_max_mm)->default_value(flags.spacing_max_mm), "largest spacing S, mm")
      ("penetration-min-mm", po::value(&flags.penetration_min_mm)->default_value(flags.penetration_min_mm),
       "smallest penetration p, mm")
      ("penetration-max-mm", po::value(&flags.penetration_max_mm)->default_value(flags.penetration_max_mm),
       "largest penetration p, mm");
  // clang-format on
}

namespace {

std::filesystem::path resolve_material(const po::variables_map& vm, const DesignFlags& flags, const char* command) {
  try {
    return models::resolve_preset_file(flags.material, models::PresetKind::Material);
  } catch (const InputError&) {
    if (given(vm, "material") || flags.material != kDefaultDesignMaterial) throw;
    std::fprintf(stderr,
                 "tbm %s: notice: the calibrated material %s is not shipped in this tree yet; using %s (uncalibrated "
                 "first guess) instead.\n",
                 command, kDefaultDesignMaterial, kFallbackDesignMaterial);
    return models::resolve_preset_file(kFallbackDesignMaterial, models::PresetKind::Material);
  }
}

}  // namespace

DesignSetup load_design_setup(const po::variables_map& vm, const DesignFlags& flags, bool needs_material,
                              const char* command) {
  DesignSetup s;
  s.fidelity = parse_fidelity(flags.fidelity, flags.preset, "--fidelity");
  s.threads = flags.threads > 0 ? flags.threads : tbb::info::default_concurrency();
  if (vm.count("threads")) require_in_range("--threads", flags.threads, 1, 256);
  if (flags.block != "auto" && flags.block != "paper")
    throw InputError("--block = " + flags.block + " is not allowed: it must be auto or paper.");
  s.rock = load_rock_input(vm, flags.rock);
  s.cutter = load_cutter_input(vm, flags.cutter);
  s.machine.file = models::resolve_preset_file(flags.machine, models::PresetKind::Machine);
  s.machine.value = models::load_machine(s.machine.file);
  s.inputs.rock = s.rock.value;
  s.inputs.cutter = s.cutter.value;
  s.inputs.csm = csm_options(flags.csm);
  if (needs_material) {
    s.material_file = resolve_material(vm, flags, command);
    s.inputs.material = models::load_dem_material(s.material_file);
  }
  DemScene& scene = s.inputs.scene;
  set_positive_mm(vm, "radius-mm", flags.radius_mm, scene.radius);
  set_positive_mm(vm, "steady-mm", flags.steady_mm, scene.steady_length);
  set_positive_mm(vm, "side-margin-mm", flags.side_mm, scene.side_margin);
  set_positive_mm(vm, "depth-margin-mm", flags.below_mm, scene.below_margin);
  if (vm.count("speed-m-s")) {
    require_in_range("--speed-m-s (cutter speed)", flags.speed_m_s, 0.01, 100.0);
    scene.speed = flags.speed_m_s;
  }
  scene.paper_block = flags.block == "paper";
  scene.sleeping = !flags.no_sleep;
  scene.seed = flags.seed;
  s.bounds.spacing_min = units::from_mm(flags.spacing_min_mm);
  s.bounds.spacing_max = units::from_mm(flags.spacing_max_mm);
  s.bounds.penetration_min = units::from_mm(flags.penetration_min_mm);
  s.bounds.penetration_max = units::from_mm(flags.penetration_max_mm);
  s.out = flags.out;
  return s;
}

std::filesystem::path cache_directory(const std::filesystem::path& out) { return out / "cache"; }

CaseRunner progress_runner(int threads, const char* command) {
  const std::string name = command;
  auto report = [name](const BatchProgress& p) {
    const Evaluation& e = p.evaluation;
    std::fprintf(
        stderr,
        "tbm %s: DEM cut %zu/%zu done: S %.1f mm, p %.2f mm, F_N %.1f kN, SE %.2f kWh/m³, %.0f s on %d thread(s)\n",
        name.c_str(), p.done, p.total, units::to_mm(e.at.spacing), units::to_mm(e.at.penetration),
        units::to_kN(e.normal), units::to_kWh_per_m3(e.specific_energy), e.wall_seconds, p.threads_per_case);
    std::fflush(stderr);
  };
  // Under mpirun the cases go round the ranks (each with its share of the machine's
  // threads); alone, they share this process's threads.
  if (job_ranks().size() > 1) return distributed_runner(job_ranks(), threads_per_rank(threads), report);
  return local_runner(threads, report);
}

nlohmann::ordered_json inputs_json(const DesignSetup& s) {
  nlohmann::ordered_json j;
  j["rock"] = rock_json(s.rock);
  j["cutter"] = cutter_json(s.cutter);
  nlohmann::ordered_json m;
  m["file"] = models::data_relative_name(s.machine.file);
  m["name"] = s.machine.value.name;
  for (const auto& f : models::machine_fields()) m[std::string(f.key)] = f.in_key_unit(s.machine.value);
  j["machine"] = m;
  j["csm"] = {{"psi", s.inputs.csm.psi},
              {"beta_rule", std::string(models::resultant_angle_rule_key(s.inputs.csm.beta_rule))},
              {"coefficient_C", s.inputs.csm.coefficient}};
  if (!s.material_file.empty()) {
    nlohmann::ordered_json mat;
    mat["file"] = models::data_relative_name(s.material_file);
    mat["name"] = s.inputs.material.name;
    mat["source"] = s.inputs.material.source;
    mat["law"] = s.inputs.material.law;
    for (const auto& f : models::dem_material_fields()) mat[std::string(f.key)] = f.in_key_unit(s.inputs.material);
    mat["provenance"] = s.inputs.material.provenance;
    j["material"] = mat;
    // The radius the cuts use: the scene's, else the preset's (coarse re-sizes the spheres), else the file's.
    const double preset_radius = s.fidelity.is_dem() ? dem::cutting_preset(s.fidelity.preset).radius : 0.0;
    j["dem_sphere_radius_mm"] = units::to_mm(s.inputs.scene.radius > 0.0 ? s.inputs.scene.radius
                                             : preset_radius > 0.0       ? preset_radius
                                                                         : s.inputs.material.radius_mean);
    const DemScene& sc = s.inputs.scene;
    j["scene"] = {{"radius_mm", units::to_mm(sc.radius)},
                  {"speed_m_s", sc.speed},
                  {"steady_mm", units::to_mm(sc.steady_length)},
                  {"side_margin_mm", units::to_mm(sc.side_margin)},
                  {"depth_margin_mm", units::to_mm(sc.below_margin)},
                  {"paper_block", sc.paper_block},
                  {"sleeping", sc.sleeping},
                  {"seed", sc.seed},
                  {"note", "0 takes the preset's value or the cutting test's default"}};
  }
  j["fidelity"] = s.fidelity.key();
  j["bounds"] = {{"spacing_min_mm", units::to_mm(s.bounds.spacing_min)},
                 {"spacing_max_mm", units::to_mm(s.bounds.spacing_max)},
                 {"penetration_min_mm", units::to_mm(s.bounds.penetration_min)},
                 {"penetration_max_mm", units::to_mm(s.bounds.penetration_max)}};
  j["threads"] = s.threads;
  j["code_version"] = code_version();
  return j;
}

nlohmann::ordered_json evaluation_json(const Evaluation& e) {
  nlohmann::ordered_json j;
  j["spacing_mm"] = units::to_mm(e.at.spacing);
  j["penetration_mm"] = units::to_mm(e.at.penetration);
  j["spacing_to_penetration"] = e.at.spacing / e.at.penetration;
  j["fidelity"] = e.fidelity;
  j["normal_kN"] = units::to_kN(e.normal);
  j["rolling_kN"] = units::to_kN(e.rolling);
  j["side_kN"] = units::to_kN(e.side);
  j["specific_energy_kWh_m3"] = units::to_kWh_per_m3(e.specific_energy);
  if (!e.key.empty()) {
    j["normal_peak_kN"] = units::to_kN(e.normal_peak);
    j["unrelieved_normal_kN"] = units::to_kN(e.unrelieved_normal);
    j["unrelieved_rolling_kN"] = units::to_kN(e.unrelieved_rolling);
    j["particles"] = e.particles;
    j["steps"] = e.steps;
    j["wall_seconds"] = e.wall_seconds;
    j["key"] = e.key;
    j["from_cache"] = e.from_cache;
  }
  return j;
}

nlohmann::ordered_json point_json(const DesignPoint& d, const models::Machine& machine) {
  nlohmann::ordered_json j = evaluation_json(d.evaluation);
  j["feasible"] = d.feasible();
  j["worst_constraint"] = d.worst_constraint;
  if (!d.invalid.empty()) j["invalid"] = d.invalid;
  nlohmann::ordered_json s = sizing_json(d.sizing, machine);
  s["layout"] = layout_json(d.sizing.layout);
  j["sizing"] = s;
  return j;
}

nlohmann::ordered_json difference_json(const Evaluation& dem, const Evaluation& cfm) {
  return {{"normal", percent_difference(dem.normal, cfm.normal)},
          {"rolling", percent_difference(dem.rolling, cfm.rolling)},
          {"specific_energy", percent_difference(dem.specific_energy, cfm.specific_energy)}};
}

nlohmann::ordered_json stage_json(const StageReport& stage, const models::Machine& machine, bool with_points) {
  nlohmann::ordered_json j;
  j["algorithm"] = stage.algorithm;
  j["fidelity"] = stage.fidelity;
  j["evaluations"] = stage.evaluations;
  j["distinct_points"] = stage.evaluated.size();
  j["simulations"] = stage.simulations;
  j["stop_reason"] = stage.stop_reason;
  if (stage.best) j["best"] = point_json(*stage.best, machine);  // absent when no point was feasible
  if (with_points) {
    nlohmann::ordered_json points = nlohmann::ordered_json::array();
    for (const auto& d : stage.evaluated) {
      nlohmann::ordered_json p = evaluation_json(d.evaluation);
      p["feasible"] = d.feasible();
      p["worst_constraint"] = d.worst_constraint;
      if (d.invalid.empty())
        p["binding_limit"] = std::string(models::sizing_limit_key(d.sizing.binding_limit));
      else
        p["invalid"] = d.invalid;
      points.push_back(p);
    }
    j["points"] = points;
  }
  return j;
}

}  // namespace tbmdem::app

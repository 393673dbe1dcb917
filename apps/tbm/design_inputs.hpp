#pragma once
// Inputs shared by `tbm sweep`, `tbm optimize` and `tbm design`: rock, cutter,
// machine, DEM material, fidelity, DEM scene overrides, search bounds, threads and
// the study folder; and the JSON of what they produce (evaluations, design points,
// search stages), which `tbm report` reads back.

#include <boost/program_options.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "model_inputs.hpp"
#include "tbmdem/design/design_search.hpp"
#include "tbmdem/design/evaluation_batch.hpp"
#include "tbmdem/design/objective.hpp"
#include "tbmdem/models/dem_material.hpp"
#include "tbmdem/models/machine.hpp"

namespace tbmdem::app {

/// The shipped calibrated material; until it exists, granite-initial (with a notice).
inline constexpr const char* kDefaultDesignMaterial = "granite-coarse";
inline constexpr const char* kFallbackDesignMaterial = "granite-initial";

struct DesignFlags {
  RockFlags rock;
  CutterFlags cutter;
  CsmFlags csm;
  std::string machine = kDefaultMachine;
  std::string material = kDefaultDesignMaterial;
  std::string fidelity;  ///< default set by the command
  std::string preset = "coarse";
  double radius_mm = 0.0, speed_m_s = 0.0, steady_mm = 0.0, side_mm = 0.0, below_mm = 0.0;
  std::string block = "auto";
  bool no_sleep = false;
  std::uint64_t seed = 1;
  int threads = 0;  ///< 0: TBB's default concurrency
  std::string out;
  double spacing_min_mm = 30.0, spacing_max_mm = 200.0, penetration_min_mm = 4.0, penetration_max_mm = 12.0;
};

/// --rock, --cutter, --machine, --material, --fidelity, --preset, the CSM options,
/// the DEM scene options, --threads and --out. `fidelity_help` documents --fidelity.
void add_design_options(boost::program_options::options_description& options, DesignFlags& flags,
                        const std::string& default_fidelity, const std::string& fidelity_help);
/// --spacing-min-mm ... --penetration-max-mm.
void add_bounds_options(boost::program_options::options_description& options, DesignFlags& flags);

struct DesignSetup {
  Loaded<models::Rock> rock;
  Loaded<models::DiscCutter> cutter;
  Loaded<models::Machine> machine;
  std::filesystem::path material_file;  ///< empty when no DEM is run
  design::DesignInputs inputs;
  design::Fidelity fidelity;
  design::DesignBounds bounds;
  int threads = 1;
  std::filesystem::path out;  ///< the study folder (may be empty)
};

/// Loads and validates everything (InputError names the flag). The material is
/// loaded when `needs_material` (a DEM fidelity somewhere in the command).
DesignSetup load_design_setup(const boost::program_options::variables_map& vm, const DesignFlags& flags,
                              bool needs_material, const char* command);

/// The study's cache folder, <out>/cache.
std::filesystem::path cache_directory(const std::filesystem::path& out);

/// A runner on the setup's threads that prints one line per finished DEM cut on stderr.
design::CaseRunner progress_runner(int threads, const char* command);

nlohmann::ordered_json inputs_json(const DesignSetup& setup);
nlohmann::ordered_json evaluation_json(const design::Evaluation& e);
/// An evaluation, its sizing and limits.
nlohmann::ordered_json point_json(const design::DesignPoint& d, const models::Machine& machine);
/// DEM − CFM in percent for F_N, F_R, F_S-free: normal, rolling, specific_energy.
nlohmann::ordered_json difference_json(const design::Evaluation& dem, const design::Evaluation& cfm);
/// A stage: algorithm, evaluations, best point; `with_points` lists every point.
nlohmann::ordered_json stage_json(const design::StageReport& stage, const models::Machine& machine, bool with_points);

}  // namespace tbmdem::app

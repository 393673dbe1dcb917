#pragma once
// The steps of a design study as the commands run them: the sweep (sweep.json,
// sweep.csv) and the search with the sizing at its optimum (optimum.json), both in
// the study folder beside the evaluation cache. `tbm report` reads these files.

#include <nlohmann/json.hpp>
#include <optional>

#include "design_inputs.hpp"
#include "tbmdem/design/sweep.hpp"

namespace tbmdem::app {

inline constexpr const char* kSweepFile = "sweep.json";
inline constexpr const char* kSweepTable = "sweep.csv";
inline constexpr const char* kOptimumFile = "optimum.json";

/// The sweep at the setup's fidelity (CFM always; DEM beside it when the fidelity is
/// DEM). Writes sweep.json and sweep.csv into the study folder when there is one.
nlohmann::ordered_json run_sweep_study(const DesignSetup& setup, const design::SweepGrid& grid, const char* command);

struct OptimizeSettings {
  design::DesignGoal goal = design::DesignGoal::MinimumSpecificEnergy;
  std::optional<design::Fidelity> local;              ///< the local stage's fidelity (none: the global stage alone)
  int local_evaluations = 6;                          ///< COBYLA calls of the local stage (0: the stencil only)
  bool stencil = true;                                ///< evaluate x0 ± one step in one batch first
  double spacing_step = 0.0, penetration_step = 0.0;  ///< m; 0: one step of the paper's grid (S 20 mm, p 2 mm)
  design::GlobalSearchOptions global{};
};

/// Global search on the CFM, the local stage when asked, the sizing at the optimum,
/// DEM against CFM at every DEM point. Writes optimum.json when there is a folder.
nlohmann::ordered_json run_optimize_study(const DesignSetup& setup, const OptimizeSettings& settings,
                                          const char* command);

/// Prints the optimum and its sizing as a table.
void print_optimum(std::ostream& out, const nlohmann::ordered_json& optimum, const char* command);

}  // namespace tbmdem::app

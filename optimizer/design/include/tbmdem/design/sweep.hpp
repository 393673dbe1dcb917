#pragma once
// A sweep over a grid of spacings and penetrations (paper §4.1–4.3, Figs. 17–27):
// the CFM at every point and, when a DEM objective is given, the DEM cut beside it.

#include <optional>
#include <vector>

#include "tbmdem/design/evaluation_batch.hpp"
#include "tbmdem/design/objective.hpp"

namespace tbmdem::design {

struct SweepGrid {
  std::vector<double> spacings;      ///< S, m, increasing
  std::vector<double> penetrations;  ///< p, m, increasing

  /// The paper's study: 10 spacings from 30 to 200 mm (the paper names the range
  /// and the count, not the values; these are denser where SE changes fastest:
  /// 30, 40, 50, 60, 80, 100, 120, 150, 175, 200) × p = 4, 6, 8, 10, 12 mm.
  static SweepGrid paper();
  /// `count` values evenly from `min` to `max` (count 1: min alone).
  static std::vector<double> even(double min, double max, int count, const std::string& label);
  /// InputError unless both lists are non-empty, increasing and in the models' range.
  void validate(const models::DiscCutter& cutter) const;
  std::vector<DesignCase> cases() const;  ///< penetration-major: all S at the first p, ...
};

struct SweepPoint {
  DesignCase at;
  Evaluation cfm;
  std::optional<Evaluation> dem;
};

/// The CFM (`cfm` objective) at every grid point and, when `dem` is given, the DEM
/// evaluations as one batch through the cache and the runner.
std::vector<SweepPoint> run_sweep(const Objective& cfm, const Objective* dem, const SweepGrid& grid,
                                  const EvaluationCache* cache, const CaseRunner& runner);

}  // namespace tbmdem::design

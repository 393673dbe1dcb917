#pragma once
// calibrate(): Ceres least squares on the relative residuals of UCS, BTS, E and ν
// (calibration_targets.hpp) over log micro-parameters with bounds
// (micro_parameters.hpp), evaluated by the virtual laboratory on one packing seed
// (lab_objective.hpp). Then the held-out check: the calibrated material on other
// seeds, mean and spread of each property.
//
// Steps:
//  1. Dimensional-analysis start: measure the start material once; scale E_c by
//     E_target/E and σ_b (with τ_b) by the weighted compromise of UCS_target/UCS and
//     BTS_target/BTS — exact by the scalings E ∝ E_c, strengths ∝ σ_b.
//  2. Levenberg–Marquardt (Ceres; the bounds are kept by clamping the material). The Jacobian's shape columns
//     (ξ, τ_b/σ_b, tan φ_b, ...) are forward differences whose perturbed simulations
//     run in parallel; the scale columns (E_c, σ_b) come from the scalings
//     ("dimensional", default) or from differences too ("differences").
//  3. Stop when every property is within tolerance, or on Ceres' own criteria.
//  4. Optionally, correct the pure scales E_c and σ_b with the mean over the
//     calibration seed and a few more seeds (one packing's BTS is off the mean of
//     many by ~10 % at 10 spheres across; the scales fix that exactly by the same
//     scalings, ν and the ratios are kept as fitted).

#include <tbb/task_arena.h>

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "tbmdem/calibration/calibration_targets.hpp"
#include "tbmdem/calibration/micro_parameters.hpp"
#include "tbmdem/distributed/rank_group.hpp"
#include "tbmdem/scenes/lab_properties.hpp"

namespace tbmdem::calibration {

enum class ScaleJacobian { Dimensional, Differences };

struct CalibrationOptions {
  dem::LabPropertiesOptions lab;  ///< specimen size, strain rate, calibration seed
  int max_iterations = 12;        ///< Ceres iterations (each: 1 trial point + 1 Jacobian); 0: no Ceres
  double difference_step = 0.05;  ///< forward-difference step in ln(unknown) (5 %)
  ScaleJacobian scale_jacobian = ScaleJacobian::Dimensional;
  bool dimensional_start = true;  ///< step 1 above
  /// Step 4 (may be empty): seeds whose mean with the calibration seed corrects E_c and σ_b.
  std::vector<std::uint64_t> scale_seeds;
  std::vector<std::uint64_t> held_out_seeds;  ///< checked after the fit (may be empty; not scale seeds)
  double function_tolerance = 1e-3;           ///< Ceres: relative cost decrease that ends the fit
  double parameter_tolerance = 1e-3;          ///< Ceres: relative step in ln(unknown) that ends the fit

  void validate() const;
};

/// One line of progress per Ceres iteration.
struct CalibrationProgress {
  int iteration = 0;
  double cost = 0.0;        ///< ½·Σ r_i²
  dem::LabProperties best;  ///< properties at the best point so far
  std::array<double, kPropertyCount> relative_errors{};
  std::size_t simulations = 0;
};

struct HeldOutStatistics {
  std::vector<std::uint64_t> seeds;
  std::vector<dem::LabProperties> per_seed;
  std::array<double, kPropertyCount> mean{}, spread{};  ///< key units; spread = sample standard deviation
  std::array<double, kPropertyCount> min{}, max{};
  std::array<double, kPropertyCount> relative_error{};  ///< mean/target − 1
};

struct ScaleCorrection {
  std::vector<std::uint64_t> seeds;      ///< besides the calibration seed
  dem::LabProperties mean_before;        ///< mean over the calibration seed and `seeds`, before the correction
  double bond_modulus_factor = 1.0;      ///< E_c multiplied by this
  double tensile_strength_factor = 1.0;  ///< σ_b and τ_b multiplied by this
};

struct CalibrationResult {
  models::DemMaterial material;        ///< the calibrated micro-parameters
  dem::LabProperties start, achieved;  ///< at the start material and the fit's end (calibration seed, before step 4)
  std::array<double, kPropertyCount> relative_error{};  ///< achieved/target − 1
  bool within_tolerance = false;
  std::string ceres_full_report, ceres_brief_report;
  std::string termination;  ///< why Ceres stopped
  int iterations = 0;
  std::size_t simulations = 0, cache_hits = 0;
  double wall_seconds = 0.0;         ///< fit only (the held-out check is in held_out_wall_seconds)
  ScaleCorrection scale_correction;  ///< step 4 (factors 1 when not asked for)
  HeldOutStatistics held_out;
  double held_out_wall_seconds = 0.0;
};

/// Statistics of several seeds' properties against the targets.
HeldOutStatistics held_out_statistics(const CalibrationTargets& targets, std::vector<std::uint64_t> seeds,
                                      std::vector<dem::LabProperties> per_seed);

/// The fit. `parameters.base()` is the start; `arena` sets the thread count;
/// `ranks` (if several) spreads every batch of lab runs over MPI ranks.
/// `progress` (may be empty) is called once per iteration.
CalibrationResult calibrate(const MicroParameters& parameters, const CalibrationTargets& targets,
                            const CalibrationOptions& options, tbb::task_arena& arena,
                            const std::function<void(const CalibrationProgress&)>& progress = {},
                            const distributed::RankGroup* ranks = nullptr);

}  // namespace tbmdem::calibration

#pragma once
// The design search over (S, p) with NLopt (paper §2, §4): minimize the specific
// energy SE (eq. 1), or maximize the penetration rate PR = p·n/(2π), subject to the
// cutter's rated load and the machine's thrust, torque and power (and the speed
// limits behind n), each as a nonlinear constraint g = demand/capacity − 1 <= 0 of
// the sizing at (S, p) (models/tbm_sizing.hpp, eqs. 2–6).
//
// Two stages, both derivative-free (a DEM objective is noisy and has no gradient):
// - global, on the cheap model (CFM): GN_ORIG_DIRECT over the bounds — deterministic
//   (no seed, the same answer every run) and the one DIRECT variant of NLopt that
//   takes nonlinear inequality constraints itself (it treats infeasible points as
//   hidden constraints, so no penalty or AUGLAG wrapper is needed); then LN_COBYLA
//   from DIRECT's best point to settle the optimum on the active constraint, where
//   DIRECT's box division converges slowly. The CFM's SE falls monotonically with S
//   and p, so its constrained optimum lies on a constraint or a bound.
// - local, on DEM: LN_COBYLA (constraints directly, bounds respected) from the
//   global optimum with initial steps of one grid step, a few evaluations, each
//   through the cache and the batch layer. Its first steps (x0, x0 + ΔS, x0 + Δp)
//   are a stencil that can be evaluated beforehand in one parallel batch.
// Only feasible points are ever returned as an optimum.

#include <optional>
#include <string>
#include <vector>

#include "tbmdem/design/evaluation_batch.hpp"
#include "tbmdem/design/objective.hpp"
#include "tbmdem/models/machine.hpp"
#include "tbmdem/models/tbm_sizing.hpp"

namespace tbmdem::design {

/// Resolution of the design variables, m: the local stage evaluates (S, p) rounded
/// to 1 µm, far below what a cut or a cutterhead can resolve, so that points that differ
/// by round-off (COBYLA steps in mm, the stencil in m) are one point and one cut.
inline constexpr double kDesignResolution = 1e-6;
/// (S, p) rounded to kDesignResolution.
DesignCase snap_to_resolution(const DesignCase& c);

/// The search box, m (the paper's study: S 30…200 mm, p 4…12 mm).
struct DesignBounds {
  double spacing_min = 0.030, spacing_max = 0.200;
  double penetration_min = 0.004, penetration_max = 0.012;
  /// InputError unless min < max and both ends are in the models' range for `cutter`.
  void validate(const models::DiscCutter& cutter) const;
};

enum class DesignGoal { MinimumSpecificEnergy, MaximumPenetrationRate };
/// "min-se" or "max-pr".
std::string design_goal_key(DesignGoal goal);
DesignGoal parse_design_goal(const std::string& text, const std::string& label = "--goal");

struct DesignProblem {
  models::Machine machine;
  models::DiscCutter cutter;
  models::LayoutOptions layout{};
  DesignBounds bounds{};
  DesignGoal goal = DesignGoal::MinimumSpecificEnergy;
};

/// An evaluation with the machine sized on its forces.
struct DesignPoint {
  Evaluation evaluation;
  models::TbmSizing sizing;
  double objective = 0.0;         ///< SE, J/m³, or −PR, m/s (smaller is better)
  double worst_constraint = 0.0;  ///< max over the limits of demand/capacity − 1
  /// Why the machine could not be sized on these forces (a DEM cut's mean F_R <= 0,
  /// say); such a point counts as violating every limit by 100 %. Empty otherwise.
  std::string invalid;
  /// Every limit met, as the sizing itself judges it (LimitCheck::satisfied).
  bool feasible() const { return invalid.empty() && sizing.feasible; }
};

/// The sizing of `problem`'s machine on `e`'s forces, its objective and constraints.
DesignPoint assess(const DesignProblem& problem, const Evaluation& e);

struct StageReport {
  std::string algorithm;               ///< e.g. "GN_ORIG_DIRECT + LN_COBYLA"
  std::string fidelity;                ///< Fidelity::key()
  int evaluations = 0;                 ///< objective calls of the optimizer
  std::size_t simulations = 0;         ///< DEM cuts actually run (the rest came from the cache)
  std::string stop_reason;             ///< NLopt's result
  std::optional<DesignPoint> best;     ///< best feasible point evaluated; empty when none was feasible
  std::vector<DesignPoint> evaluated;  ///< every distinct point, in order
};

struct GlobalSearchOptions {
  int direct_evaluations = 1500;    ///< GN_ORIG_DIRECT budget
  int polish_evaluations = 400;     ///< LN_COBYLA budget
  double polish_tolerance = 1e-10;  ///< relative x tolerance of the polish
};

/// The global stage on `cheap` (normally CFM). Throws InputError with a sentence
/// naming the least violated limit when no point in the bounds is feasible.
StageReport global_search(const DesignProblem& problem, const Objective& cheap,
                          const GlobalSearchOptions& options = {});

struct LocalSearchOptions {
  DesignCase start;
  double spacing_step = 0.0;      ///< COBYLA's initial step in S, m
  double penetration_step = 0.0;  ///< in p, m
  int max_evaluations = 6;        ///< COBYLA calls (0: the stencil only)
  bool prefetch_stencil = true;   ///< first evaluate x0 and x0 ± steps (within bounds) in one batch
};

/// The stencil of a local stage: x0, x0 ± ΔS, x0 ± Δp, clamped into the bounds, distinct.
std::vector<DesignCase> local_stencil(const DesignBounds& bounds, const LocalSearchOptions& options);

/// The local stage on `objective` (normally DEM). No feasible point: `best` is empty.
StageReport local_search(const DesignProblem& problem, const Objective& objective, const EvaluationCache* cache,
                         const CaseRunner& runner, const LocalSearchOptions& options);

}  // namespace tbmdem::design

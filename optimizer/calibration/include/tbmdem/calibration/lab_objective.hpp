#pragma once
// The calibration's objective: micro-parameters (log values) -> the four lab
// properties on one packing seed. Every point uses the same seed (common random
// numbers), so the objective is a deterministic function; results are cached in
// memory (keyed by the exact bits of the point), so a point Ceres revisits is not
// simulated again. Several points are simulated side by side in the caller's
// tbb::task_arena — the finite-difference perturbations of one Jacobian — and,
// under mpirun (a RankGroup of K > 1), spread over the ranks: rank r simulates the
// batch's points i ≡ r (mod K) and every rank gets every result, so Ceres runs the
// same iterations on every rank.

#include <tbb/task_arena.h>

#include <cstddef>
#include <functional>
#include <map>
#include <mutex>
#include <vector>

#include "tbmdem/calibration/micro_parameters.hpp"
#include "tbmdem/distributed/rank_group.hpp"
#include "tbmdem/scenes/lab_properties.hpp"

namespace tbmdem::calibration {

class LabObjective {
 public:
  /// `arena` runs every simulation (its thread count is the calibration's); it must
  /// outlive the objective.
  /// `ranks` (if given, and more than one) spreads each batch over MPI ranks.
  LabObjective(MicroParameters parameters, dem::LabPropertiesOptions lab, tbb::task_arena& arena,
               const distributed::RankGroup* ranks = nullptr);

  const MicroParameters& parameters() const { return parameters_; }
  const dem::LabPropertiesOptions& lab_options() const { return lab_; }

  /// The properties at each point; the points not in the cache run in parallel.
  std::vector<dem::LabProperties> evaluate(const std::vector<std::vector<double>>& points);
  dem::LabProperties evaluate(const std::vector<double>& point) {
    return evaluate(std::vector<std::vector<double>>{point}).front();
  }

  /// Simulated points (each one UCS + one Brazilian test) and cache hits so far.
  std::size_t simulations() const { return simulations_; }
  std::size_t cache_hits() const { return cache_hits_; }
  /// Sum of the simulations' own wall times, s (more than the elapsed time when they overlap).
  double simulation_seconds() const { return simulation_seconds_; }

 private:
  MicroParameters parameters_;
  dem::LabPropertiesOptions lab_;
  tbb::task_arena& arena_;
  const distributed::RankGroup* ranks_;
  std::map<std::vector<double>, dem::LabProperties> cache_;
  std::mutex mutex_;
  std::size_t simulations_ = 0, cache_hits_ = 0;
  double simulation_seconds_ = 0.0;
};

/// The properties of one material on several packing seeds, side by side in `arena`
/// (the held-out check).
std::vector<dem::LabProperties> measure_on_seeds(const models::DemMaterial& material,
                                                 const dem::LabPropertiesOptions& lab,
                                                 const std::vector<std::uint64_t>& seeds, tbb::task_arena& arena,
                                                 const distributed::RankGroup* ranks = nullptr);

/// Runs `simulate(k)` for k in [0, n): side by side in `arena`, or over `ranks`
/// when there are several (each rank runs its share side by side in its arena).
std::vector<dem::LabProperties> run_lab_batch(std::size_t n,
                                              const std::function<dem::LabProperties(std::size_t)>& simulate,
                                              tbb::task_arena& arena, const distributed::RankGroup* ranks);

}  // namespace tbmdem::calibration

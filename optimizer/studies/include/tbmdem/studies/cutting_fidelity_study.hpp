#pragma once
// The fidelity study of the linear cutting test (DESIGN.md "Fidelity"): one
// cut repeated while one knob at a time moves away from a reference — sphere radius
// (each resolution with its own material when one is calibrated), Δt safety factor,
// cutter speed, local damping, block margins, sleeping, steady length — plus packing
// seeds at the reference for the scatter. Results: mean F_N, F_R and SE (eq. 1) of
// the relieved pass (the unrelieved one with second_pass off).

#include <tbb/task_arena.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "tbmdem/scenes/linear_cutting.hpp"
#include "tbmdem/studies/fidelity_table.hpp"

namespace tbmdem::dem {

/// The material a resolution uses, and what the study should say about it.
struct ResolutionMaterial {
  LabMaterial material;  ///< its radii set to the resolution
  std::string name;
  std::string note;  ///< e.g. "no calibrated material at 4 mm: granite-initial re-sized"
};
using MaterialForRadius = std::function<ResolutionMaterial(double radius)>;

struct CuttingFidelityOptions {
  LinearCuttingOptions reference{};    ///< the reference cut (its seed is the reference seed)
  double reference_radius = 4e-3;      ///< mean sphere radius of the reference, m
  std::vector<double> radii;           ///< other resolutions, m
  std::vector<double> safety_factors;  ///< Δt/Δt_crit
  std::vector<double> speeds;          ///< m/s
  std::vector<double> dampings;        ///< Cundall α (the reference: the material's, or reference.local_damping)
  std::vector<double> margin_factors;  ///< the reference's side and below margins (effective_margins) × this
  bool vary_sleeping = true;           ///< one run with sleeping toggled
  std::vector<double> steady_lengths;  ///< m
  std::size_t seeds = 3;               ///< packings at the reference, the reference's included (≥ 3 for a scatter)
  /// Where each run's cut checkpoints (run-K.checkpoint, K the run's index; deleted when
  /// the cut is done); empty: no checkpoints. With resume_checkpoints a run whose file
  /// exists continues from it, to the bits of an uninterrupted run.
  std::filesystem::path checkpoint_dir;
  double checkpoint_every_seconds = 300.0;
  bool resume_checkpoints = false;
  void validate(const models::DiscCutter& cutter) const;
  /// The study's runs: the seeds (the reference's included), then one per setting.
  std::size_t run_count() const {
    return seeds + radii.size() + safety_factors.size() + speeds.size() + dampings.size() + margin_factors.size() +
           (vary_sleeping ? 1 : 0) + steady_lengths.size();
  }
};

/// Metrics of the table: F_N (kN), F_R (kN), SE (kWh/m³).
FidelityTable make_cutting_fidelity_table();

/// Runs every setting (reference first, then the seeds, then knob by knob) and
/// returns the finished table. `done(run, index, total)` is called after each run
/// (after all of them, in order, when `map` runs them elsewhere).
FidelityTable run_cutting_fidelity_study(
    const MaterialForRadius& material_for, const models::DiscCutter& cutter, const CuttingFidelityOptions& options,
    tbb::task_arena* arena = nullptr,
    const std::function<void(const FidelityRun&, std::size_t, std::size_t)>& done = {},
    const FidelityRunMapper& map = {});

}  // namespace tbmdem::dem

#pragma once
// The fidelity study of the virtual laboratory: UCS, BTS, E and ν of one
// material against the specimens' resolution (particles across the diameter) and the
// platens' strain rate, one knob at a time from a reference, plus packing seeds at the
// reference for the scatter.

#include <tbb/task_arena.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "tbmdem/scenes/platen_loading.hpp"
#include "tbmdem/studies/fidelity_table.hpp"

namespace tbmdem::dem {

struct LabFidelityOptions {
  double particles_across = 10.0;    ///< reference resolution: specimen diameter in particle diameters
  double strain_rate = 0.5;          ///< reference strain rate, 1/s
  std::uint64_t seed = 1;            ///< reference packing seed
  std::vector<double> resolutions;   ///< other particles-across values
  std::vector<double> strain_rates;  ///< other strain rates, 1/s
  std::size_t seeds = 3;             ///< packings at the reference, the reference's included
  void validate() const;
  /// The study's runs: the seeds (the reference's included), then one per setting.
  std::size_t run_count() const { return seeds + resolutions.size() + strain_rates.size(); }
};

/// Metrics of the table: UCS (MPa), BTS (MPa), E (GPa), ν.
FidelityTable make_lab_fidelity_table();

/// Runs the reference, the seeds and each setting; returns the finished table.
FidelityTable run_lab_fidelity_study(const LabMaterial& material, const LabFidelityOptions& options,
                                     tbb::task_arena* arena = nullptr,
                                     const std::function<void(const FidelityRun&, std::size_t, std::size_t)>& done = {},
                                     const FidelityRunMapper& map = {});

}  // namespace tbmdem::dem

#pragma once
// Virtual UCS test (ISRM): a bonded cylinder, height/diameter 2, cored from a slab,
// between rigid platens closing at a constant strain rate. Axial stress = platen
// load / π(R − r̄/2)² (the cut mantle's half-bonded shell bears like half a radius less);
// axial and lateral strain from gauges on the middle half of the specimen (as ISRM
// strain gauges, clear of the platens' end effects).
// E is the tangent modulus at 50 % of the peak, ν the ratio of lateral to axial
// strain there (both fitted over 40–60 % of the peak, before it); UCS is the peak.

#include <tbb/task_arena.h>

#include <cstdint>
#include <vector>

#include "tbmdem/scenes/platen_loading.hpp"

namespace tbmdem::dem {

struct UniaxialTestOptions {
  SpecimenShape shape{10.0, 2.0};  ///< diameter in particle diameters, height/diameter 2 (ISRM)
  PlatenLoadingOptions loading{};
  std::uint64_t seed = 1;  ///< packing seed
  void validate() const;
};

struct StressStrainPoint {
  double axial_strain;    ///< mid-height gauge (1/4 to 3/4 of H), compression positive
  double lateral_strain;  ///< mantle of the middle half, expansion positive
  double axial_stress;    ///< platen load / load-bearing section, Pa, compression positive
  double platen_strain;   ///< platen closure / initial height
  std::size_t broken_tension, broken_shear;
};

struct UniaxialTestResult {
  double ucs = 0.0;             ///< peak axial stress, Pa
  double youngs_modulus = 0.0;  ///< tangent at 50 % of peak, Pa
  double poisson_ratio = 0.0;   ///< lateral/axial strain at 50 % of peak
  double peak_strain = 0.0;
  std::vector<StressStrainPoint> curve;
  std::vector<BrokenBond> broken_bonds;
  std::size_t broken_tension = 0, broken_shear = 0;
  /// The law's own damage counts (a flat joint's elements) at the peak and at the end.
  std::vector<DamageCount> damage_at_peak, damage_at_end;
  std::size_t particles = 0, bonds = 0, steps = 0;
  double diameter = 0.0, height = 0.0;  ///< m
  double porosity = 0.0;                ///< of the packed specimen
  double time_step = 0.0;               ///< s
  double wall_seconds = 0.0;            ///< packing included
};

UniaxialTestResult run_uniaxial_compression_test(const LabMaterial& material, const UniaxialTestOptions& options,
                                                 tbb::task_arena* arena = nullptr);

/// Least-squares slope of y against x over points whose stress lies in
/// [lo, hi]·peak before the peak (used for E and ν). Throws SimulationError when
/// fewer than 3 points fall there (the curve is too coarse: sample more often).
double slope_in_stress_window(const std::vector<StressStrainPoint>& curve, std::size_t peak_index, double lo, double hi,
                              bool lateral);

}  // namespace tbmdem::dem

#pragma once
// Virtual Brazilian test: a bonded disc (thickness/diameter 0.5) between flat
// platens loading it along a diameter. BTS = 2·F_max/(π·D·t). The first bonds to
// break show where the crack starts: a valid test starts it near the centre, not
// at the platens.

#include <tbb/task_arena.h>

#include <cstdint>
#include <vector>

#include "tbmdem/scenes/platen_loading.hpp"

namespace tbmdem::dem {

/// ISRM curved jaws, with some friction so that a cored (rough) rim stays centred.
inline PlatenLoadingOptions curved_jaws() {
  PlatenLoadingOptions o;
  o.shape = PlatenShape::CurvedJaw;
  o.platen_friction = 0.3;
  // The disc has split once its load falls 20 % below the peak: the test ends there. Split
  // halves that still hold (flat joints carry compression and friction across their
  // broken elements) load up again between the jaws as two small compression specimens,
  // past the splitting load; a laboratory stops at the split (ISRM: the load at failure).
  o.stop_fraction = 0.8;
  return o;
}

struct BrazilianTestOptions {
  SpecimenShape shape{10.0, 0.5};  ///< diameter in particle diameters, thickness/diameter 0.5
  /// Loading frame; the default is ISRM's curved jaws (radius 1.5 × the disc's).
  PlatenLoadingOptions loading = curved_jaws();
  std::uint64_t seed = 1;
  /// How many of the first broken bonds locate the crack's start.
  std::size_t first_cracks = 10;
  void validate() const;
};

struct LoadDisplacementPoint {
  double time;           ///< s
  double strain;         ///< platen closure / diameter
  double load;           ///< N
  double gauge_reading;  ///< fitted ∂u_x/∂x of the central gauge spheres (see brazilian_youngs_modulus)
  std::size_t broken_tension, broken_shear;
};

struct BrazilianTestResult {
  double bts = 0.0;        ///< Pa
  double peak_load = 0.0;  ///< N
  std::vector<LoadDisplacementPoint> curve;
  std::vector<BrokenBond> broken_bonds;
  std::size_t broken_tension = 0, broken_shear = 0;
  /// The law's own damage counts (a flat joint's elements) at the peak and at the end.
  std::vector<DamageCount> damage_at_peak, damage_at_end;
  /// Mean distance of the first cracks from the disc's centre along the loaded
  /// diameter, as a fraction of the radius (0 centre, 1 at a jaw).
  double first_crack_offset = 0.0;
  /// The very first bond to break lies in the central zone (within R/2 of the
  /// centre along the loaded diameter): the splitting crack started there, not at a jaw.
  bool crack_starts_in_centre = false;
  /// Bonds broken near the jaws (beyond R/2) before the first central one.
  std::size_t jaw_breaks_before_centre = 0;
  /// Load at the first central break as a fraction of the peak (1 if none before it).
  double centre_crack_load_fraction = 1.0;
  /// A valid test in ISRM's sense: the splitting crack opens in the central zone
  /// before the peak, and what broke at the jaws before it is local crushing (at
  /// most 1 % of the bonds).
  bool splits_from_centre = false;
  /// dF/d(gauge reading) over 40–60 % of the peak load (before it), N; with ν and
  /// the gauge's closed-form readings it gives E (brazilian_youngs_modulus).
  double diametral_stiffness = 0.0;
  double gauge_integral_x = 0.0, gauge_integral_z = 0.0;  ///< closed-form gauge readings per unit P/E, 1/m²
  std::size_t gauge_spheres = 0;
  std::size_t particles = 0, bonds = 0, steps = 0;
  double diameter = 0.0, thickness = 0.0, porosity = 0.0, time_step = 0.0, wall_seconds = 0.0;
};

/// Young's modulus from the Brazilian set-up: the horizontal displacements of the
/// spheres within R/2 of the centre are fitted to the closed-form plane-stress field
/// (DiametralCompression), u_x = (P/E)(Ix − ν Iz), so E = (h_x − ν h_z)·dP/dg.
/// Needs ν (from the UCS test).
double brazilian_youngs_modulus(const BrazilianTestResult& result, double poisson_ratio);

BrazilianTestResult run_brazilian_test(const LabMaterial& material, const BrazilianTestOptions& options,
                                       tbb::task_arena* arena = nullptr);

}  // namespace tbmdem::dem

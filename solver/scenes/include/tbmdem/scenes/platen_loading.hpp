#pragma once
// The loading frame shared by the laboratory tests: a bonded specimen between two
// rigid, flat platens normal to z that close at a constant strain rate, sampled
// every few steps, stopped once the load has fallen well past its peak.

#include <tbb/task_arena.h>

#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "tbmdem/engine/contact_law.hpp"
#include "tbmdem/engine/simulation.hpp"
#include "tbmdem/scenes/specimen.hpp"

namespace tbmdem::dem {

/// A DEM material: its law, how its spheres are made, and the local damping its
/// quasi-static tests use.
struct LabMaterial {
  ContactLawPtr law;
  SphereAssembly assembly;
  double local_damping = 0.7;  ///< Cundall α for quasi-static tests (PFC's usual 0.7), in [0, 1)
  void validate() const;
  /// Every micro-parameter: the law's rows (ContactLaw::identity), the assembly's
  /// (radius_mean_m, radius_spread, porosity, bond_range, density_kg_m3) and local_damping.
  RunIdentity identity() const;
};

/// The law of a rigid loading wall (platen, jaw, cell wall): frictional contact with μ =
/// `friction`, the bonds' E_c times `stiffness_multiple` and their k_t/k_n, the
/// material's contact damping.
ContactLawPtr make_platen_law(const LabMaterial& material, double friction, double stiffness_multiple = 1.0);

/// Flat platens (UCS) or ISRM curved jaws (Brazilian).
enum class PlatenShape { Flat, CurvedJaw };

struct PlatenLoadingOptions {
  PlatenShape shape = PlatenShape::Flat;
  double jaw_radius = 0.0;        ///< curved jaws: radius of curvature, m (ISRM: 1.5 × disc radius)
  double jaw_half_angle = 0.5;    ///< curved jaws: half the arc, rad
  int jaw_axis = 1;               ///< curved jaws: axis parallel to the disc's (0 x, 1 y)
  double strain_rate = 0.5;       ///< platen closing speed / initial gap, 1/s
  double stop_fraction = 0.5;     ///< stop once the load falls below this × peak after the peak
  double max_strain = 0.05;       ///< stop at this platen strain in any case
  std::size_t sample_every = 20;  ///< steps between samples
  double platen_friction = 0.0;   ///< μ between platens and spheres (0: lubricated ends)
  double platen_stiffness = 1.0;  ///< platen E_c as a multiple of the material's bond E_c
  double safety_factor = 0.5;     ///< Δt / Δt_crit
  void validate() const;
};

/// Up to two readings a test takes of its specimen with each sample.
using Gauges = std::array<double, 2>;

struct PlatenSample {
  double time = 0.0;    ///< s
  double strain = 0.0;  ///< platen closure / initial gap (compression positive)
  double load = 0.0;    ///< mean of the two platen forces, N (compression positive)
  Gauges gauges{};      ///< the test's own readings (e.g. axial and lateral strain)
  std::size_t broken_tension = 0;
  std::size_t broken_shear = 0;
};

struct PlatenLoadingResult {
  std::vector<PlatenSample> samples;
  std::vector<BrokenBond> broken_bonds;
  /// The law's own damage counts (a flat joint's elements) at the peak and at the end.
  std::vector<DamageCount> damage_at_peak, damage_at_end;
  std::size_t peak_index = 0;  ///< sample with the largest load
  std::size_t particles = 0, bonds = 0, steps = 0;
  double time_step = 0.0;
  double initial_gap = 0.0;  ///< m
  double wall_seconds = 0.0;
};

/// Loads `spheres` (bonded within the assembly's bond range) between platens along
/// z. `gauges(sim)` is read with each sample of the load. Runs in `arena` if given.
PlatenLoadingResult run_platen_loading(const std::vector<SphereSpec>& spheres, const LabMaterial& material,
                                       const PlatenLoadingOptions& options,
                                       const std::function<Gauges(const Simulation&)>& gauges,
                                       tbb::task_arena* arena = nullptr);

}  // namespace tbmdem::dem

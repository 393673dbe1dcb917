#pragma once
// Virtual triaxial test: the rock's strength under confinement, from which its
// Mohr–Coulomb friction angle and cohesion follow.
//
// A bonded square prism (height/side 2, cored from a slab) in a cell of six rigid,
// frictionless walls. The four lateral walls hold the confining stress σ3 with a
// servo (as PFC's and YADE's triaxial cells do): each step a wall moves at
//   v = α · A (σ_wall − σ3) / (k_n N_c Δt)
// away from the specimen (towards it when σ_wall < σ3), A its loaded face, N_c its
// contacts, k_n a sphere–wall contact's stiffness: a fraction α of the stress error
// is corrected per step. First all six walls bring the specimen to σ3 on every face
// (isotropic consolidation); then the platens close at a constant strain rate while
// the lateral walls keep σ3, until the deviator σ1 − σ3 has fallen well past its peak.
// σ1 = platen load / (current side × side), axial strain from the platens.
//
// Rigid lateral walls keep the faces plane where a membrane would let them bulge
// round a shear band; the lateral stress is held on average over each face.

#include <tbb/task_arena.h>

#include <cstdint>
#include <vector>

#include "tbmdem/scenes/platen_loading.hpp"

namespace tbmdem::dem {

struct TriaxialTestOptions {
  SpecimenShape shape{10.0, 2.0};         ///< side in particle diameters, height/side 2
  double confining_stress = 10e6;         ///< σ3, Pa (0: an unconfined prism, the walls only follow it)
  double strain_rate = 0.5;               ///< platen closing speed / height, 1/s
  double servo_gain = 0.3;                ///< α: fraction of a wall's stress error corrected per step, (0, 1)
  double consolidation_tolerance = 0.02;  ///< isotropic phase ends with every face within this × σ3 ...
  std::size_t consolidation_samples = 5;  ///< ... at this many samples in a row
  double stop_fraction = 0.7;             ///< stop once σ1 − σ3 falls below this × its peak, after the peak
  double max_strain = 0.03;               ///< stop at this axial strain in any case
  std::size_t sample_every = 20;          ///< steps between samples
  double safety_factor = 0.5;             ///< Δt / Δt_crit
  std::uint64_t seed = 1;                 ///< packing seed
  void validate() const;
};

struct TriaxialPoint {
  double axial_strain;       ///< platen closure / height at the end of consolidation, compression positive
  double volumetric_strain;  ///< −ΔV/V0 of the cell since consolidation, compression positive
  double axial_stress;       ///< σ1, Pa, compression positive
  double lateral_stress;     ///< mean of the four lateral walls, Pa
  std::size_t broken_tension, broken_shear;
};

struct TriaxialTestResult {
  double confining_stress = 0.0;        ///< σ3 asked for, Pa
  double peak_axial_stress = 0.0;       ///< σ1 at the peak of the deviator, Pa
  double lateral_stress_at_peak = 0.0;  ///< what the walls held there, Pa
  double peak_strain = 0.0;
  /// Tangent of σ1 against the axial strain over 40–60 % of the peak deviator: E for a
  /// linear elastic rock at constant σ3 (Δσ1 = E Δε1), Pa.
  double deviatoric_modulus = 0.0;
  std::vector<TriaxialPoint> curve;
  std::size_t broken_tension = 0, broken_shear = 0;
  std::size_t particles = 0, bonds = 0, steps = 0;
  std::size_t consolidation_steps = 0;
  double side = 0.0, height = 0.0;  ///< m, as packed
  double porosity = 0.0;
  double time_step = 0.0;     ///< s
  double wall_seconds = 0.0;  ///< packing included
};

TriaxialTestResult run_triaxial_test(const LabMaterial& material, const TriaxialTestOptions& options,
                                     tbb::task_arena* arena = nullptr);

/// Mohr–Coulomb envelope through two peaks: σ1 = UCS + N_φ σ3, N_φ = (1 + sin φ)/(1 − sin φ),
/// UCS = 2 c √N_φ.
struct MohrCoulombEnvelope {
  double friction_angle = 0.0;  ///< φ, rad
  double cohesion = 0.0;        ///< c, Pa
  double passive_ratio = 0.0;   ///< N_φ
};

/// The envelope through an unconfined peak `ucs` (Pa) and a confined one `sigma1` at
/// `sigma3` (Pa). Throws SimulationError when the two do not make one (σ3 ≤ 0, or a
/// confined peak that does not exceed UCS + σ3, i.e. φ ≤ 0).
MohrCoulombEnvelope mohr_coulomb_through(double ucs, double sigma1, double sigma3);

}  // namespace tbmdem::dem

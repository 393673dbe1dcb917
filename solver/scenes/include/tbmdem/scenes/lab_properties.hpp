#pragma once
// The four macroscopic properties a calibration fits — UCS, BTS, E, ν — measured on
// one packing seed with the virtual laboratory (uniaxial_compression.hpp,
// brazilian_disc.hpp), as one call.

#include <tbb/task_arena.h>

#include <cstdint>

#include "tbmdem/scenes/brazilian_disc.hpp"
#include "tbmdem/scenes/uniaxial_compression.hpp"

namespace tbmdem::dem {

struct LabProperties {
  double ucs = 0.0;             ///< Pa
  double bts = 0.0;             ///< Pa
  double youngs_modulus = 0.0;  ///< Pa
  double poisson_ratio = 0.0;
  double wall_seconds = 0.0;
  std::size_t ucs_particles = 0, brazilian_particles = 0;
  std::size_t steps = 0;  ///< both tests
};

struct LabPropertiesOptions {
  double particles_across = 10.0;  ///< specimen diameters in mean particle diameters
  double strain_rate = 0.5;        ///< 1/s
  std::uint64_t seed = 1;          ///< packing seed (common random numbers across evaluations)
};

/// Runs the UCS and the Brazilian test (in `arena` if given) and returns the four properties.
LabProperties measure_lab_properties(const LabMaterial& material, const LabPropertiesOptions& options,
                                     tbb::task_arena* arena = nullptr);

}  // namespace tbmdem::dem

#include "tbmdem/scenes/lab_properties.hpp"

namespace tbmdem::dem {

LabProperties measure_lab_properties(const LabMaterial& material, const LabPropertiesOptions& o,
                                     tbb::task_arena* arena) {
  UniaxialTestOptions u;
  u.shape.particles_across = o.particles_across;
  u.loading.strain_rate = o.strain_rate;
  u.seed = o.seed;
  BrazilianTestOptions b;
  b.shape.particles_across = o.particles_across;
  b.loading.strain_rate = o.strain_rate;
  b.seed = o.seed;
  const UniaxialTestResult ucs = run_uniaxial_compression_test(material, u, arena);
  const BrazilianTestResult bts = run_brazilian_test(material, b, arena);
  LabProperties p;
  p.ucs = ucs.ucs;
  p.bts = bts.bts;
  p.youngs_modulus = ucs.youngs_modulus;
  p.poisson_ratio = ucs.poisson_ratio;
  p.wall_seconds = ucs.wall_seconds + bts.wall_seconds;
  p.ucs_particles = ucs.particles;
  p.brazilian_particles = bts.particles;
  p.steps = ucs.steps + bts.steps;
  return p;
}

}  // namespace tbmdem::dem

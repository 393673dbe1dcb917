#include "tbmdem/dem/specimen.hpp"

#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

void SphereAssembly::validate() const {
  radii.validate();
  require_in_range("porosity", porosity, 0.3, 0.9);
  require_in_range("bond range (multiple of r_i + r_j)", bond_range, 1.0, 1.5);
  require_positive("density (kg/m3)", density);
}

void SpecimenShape::validate() const {
  require_in_range("particles across the specimen", particles_across, kMinParticlesAcross, 200.0);
  require_in_range("specimen length/diameter", length_to_diameter, 0.2, 5.0);
}

Specimen make_cylinder_specimen(const SphereAssembly& assembly, const SpecimenShape& shape, std::uint64_t seed,
                                int axis) {
  assembly.validate();
  shape.validate();
  Specimen s;
  s.diameter = shape.particles_across * 2.0 * assembly.radii.mean;
  s.length = shape.length_to_diameter * s.diameter;
  s.axis = axis;
  const CylinderContainer cylinder(Eigen::Vector3d::Zero(), 0.5 * s.diameter, s.length, axis);
  PackingOptions options;
  options.radii = assembly.radii;
  options.porosity = assembly.porosity;
  options.seed = seed;
  s.packing = generate_packing(cylinder, options);
  return s;
}

}  // namespace tbmdem::dem

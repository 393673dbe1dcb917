#include "tbmdem/scenes/specimen.hpp"

#include <cmath>

#include "tbmdem/engine/pair_kinematics.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

namespace {
constexpr double kCoringMargin = 3.0;  // mean radii of slab beyond the core on every side
}

void SphereAssembly::validate() const {
  radii.validate();
  require_in_range("porosity", porosity, 0.3, 0.9);
  require_in_range("bond range (multiple of r_i + r_j)", bond_range, 1.0, 2.0);
  require_positive("density (kg/m3)", density);
}

void SpecimenShape::validate() const {
  require_in_range("particles across the specimen", particles_across, kMinParticlesAcross, 200.0);
  require_in_range("specimen length/diameter", length_to_diameter, 0.2, 5.0);
}

Specimen make_cylinder_specimen(const SphereAssembly& assembly, const SpecimenShape& shape, std::uint64_t seed,
                                int axis, SpecimenMaking making) {
  assembly.validate();
  shape.validate();
  require_in_range("specimen axis (0 = x, 1 = y, 2 = z)", axis, 0, 2);
  Specimen s;
  s.diameter = shape.particles_across * 2.0 * assembly.radii.mean;
  s.length = shape.length_to_diameter * s.diameter;
  s.axis = axis;
  PackingOptions options;
  options.radii = assembly.radii;
  options.porosity = assembly.porosity;
  options.seed = seed;
  const double radius = 0.5 * s.diameter;
  if (making == SpecimenMaking::Moulded) {
    s.packing = generate_packing(CylinderContainer(Eigen::Vector3d::Zero(), radius, s.length, axis), options);
    return s;
  }
  // Cored: a slab packed between walls normal to the axis (flat end
  // faces, as ground rock cores have) and wider than the specimen, from which the
  // cylinder is cut. A cylindrical container would leave a looser, softer layer of
  // spheres along the mantle, which the rock does not have.
  const double margin = kCoringMargin * assembly.radii.mean;
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(-radius - margin),
                  upper = Eigen::Vector3d::Constant(radius + margin);
  lower[axis] = 0.0;
  upper[axis] = s.length;
  const Packing slab = generate_packing(BoxContainer(lower, upper), options);
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  Packing& core = s.packing;
  double solid = 0.0;
  for (std::size_t k = 0; k < slab.size(); ++k) {
    const Eigen::Vector3d& c = slab.centres[k];
    // Centres inside: the spheres on the cut stick out as much as they are missing
    // inside, so the mean load-bearing section is the nominal πR².
    if (std::hypot(c[a], c[b]) > radius) continue;
    core.centres.push_back(c);
    core.radii.push_back(slab.radii[k]);
    solid += 4.0 / 3.0 * kPi * std::pow(slab.radii[k], 3);
  }
  core.container_volume = kPi * radius * radius * s.length;
  core.porosity = 1.0 - solid / core.container_volume;
  core.target_porosity = options.porosity;
  core.sweeps = slab.sweeps;
  core.seconds = slab.seconds;
  core.container = "cylinder of diameter " + format_number(s.diameter) + " m and length " + format_number(s.length) +
                   " m cored from a " + slab.container;
  return s;
}

Specimen make_prism_specimen(const SphereAssembly& assembly, const SpecimenShape& shape, std::uint64_t seed) {
  assembly.validate();
  shape.validate();
  Specimen s;
  s.diameter = shape.particles_across * 2.0 * assembly.radii.mean;
  s.length = shape.length_to_diameter * s.diameter;
  s.axis = 2;
  PackingOptions options;
  options.radii = assembly.radii;
  options.porosity = assembly.porosity;
  options.seed = seed;
  const double half = 0.5 * s.diameter;
  s.packing = generate_packing(BoxContainer(Eigen::Vector3d(-half, -half, 0.0), Eigen::Vector3d(half, half, s.length)),
                               options);
  return s;
}

}  // namespace tbmdem::dem

#pragma once
// Bonded rock specimens for the virtual laboratory: a cylinder for the UCS test
// (height/diameter 2, ISRM) and a disc for the Brazilian test (thickness/diameter
// 0.5), packed with the engine's generator at the cutting block's particle size
// distribution. Size is given in particle diameters across, so resolution is a choice.

#include <cstdint>
#include <vector>

#include "tbmdem/engine/particles.hpp"
#include "tbmdem/scenes/packing.hpp"

namespace tbmdem::dem {

/// How a material's spheres are made and bonded (the DEM side of a material file).
struct SphereAssembly {
  RadiusDistribution radii;  ///< mean radius and spread
  double porosity = 0.40;    ///< packing target
  double bond_range = 1.05;  ///< bond pairs closer than this × (r_i + r_j)
  double density = 2650.0;   ///< sphere density, kg/m³
  void validate() const;
};

/// Fewest particle diameters across a specimen that the laboratory accepts: below
/// this the specimen is a handful of spheres and its strength means nothing.
inline constexpr double kMinParticlesAcross = 6.0;

struct SpecimenShape {
  double particles_across = 10.0;   ///< specimen diameter / mean particle diameter
  double length_to_diameter = 2.0;  ///< height/diameter (UCS 2, Brazilian disc 0.5)
  void validate() const;
};

/// A packed cylinder with its axis along `axis` (0 x, 1 y, 2 z), base at the origin
/// plane of that axis, centred on it.
struct Specimen {
  Packing packing;
  double diameter = 0.0;  ///< m (a prism's side)
  double length = 0.0;    ///< along the axis, m
  int axis = 2;
};

/// How the specimen is made: cored from a wider slab packed between walls normal to
/// the axis (flat ends, a bulk-like mantle, as a drilled rock core), or moulded in a
/// cylindrical container (smooth mantle: loading jaws meet it on a clean arc).
enum class SpecimenMaking { Cored, Moulded };

Specimen make_cylinder_specimen(const SphereAssembly& assembly, const SpecimenShape& shape, std::uint64_t seed,
                                int axis = 2, SpecimenMaking making = SpecimenMaking::Cored);

/// A square prism along z, |x|, |y| ≤ side/2 and z in [0, length], packed in a box: six
/// flat faces, as the UCS cylinder's ends are, for the triaxial cell's flat walls (a cored
/// face's protruding spheres would be pushed a radius into the specimen and broken off).
/// `shape.particles_across` is the side in mean particle diameters.
Specimen make_prism_specimen(const SphereAssembly& assembly, const SpecimenShape& shape, std::uint64_t seed);

}  // namespace tbmdem::dem

#pragma once
// Dense random packings of polydisperse spheres in a container.
//
// Method (a force-biased growth, Mościński & Bargieł 1989, in a simple form):
// N follows from the target porosity and the radius distribution; centres start
// uniformly at random with radii scaled down to a dilute fraction; then Jacobi
// sweeps push every overlapping pair apart by half its overlap (and spheres back
// inside the container) and the radii grow whenever overlaps are small. When the
// radii reach full size (or the packing jams), the last overlaps are relaxed and
// every radius is scaled by the factor that removes the rest: no sphere overlaps
// another, so the packing has no locked-in stress. Deterministic for a seed, on
// any thread count.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tbmdem/engine/particles.hpp"
#include "tbmdem/scenes/container.hpp"

namespace tbmdem::dem {

/// Radii uniform in mean·[1 − spread, 1 + spread].
struct RadiusDistribution {
  double mean = 2.7e-3;          ///< m (the paper's 2.7 mm)
  double relative_spread = 0.1;  ///< ±10 %, in [0, 0.9]
  void validate() const;
};

/// A mean radius that varies through the container (a graded packing: fine spheres
/// where a scene needs detail, coarse ones elsewhere). Centres are drawn with a number
/// density ∝ 1/r(x)³, so the solid fraction is the same everywhere, and each sphere
/// takes r(x)·(1 ± spread) at the place it was drawn; the field should change slowly
/// (|∇r| well below 1) so that neighbours differ little in size.
struct RadiusField {
  std::function<double(const Eigen::Vector3d&)> mean_at;  ///< m, at a point of the container
  double smallest = 0.0;                                  ///< the least value of mean_at in the container, m
  double largest = 0.0;                                   ///< the greatest, m
  bool empty() const { return !mean_at; }
  void validate() const;
};

struct PackingOptions {
  RadiusDistribution radii;  ///< mean and spread; with a field, only the spread is used
  double porosity = 0.40;    ///< target 1 − V_spheres/V_container, in [0.3, 0.9]
  std::uint64_t seed = 1;
  double overlap_tolerance = 1e-3;  ///< relax until max overlap < this × mean radius, then scale it away
  std::size_t max_sweeps = 60000;   ///< Jacobi sweeps at most
  RadiusField field;                ///< set: a graded packing (radii.mean is then unused)
  void validate() const;
};

struct Packing {
  std::vector<Eigen::Vector3d> centres;  ///< m
  std::vector<double> radii;             ///< m
  double container_volume = 0.0;         ///< m³
  double porosity = 0.0;                 ///< achieved
  double target_porosity = 0.0;
  std::size_t sweeps = 0;
  double seconds = 0.0;
  std::string container;  ///< description
  std::size_t size() const { return centres.size(); }
};

/// Fills `container`; throws InputError for bad options (or a container smaller than a sphere).
Packing generate_packing(const Container& container, const PackingOptions& options);

/// Mean number of neighbours closer than range_factor·(r_i + r_j): the coordination
/// number the bonds will have with that bond range.
double coordination_number(const Packing& packing, double range_factor);

/// Spheres of the given density (kg/m³) at the packing's places, all free.
std::vector<SphereSpec> make_spheres(const Packing& packing, double density);

/// Text file, one sphere per line: "x y z r" in metres; '#' starts a comment.
/// Reading refuses malformed lines with the line number.
Packing read_packing(const std::string& path);
void write_packing(const Packing& packing, const std::string& path);

}  // namespace tbmdem::dem

#include "tbmdem/scenes/benchmark_scene.hpp"

#include <algorithm>
#include <cmath>

#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

ContactLawPtr benchmark_granite_law() {
  const ElasticBrittleBond bond{60e9, 0.3, 40e6, 80e6};
  const CoulombContact contact{60e9, 0.3, 0.879};
  return make_elastic_brittle_law(bond, contact, NormalViscousDamping{0.05});
}

void BenchmarkSceneOptions::validate() const {
  if (packing_file.empty()) {
    require_in_range("particles", double(particles), 100.0, 5e7);
    radii.validate();
    require_in_range("porosity", porosity, 0.3, 0.9);
  }
  require_in_range("bond range", bond_range, 1.0, 1.5);
  require_in_range("platen speed (m/s)", platen_speed, 0.0, 100.0);
  simulation.validate();
}

BenchmarkScene build_benchmark_scene(const BenchmarkSceneOptions& o) {
  o.validate();
  BenchmarkScene scene;
  if (o.packing_file.empty()) {
    // Block with the paper's 8:4:1 proportions holding about `particles` spheres.
    const double s = o.radii.relative_spread, r = o.radii.mean;
    const double mean_volume = 4.0 / 3.0 * kPi * r * r * r * (1.0 + s * s);  // E[r³] for uniform radii
    const double volume = double(o.particles) * mean_volume / (1.0 - o.porosity);
    const double unit = std::cbrt(volume / 32.0);
    const BoxContainer box(Eigen::Vector3d(0, 0, -unit), Eigen::Vector3d(8 * unit, 4 * unit, 0));
    PackingOptions po;
    po.radii = o.radii;
    po.porosity = o.porosity;
    po.seed = o.seed;
    scene.packing = generate_packing(box, po);
  } else {
    scene.packing = read_packing(o.packing_file);
  }
  const Packing& pk = scene.packing;
  std::vector<SphereSpec> spheres = make_spheres(pk, kGraniteDensity);

  // Top and bottom layers: within one mean radius of the highest and lowest centres.
  double z_lo = INFINITY, z_hi = -INFINITY, r_sum = 0.0;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  for (std::size_t k = 0; k < pk.size(); ++k) {
    z_lo = std::min(z_lo, pk.centres[k].z());
    z_hi = std::max(z_hi, pk.centres[k].z());
    r_sum += pk.radii[k];
    lo = lo.cwiseMin(pk.centres[k]);
    hi = hi.cwiseMax(pk.centres[k]);
  }
  const double r_mean = r_sum / double(pk.size());
  for (auto& sp : spheres) {
    if (sp.position.z() < z_lo + r_mean) {
      sp.motion = Motion::Fixed;
      ++scene.bottom_layer;
    } else if (sp.position.z() > z_hi - r_mean) {
      sp.motion = Motion::Prescribed;
      sp.velocity = Eigen::Vector3d(0, 0, -o.platen_speed);
      ++scene.top_layer;
    }
  }
  for (int k = 0; k < 3; ++k) scene.block_size[k] = hi[k] - lo[k] + 2.0 * r_mean;
  scene.simulation = std::make_unique<Simulation>(spheres, o.law ? o.law : benchmark_granite_law(), o.simulation);
  scene.bonds = scene.simulation->bond_pairs_within(o.bond_range);
  scene.coordination = 2.0 * double(scene.bonds) / double(pk.size());
  return scene;
}

}  // namespace tbmdem::dem

#include "tbmdem/dem/brazilian_test.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

namespace {
constexpr double kCentralOffset = 0.5;    // first cracks within half a radius of the centre: a valid test
constexpr double kJawRadiusFactor = 1.5;  // ISRM: jaw radius of curvature 1.5 × the disc radius
}

void BrazilianTestOptions::validate() const {
  shape.validate();
  loading.validate();
  require_in_range("first cracks", double(first_cracks), 1.0, 1e6);
}

BrazilianTestResult run_brazilian_test(const LabMaterial& material, const BrazilianTestOptions& o,
                                       tbb::task_arena* arena) {
  o.validate();
  material.validate();
  const auto t0 = std::chrono::steady_clock::now();
  Specimen disc;
  // The disc's axis is y; the platens load it along z.
  auto pack = [&] { disc = make_cylinder_specimen(material.assembly, o.shape, o.seed, 1); };
  if (arena) arena->execute(pack); else pack();
  const std::vector<SphereSpec> spheres = make_spheres(disc.packing, material.assembly.density);

  PlatenLoadingOptions loading = o.loading;
  if (loading.shape == PlatenShape::CurvedJaw && loading.jaw_radius == 0.0)
    loading.jaw_radius = kJawRadiusFactor * 0.5 * disc.diameter;
  loading.jaw_axis = 1;
  const PlatenLoadingResult run = run_platen_loading(spheres, material, loading, {}, arena);
  BrazilianTestResult r;
  r.diameter = disc.diameter;
  r.thickness = disc.length;
  for (const auto& s : run.samples) r.curve.push_back({s.strain, s.load, s.broken_tension, s.broken_shear});
  r.peak_load = run.samples.at(run.peak_index).load;
  r.bts = 2.0 * r.peak_load / (kPi * r.diameter * r.thickness);
  r.broken_bonds = run.broken_bonds;
  for (const auto& b : r.broken_bonds) (b.mode == BreakMode::Tension ? r.broken_tension : r.broken_shear) += 1;
  // Where the crack starts: the disc's centre is at (0, ·, 0) in x–z.
  const std::size_t k = std::min(o.first_cracks, r.broken_bonds.size());
  double offset = 0.0;
  for (std::size_t q = 0; q < k; ++q) offset += std::abs(r.broken_bonds[q].position.z()) / (0.5 * r.diameter);
  r.first_crack_offset = k ? offset / double(k) : 1.0;
  r.crack_starts_in_centre = k > 0 && r.first_crack_offset < kCentralOffset;
  r.particles = run.particles;
  r.bonds = run.bonds;
  r.steps = run.steps;
  r.porosity = disc.packing.porosity;
  r.time_step = run.time_step;
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace tbmdem::dem

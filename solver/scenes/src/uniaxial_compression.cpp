#include "tbmdem/scenes/uniaxial_compression.hpp"

#include <chrono>
#include <cmath>

#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

namespace {
constexpr double kModulusWindowLow = 0.4;  // E and ν are fitted over 40–60 % of the peak
constexpr double kModulusWindowHigh = 0.6;
constexpr double kCutLayer = 0.5;  // mean radii of the cored mantle that bear no load
}  // namespace

void UniaxialTestOptions::validate() const {
  shape.validate();
  loading.validate();
}

double slope_in_stress_window(const std::vector<StressStrainPoint>& curve, std::size_t peak_index, double lo, double hi,
                              bool lateral) {
  const double peak = curve.at(peak_index).axial_stress;
  // The last rise to the peak: walk back from it until the stress drops below lo·peak
  // (the first samples may hold a contact transient that must not enter the fit).
  std::size_t first = peak_index;
  while (first > 0 && curve[first - 1].axial_stress >= lo * peak) --first;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::size_t n = 0;
  for (std::size_t k = first == 0 ? 0 : first - 1; k <= peak_index; ++k) {
    const auto& p = curve[k];
    if (p.axial_stress < lo * peak || p.axial_stress > hi * peak) continue;
    const double x = p.axial_strain, y = lateral ? p.lateral_strain : p.axial_stress;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    ++n;
  }
  if (n < 3)
    throw SimulationError("only " + std::to_string(n) +
                          " curve samples fall between 40 and 60 % of the peak: sample the test more often.");
  const double dn = double(n);
  return (dn * sxy - sx * sy) / (dn * sxx - sx * sx);
}

UniaxialTestResult run_uniaxial_compression_test(const LabMaterial& material, const UniaxialTestOptions& o,
                                                 tbb::task_arena* arena) {
  o.validate();
  material.validate();
  const auto t0 = std::chrono::steady_clock::now();
  Specimen specimen;
  auto pack = [&] { specimen = make_cylinder_specimen(material.assembly, o.shape, o.seed, 2); };
  if (arena)
    arena->execute(pack);
  else
    pack();
  std::vector<SphereSpec> spheres = make_spheres(specimen.packing, material.assembly.density);

  // Gauges on the middle of the specimen, away from the platens' end effects, as
  // ISRM strain gauges are: axial strain from two bands of spheres at 1/4 and 3/4
  // of the height (ΔL/L between their mean heights), lateral strain from the radial
  // displacement of the mantle spheres of the middle half (ΔD/D = ΣΔρ / Σρ0).
  const double radius = 0.5 * specimen.diameter, r_mean = material.assembly.radii.mean;
  const double height = specimen.length;
  std::vector<std::size_t> mantle, lower_band, upper_band;
  std::vector<double> rho0;
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const auto& c = spheres[k].position;
    const double rho = std::hypot(c.x(), c.y());
    if (rho > radius - 2.0 * r_mean && c.z() > 0.25 * height && c.z() < 0.75 * height) {
      mantle.push_back(k);
      rho0.push_back(rho);
    }
    if (std::abs(c.z() - 0.25 * height) < r_mean) lower_band.push_back(k);
    if (std::abs(c.z() - 0.75 * height) < r_mean) upper_band.push_back(k);
  }
  double rho0_sum = 0.0;
  for (double r : rho0) rho0_sum += r;
  auto mean_z = [](const std::vector<std::size_t>& band, auto&& z_of) {
    double sum = 0.0;
    for (auto k : band) sum += z_of(k);
    return band.empty() ? 0.0 : sum / double(band.size());
  };
  const double gauge_length = mean_z(upper_band, [&](std::size_t k) { return spheres[k].position.z(); }) -
                              mean_z(lower_band, [&](std::size_t k) { return spheres[k].position.z(); });
  auto gauges = [&](const Simulation& sim) {
    double moved = 0.0;
    for (std::size_t m = 0; m < mantle.size(); ++m) {
      const Eigen::Vector3d c = sim.position(mantle[m]);
      moved += std::hypot(c.x(), c.y()) - rho0[m];
    }
    const double length = mean_z(upper_band, [&](std::size_t k) { return sim.position(k).z(); }) -
                          mean_z(lower_band, [&](std::size_t k) { return sim.position(k).z(); });
    return Gauges{(gauge_length - length) / gauge_length, rho0_sum > 0.0 ? moved / rho0_sum : 0.0};
  };
  const PlatenLoadingResult run = run_platen_loading(spheres, material, o.loading, gauges, arena);
  UniaxialTestResult r;
  // Load-bearing section: the spheres cut by the coring (centres within one radius of
  // the mantle) keep about half their bonds, so the outer shell carries like a layer
  // half a radius thinner; without this the stress of a coarse specimen reads low.
  const double bearing_radius = radius - kCutLayer * r_mean;
  const double area = kPi * bearing_radius * bearing_radius;
  for (const auto& s : run.samples)
    r.curve.push_back({s.gauges[0], s.gauges[1], s.load / area, s.strain, s.broken_tension, s.broken_shear});
  r.ucs = r.curve.at(run.peak_index).axial_stress;
  r.peak_strain = r.curve[run.peak_index].axial_strain;
  r.youngs_modulus = slope_in_stress_window(r.curve, run.peak_index, kModulusWindowLow, kModulusWindowHigh, false);
  r.poisson_ratio = slope_in_stress_window(r.curve, run.peak_index, kModulusWindowLow, kModulusWindowHigh, true);
  r.broken_bonds = run.broken_bonds;
  for (const auto& b : r.broken_bonds) (b.mode == BreakMode::Tension ? r.broken_tension : r.broken_shear) += 1;
  r.damage_at_peak = run.damage_at_peak;
  r.damage_at_end = run.damage_at_end;
  r.particles = run.particles;
  r.bonds = run.bonds;
  r.steps = run.steps;
  r.diameter = specimen.diameter;
  r.height = specimen.length;
  r.porosity = specimen.packing.porosity;
  r.time_step = run.time_step;
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace tbmdem::dem

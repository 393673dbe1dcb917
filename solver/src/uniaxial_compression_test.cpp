#include "tbmdem/dem/uniaxial_compression_test.hpp"

#include <chrono>
#include <cmath>

#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

namespace {
constexpr double kModulusWindowLow = 0.4;   // E and ν are fitted over 40–60 % of the peak
constexpr double kModulusWindowHigh = 0.6;
}  // namespace

void UniaxialTestOptions::validate() const {
  shape.validate();
  loading.validate();
}

double slope_in_stress_window(const std::vector<StressStrainPoint>& curve, std::size_t peak_index, double lo,
                              double hi, bool lateral) {
  const double peak = curve.at(peak_index).axial_stress;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k <= peak_index; ++k) {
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
  if (arena) arena->execute(pack); else pack();
  std::vector<SphereSpec> spheres = make_spheres(specimen.packing, material.assembly.density);

  // Lateral strain: the radial displacement of the mantle spheres (outer shell, middle
  // half of the height, away from the platens' end effects), ΔD/D = ΣΔρ / Σρ0.
  const double radius = 0.5 * specimen.diameter, r_mean = material.assembly.radii.mean;
  std::vector<std::size_t> mantle;
  std::vector<double> rho0;
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const auto& c = spheres[k].position;
    const double rho = std::hypot(c.x(), c.y());
    if (rho > radius - 2.0 * r_mean && c.z() > 0.25 * specimen.length && c.z() < 0.75 * specimen.length) {
      mantle.push_back(k);
      rho0.push_back(rho);
    }
  }
  double rho0_sum = 0.0;
  for (double r : rho0) rho0_sum += r;
  auto lateral_strain = [&](const Simulation& sim) {
    double moved = 0.0;
    for (std::size_t m = 0; m < mantle.size(); ++m) {
      const Eigen::Vector3d c = sim.position(mantle[m]);
      moved += std::hypot(c.x(), c.y()) - rho0[m];
    }
    return rho0_sum > 0.0 ? moved / rho0_sum : 0.0;
  };

  const PlatenLoadingResult run = run_platen_loading(spheres, material, o.loading, lateral_strain, arena);
  UniaxialTestResult r;
  const double area = kPi * radius * radius;
  for (const auto& s : run.samples)
    r.curve.push_back({s.strain, s.measure, s.load / area, s.broken_tension, s.broken_shear});
  r.ucs = r.curve.at(run.peak_index).axial_stress;
  r.peak_strain = r.curve[run.peak_index].axial_strain;
  r.youngs_modulus = slope_in_stress_window(r.curve, run.peak_index, kModulusWindowLow, kModulusWindowHigh, false);
  r.poisson_ratio =
      slope_in_stress_window(r.curve, run.peak_index, kModulusWindowLow, kModulusWindowHigh, true);
  r.broken_bonds = run.broken_bonds;
  for (const auto& b : r.broken_bonds) (b.mode == BreakMode::Tension ? r.broken_tension : r.broken_shear) += 1;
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

#include "tbmdem/scenes/brazilian_disc.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "diametral_compression.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

namespace {
constexpr double kLocalCrushing = 0.01;   // jaw breaks before the central crack, at most this share of bonds
constexpr double kCentralZone = 0.5;      // the central zone: within half a radius of the centre along the load
constexpr double kJawRadiusFactor = 1.5;  // ISRM: jaw radius of curvature 1.5 × the disc radius
}  // namespace

void BrazilianTestOptions::validate() const {
  shape.validate();
  loading.validate();
  require_in_range("first cracks", double(first_cracks), 1.0, 1e6);
}

double brazilian_youngs_modulus(const BrazilianTestResult& r, double poisson_ratio) {
  require_in_range("Poisson's ratio", poisson_ratio, -1.0, 0.5, false, false);
  if (!(r.diametral_stiffness > 0.0))
    throw SimulationError("the Brazilian curve has too few samples between 40 and 60 % of the peak to give a modulus.");
  return (r.gauge_integral_x - poisson_ratio * r.gauge_integral_z) * r.diametral_stiffness;
}

namespace {

/// Strain gauge at the centre: the spheres within R/2 of the centre (x–z). Their
/// horizontal displacements are fitted by least squares to Δx = a + b·(x − x̄) +
/// c·(z − z̄) (c takes up any rigid rotation); the same fit of the closed-form
/// field gives b = (P/E)·(b_x − ν b_z). Near the centre that field does not depend
/// on how the jaws spread the load.
class CentreGauge {
 public:
  CentreGauge(const std::vector<SphereSpec>& spheres, double radius) : spheres_(spheres) {
    for (std::size_t k = 0; k < spheres.size(); ++k) {
      const auto& c = spheres[k].position;
      if (c.x() * c.x() + c.z() * c.z() < 0.25 * radius * radius) {
        gauge_.push_back(k);
        x_mean_ += c.x();
        z_mean_ += c.z();
      }
    }
    if (gauge_.size() < 3)
      throw InputError("the Brazilian disc has " + std::to_string(gauge_.size()) +
                       " spheres within half a radius of its centre: it needs more particles across.");
    x_mean_ /= double(gauge_.size());
    z_mean_ /= double(gauge_.size());
    double sxx = 0.0, sxz = 0.0, szz = 0.0;
    for (auto k : gauge_) {
      const double dx = spheres[k].position.x() - x_mean_, dz = spheres[k].position.z() - z_mean_;
      sxx += dx * dx;
      sxz += dx * dz;
      szz += dz * dz;
    }
    sxz_ = sxz;
    szz_ = szz;
    det_ = sxx * szz - sxz * sxz;
  }

  /// b of the fit for displacements u_k: (S_zz·Σ dx·u − S_xz·Σ dz·u)/det.
  template <class Displacement>
  double fit_b(Displacement&& displacement) const {
    double xu = 0.0, zu = 0.0;
    for (auto k : gauge_) {
      const double u = displacement(k);
      xu += (spheres_[k].position.x() - x_mean_) * u;
      zu += (spheres_[k].position.z() - z_mean_) * u;
    }
    return (szz_ * xu - sxz_ * zu) / det_;
  }

  /// The closed-form field's b per unit P/E, for its x and z integrals (b_x, b_z), 1/m².
  void unit_fit(const DiametralCompression& elastic, double& h_x, double& h_z) const {
    std::vector<double> unit_ix(spheres_.size()), unit_iz(spheres_.size());
    for (auto k : gauge_)
      elastic.unit_displacement_integrals(spheres_[k].position.x(), spheres_[k].position.z(), unit_ix[k], unit_iz[k]);
    h_x = fit_b([&](std::size_t k) { return unit_ix[k]; });
    h_z = fit_b([&](std::size_t k) { return unit_iz[k]; });
  }

  std::size_t size() const { return gauge_.size(); }

 private:
  const std::vector<SphereSpec>& spheres_;
  std::vector<std::size_t> gauge_;
  double x_mean_ = 0.0, z_mean_ = 0.0, sxz_ = 0.0, szz_ = 0.0, det_ = 0.0;
};

/// Where the crack starts and whether the disc splits from its centre.
void record_cracks(BrazilianTestResult& r, std::size_t first_cracks, std::size_t bonds) {
  for (const auto& b : r.broken_bonds) (b.mode == BreakMode::Tension ? r.broken_tension : r.broken_shear) += 1;
  // Where the crack starts: the disc's centre is at (0, ·, 0) in x–z.
  const std::size_t k = std::min(first_cracks, r.broken_bonds.size());
  double offset = 0.0;
  for (std::size_t q = 0; q < k; ++q) offset += std::abs(r.broken_bonds[q].position.z()) / (0.5 * r.diameter);
  r.first_crack_offset = k ? offset / double(k) : 1.0;
  // The first break in the central zone: how much jaw damage came before it, and at
  // what load (the last sample taken at or before it).
  const double half = 0.5 * r.diameter;
  for (const auto& b : r.broken_bonds) {
    if (std::abs(b.position.z()) >= kCentralZone * half) {
      ++r.jaw_breaks_before_centre;
      continue;
    }
    double load = 0.0;
    for (const auto& p : r.curve)
      if (p.time <= b.time) load = p.load;
    r.centre_crack_load_fraction = r.peak_load > 0.0 ? load / r.peak_load : 1.0;
    break;
  }
  r.crack_starts_in_centre = !r.broken_bonds.empty() && r.jaw_breaks_before_centre == 0;
  r.splits_from_centre = r.jaw_breaks_before_centre < r.broken_bonds.size() && r.centre_crack_load_fraction < 1.0 &&
                         double(r.jaw_breaks_before_centre) <= kLocalCrushing * double(bonds);
}

/// dF/dΔD_h over 40–60 % of the peak load, before the peak (least squares), N/m; 0
/// with fewer than 3 samples there.
double diametral_stiffness(const std::vector<LoadDisplacementPoint>& curve, std::size_t peak_index, double peak_load) {
  double sx = 0, sy = 0, sxx_fit = 0, sxy = 0, n = 0;
  std::size_t first = peak_index;  // the last rise to the peak (see slope_in_stress_window)
  while (first > 0 && curve[first - 1].load >= 0.4 * peak_load) --first;
  for (std::size_t q = first; q <= peak_index; ++q) {
    const auto& p = curve[q];
    if (p.load < 0.4 * peak_load || p.load > 0.6 * peak_load) continue;
    sx += p.gauge_reading;
    sy += p.load;
    sxx_fit += p.gauge_reading * p.gauge_reading;
    sxy += p.gauge_reading * p.load;
    n += 1;
  }
  return n >= 3 ? (n * sxy - sx * sy) / (n * sxx_fit - sx * sx) : 0.0;
}

}  // namespace

BrazilianTestResult run_brazilian_test(const LabMaterial& material, const BrazilianTestOptions& o,
                                       tbb::task_arena* arena) {
  o.validate();
  material.validate();
  const auto t0 = std::chrono::steady_clock::now();
  Specimen disc;
  // The disc's axis is y; the jaws load it along z. Moulded, so that the jaws meet a
  // smooth rim on a clean arc (a cored rim's protruding spheres load it off-centre).
  auto pack = [&] { disc = make_cylinder_specimen(material.assembly, o.shape, o.seed, 1, SpecimenMaking::Moulded); };
  if (arena)
    arena->execute(pack);
  else
    pack();
  const std::vector<SphereSpec> spheres = make_spheres(disc.packing, material.assembly.density);

  PlatenLoadingOptions loading = o.loading;
  if (loading.shape == PlatenShape::CurvedJaw && loading.jaw_radius == 0.0)
    loading.jaw_radius = kJawRadiusFactor * 0.5 * disc.diameter;
  loading.jaw_axis = 1;
  const CentreGauge gauge(spheres, 0.5 * disc.diameter);
  BrazilianTestResult r;
  gauge.unit_fit(DiametralCompression(0.5 * disc.diameter, disc.length), r.gauge_integral_x, r.gauge_integral_z);
  auto gauge_reading = [&](const Simulation& sim) {
    return Gauges{gauge.fit_b([&](std::size_t k) { return sim.position(k).x() - spheres[k].position.x(); }), 0.0};
  };
  const PlatenLoadingResult run = run_platen_loading(spheres, material, loading, gauge_reading, arena);
  r.diameter = disc.diameter;
  r.thickness = disc.length;
  for (const auto& s : run.samples)
    r.curve.push_back({s.time, s.strain, s.load, s.gauges[0], s.broken_tension, s.broken_shear});
  r.peak_load = run.samples.at(run.peak_index).load;
  r.bts = 2.0 * r.peak_load / (kPi * r.diameter * r.thickness);
  r.broken_bonds = run.broken_bonds;
  r.damage_at_peak = run.damage_at_peak;
  r.damage_at_end = run.damage_at_end;
  record_cracks(r, o.first_cracks, run.bonds);
  r.diametral_stiffness = diametral_stiffness(r.curve, run.peak_index, r.peak_load);
  r.gauge_spheres = gauge.size();
  r.particles = run.particles;
  r.bonds = run.bonds;
  r.steps = run.steps;
  r.porosity = disc.packing.porosity;
  r.time_step = run.time_step;
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace tbmdem::dem

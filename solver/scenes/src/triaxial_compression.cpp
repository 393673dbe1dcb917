#include "tbmdem/scenes/triaxial_compression.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "tbmdem/models/validation.hpp"
#include "tbmdem/scenes/uniaxial_compression.hpp"

namespace tbmdem::dem {

namespace {
constexpr double kModulusWindowLow = 0.4;  // the deviatoric modulus is fitted over 40–60 % of the peak
constexpr double kModulusWindowHigh = 0.6;
// A wall moves at most this multiple of the platens' closing speed: fast enough to
// close the gap to the cored faces' protruding spheres, slow beside the rock's waves.
constexpr double kMaxWallSpeedPerPlatenSpeed = 20.0;
// Steps the isotropic phase may take before the cell gives up on reaching σ3.
constexpr std::uint64_t kMaxConsolidationSteps = 2'000'000;

/// A stress for a message: MPa to two decimals.
std::string mpa(double pascal) { return format_number(std::round(pascal / 1e4) / 100.0) + " MPa"; }

/// One axis of the cell: the wall on the low side (normal +axis) and on the high side.
struct CellAxis {
  Boundary* low = nullptr;
  Boundary* high = nullptr;
  int axis = 0;
  double width() const { return high->pivot()[axis] - low->pivot()[axis]; }
};

class TriaxialCell {
 public:
  TriaxialCell(Simulation& sim, const ContactLawPtr& wall_law, const std::vector<SphereSpec>& spheres,
               double contact_stiffness, double servo_gain, double max_wall_speed)
      : k_n_(contact_stiffness), gain_(servo_gain), max_speed_(max_wall_speed) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
    for (const auto& s : spheres) {
      lo = lo.cwiseMin(s.position - Eigen::Vector3d::Constant(s.radius));
      hi = hi.cwiseMax(s.position + Eigen::Vector3d::Constant(s.radius));
    }
    // Each wall where it just touches the outermost sphere: the test starts without an impact.
    const char* names[3][2] = {{"x- wall", "x+ wall"}, {"y- wall", "y+ wall"}, {"bottom platen", "top platen"}};
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero(), p_lo = 0.5 * (lo + hi), p_hi = p_lo;
      n[k] = 1.0;
      p_lo[k] = lo[k];
      p_hi[k] = hi[k];
      axes_[k].axis = k;
      axes_[k].low = &sim.add_boundary(std::make_unique<PlanarWall>(names[k][0], wall_law, p_lo, n));
      axes_[k].high = &sim.add_boundary(std::make_unique<PlanarWall>(names[k][1], wall_law, p_hi, -n));
    }
  }

  /// The face of axis k: the product of the other two widths, m².
  double face_area(int k) const { return axes_[(k + 1) % 3].width() * axes_[(k + 2) % 3].width(); }
  double volume() const { return axes_[0].width() * axes_[1].width() * axes_[2].width(); }
  double height() const { return axes_[2].width(); }
  /// Compression on one wall, Pa: the spheres push the low wall towards −axis, the high one towards +axis.
  double wall_stress(int k, bool high) const {
    const CellAxis& a = axes_[k];
    const double f = high ? a.high->loads().force[k] : -a.low->loads().force[k];
    return f / face_area(k);
  }
  /// Mean compression on the two walls of axis k, Pa.
  double stress(int k) const { return 0.5 * (wall_stress(k, false) + wall_stress(k, true)); }

  /// Sets both walls of axis k moving so as to bring their stress to `target` (Pa).
  void servo(int k, double target, double dt) {
    for (bool high : {false, true}) {
      Boundary& wall = high ? *axes_[k].high : *axes_[k].low;
      const double error = wall_stress(k, high) - target;
      const double contacts = double(std::max<std::size_t>(wall.loads().contacts, 1));
      const double outward = std::clamp(gain_ * face_area(k) * error / (k_n_ * contacts * dt), -max_speed_, max_speed_);
      Eigen::Vector3d v = Eigen::Vector3d::Zero();
      v[k] = high ? outward : -outward;
      wall.set_velocity(v);
    }
  }
  /// Closes the platens at `speed` each (m/s).
  void close_platens(double speed) {
    axes_[2].low->set_velocity(Eigen::Vector3d(0, 0, speed));
    axes_[2].high->set_velocity(Eigen::Vector3d(0, 0, -speed));
  }

 private:
  std::array<CellAxis, 3> axes_;
  double k_n_, gain_, max_speed_;
};
}  // namespace

void TriaxialTestOptions::validate() const {
  shape.validate();
  require_in_range("confining stress (Pa)", confining_stress, 0.0, 1e9);
  require_in_range("strain rate (1/s)", strain_rate, 1e-6, 100.0);
  require_in_range("servo gain", servo_gain, 0.0, 1.0, false, false);
  require_in_range("consolidation tolerance (of the confining stress)", consolidation_tolerance, 1e-4, 0.5);
  require_in_range("consolidation samples", double(consolidation_samples), 1.0, 1e6);
  require_in_range("stop fraction (of the peak deviator)", stop_fraction, 0.05, 0.99);
  require_in_range("max strain", max_strain, 1e-5, 0.5);
  require_in_range("sample every (steps)", double(sample_every), 1.0, 1e6);
  require_in_range("safety factor", safety_factor, 0.0, 1.0, false, true);
}

namespace {

/// Isotropic consolidation: every wall servoed to σ3 until all three axes hold it for
/// consolidation_samples samples in a row.
void consolidate(Simulation& sim, TriaxialCell& cell, const TriaxialTestOptions& o) {
  const double sigma3 = o.confining_stress;
  std::size_t settled = 0;
  while (settled < o.consolidation_samples) {
    sim.run(o.sample_every, [&](const Simulation& s) {
      for (int k = 0; k < 3; ++k) cell.servo(k, sigma3, s.time_step());
    });
    bool within = true;
    for (int k = 0; k < 3; ++k)
      for (bool high : {false, true})
        within = within && std::abs(cell.wall_stress(k, high) - sigma3) <= o.consolidation_tolerance * sigma3;
    settled = within ? settled + 1 : 0;
    if (sim.step() > kMaxConsolidationSteps)
      throw SimulationError("the triaxial cell did not bring the specimen to the confining stress of " + mpa(sigma3) +
                            " within " + std::to_string(kMaxConsolidationSteps) + " steps: lower the servo gain.");
  }
}

/// Deviatoric loading: the platens close, the lateral walls keep σ3, until the
/// deviator falls below stop_fraction of its peak (once bonds break beyond the
/// consolidation's) or max_strain. Fills r.curve and r's peak and modulus.
void load_deviator(Simulation& sim, TriaxialCell& cell, const TriaxialTestOptions& o, double platen_speed,
                   TriaxialTestResult& r) {
  const double sigma3 = o.confining_stress;
  const BondCounts consolidated = sim.bond_counts();
  const double height0 = cell.height(), volume0 = cell.volume();
  cell.close_platens(platen_speed);
  std::vector<StressStrainPoint> deviator;  // (ε1, ε_v, q = σ1 − σ_lateral) for the modulus fit
  std::size_t peak = 0;
  while (true) {
    sim.run(o.sample_every, [&](const Simulation& s) {
      for (int k = 0; k < 2; ++k) cell.servo(k, sigma3, s.time_step());
    });
    TriaxialPoint p;
    p.axial_strain = (height0 - cell.height()) / height0;
    p.volumetric_strain = (volume0 - cell.volume()) / volume0;
    p.axial_stress = cell.stress(2);
    p.lateral_stress = 0.5 * (cell.stress(0) + cell.stress(1));
    const BondCounts counts = sim.bond_counts();
    p.broken_tension = counts.broken_tension;
    p.broken_shear = counts.broken_shear;
    if (!std::isfinite(p.axial_stress) || !std::isfinite(p.lateral_stress))
      throw SimulationError("the triaxial cell's stress became non-finite at step " + std::to_string(sim.step()) +
                            ": the time step is too large for the stiffness.");
    r.curve.push_back(p);
    const double q = p.axial_stress - p.lateral_stress;
    deviator.push_back({p.axial_strain, p.volumetric_strain, q, p.axial_strain, p.broken_tension, p.broken_shear});
    if (q > deviator[peak].axial_stress) peak = deviator.size() - 1;
    const bool failing = counts.broken() > consolidated.broken();
    const bool past_peak = failing && deviator.size() - 1 > peak && deviator[peak].axial_stress > 0.0;
    if ((past_peak && q < o.stop_fraction * deviator[peak].axial_stress) || p.axial_strain >= o.max_strain) break;
  }
  r.peak_axial_stress = r.curve[peak].axial_stress;
  r.lateral_stress_at_peak = r.curve[peak].lateral_stress;
  r.peak_strain = r.curve[peak].axial_strain;
  r.deviatoric_modulus = slope_in_stress_window(deviator, peak, kModulusWindowLow, kModulusWindowHigh, false);
}

}  // namespace

TriaxialTestResult run_triaxial_test(const LabMaterial& material, const TriaxialTestOptions& o,
                                     tbb::task_arena* arena) {
  o.validate();
  material.validate();
  const auto t0 = std::chrono::steady_clock::now();
  TriaxialTestResult r;
  r.confining_stress = o.confining_stress;
  auto body = [&] {
    const Specimen specimen = make_prism_specimen(material.assembly, o.shape, o.seed);
    const std::vector<SphereSpec> spheres = make_spheres(specimen.packing, material.assembly.density);
    SimulationOptions so;
    so.local_damping = material.local_damping;
    so.safety_factor = o.safety_factor;
    Simulation sim(spheres, material.law, so);
    r.bonds = sim.bond_pairs_within(material.assembly.bond_range);
    r.particles = sim.size();
    r.side = specimen.diameter;
    r.height = specimen.length;
    r.porosity = specimen.packing.porosity;

    const ContactLawPtr wall_law = make_platen_law(material, 0.0);
    const double r_mean = material.assembly.radii.mean;
    const double k_n = wall_law->stiffness(r_mean, 2.0 * r_mean, false).normal;  // a sphere–wall contact, N/m
    const double platen_speed = 0.5 * o.strain_rate * specimen.length;
    TriaxialCell cell(sim, wall_law, spheres, k_n, o.servo_gain, kMaxWallSpeedPerPlatenSpeed * platen_speed);
    if (o.confining_stress > 0.0) consolidate(sim, cell, o);
    r.consolidation_steps = sim.step();
    load_deviator(sim, cell, o, platen_speed, r);
    const BondCounts counts = sim.bond_counts();
    r.broken_tension = counts.broken_tension;
    r.broken_shear = counts.broken_shear;
    r.steps = sim.step();
    r.time_step = sim.time_step();
  };
  if (arena)
    arena->execute(body);
  else
    body();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

MohrCoulombEnvelope mohr_coulomb_through(double ucs, double sigma1, double sigma3) {
  if (!(sigma3 > 0.0))
    throw SimulationError("a Mohr-Coulomb envelope needs a confined test: the confining stress is " + mpa(sigma3) +
                          ".");
  const double n = (sigma1 - ucs) / sigma3;
  if (!(ucs > 0.0) || !(n > 1.0))
    throw SimulationError("the confined peak of " + mpa(sigma1) + " at " + mpa(sigma3) +
                          " does not exceed the unconfined " + mpa(ucs) +
                          " by more than the confinement: no friction angle above 0.");
  MohrCoulombEnvelope e;
  e.passive_ratio = n;
  e.friction_angle = std::asin((n - 1.0) / (n + 1.0));
  e.cohesion = ucs / (2.0 * std::sqrt(n));
  return e;
}

}  // namespace tbmdem::dem

#include "tbmdem/scenes/platen_loading.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "curved_jaw.hpp"
#include "tbmdem/engine/contact_law_model.hpp"
#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

void LabMaterial::validate() const {
  if (!law) throw InputError("the lab material has no contact law: it needs one.");
  law->validate(law->name() + ".");
  assembly.validate();
  require_in_range("local damping", local_damping, 0.0, 1.0, true, false);
}

RunIdentity LabMaterial::identity() const {
  validate();
  RunIdentity id = law->identity();
  id.add("radius_mean_m", assembly.radii.mean);
  id.add("radius_spread", assembly.radii.relative_spread);
  id.add("porosity", assembly.porosity);
  id.add("bond_range", assembly.bond_range);
  id.add("density_kg_m3", assembly.density);
  id.add("local_damping", local_damping);
  return id;
}

ContactLawPtr make_platen_law(const LabMaterial& material, double friction, double stiffness_multiple) {
  const PairStiffness bond = material.law->stiffness(1.0, 1.0, true);  // E_c·π for r = L = 1
  const double platen_modulus = stiffness_multiple * bond.normal / kPi;
  return make_frictional_contact_law(CoulombContact{platen_modulus, bond.tangential / bond.normal, friction},
                                     NormalViscousDamping{material.law->damping_ratio()});
}

void PlatenLoadingOptions::validate() const {
  require_in_range("strain rate (1/s)", strain_rate, 1e-6, 100.0);
  require_in_range("stop fraction (of the peak load)", stop_fraction, 0.05, 0.99);
  require_in_range("max strain", max_strain, 1e-5, 0.5);
  require_in_range("sample every (steps)", double(sample_every), 1.0, 1e6);
  require_in_range("platen friction", platen_friction, 0.0, 10.0);
  require_in_range("platen stiffness (multiple of E_c)", platen_stiffness, 0.01, 100.0);
  require_in_range("safety factor", safety_factor, 0.0, 1.0, false, true);
  if (shape == PlatenShape::CurvedJaw) {
    require_non_negative("jaw radius (m)", jaw_radius);  // 0: the test picks 1.5 × the disc radius
    require_in_range("jaw half angle (rad)", jaw_half_angle, 0.05, 1.5);
    require_in_range("jaw axis (0 = x, 1 = y)", jaw_axis, 0, 1);
  }
}

namespace {

/// The specimen's extent along z, m: its lowest and highest sphere surfaces.
void vertical_extent(const std::vector<SphereSpec>& spheres, double& z_lo, double& z_hi) {
  z_lo = INFINITY;
  z_hi = -INFINITY;
  for (const auto& s : spheres) {
    z_lo = std::min(z_lo, s.position.z() - s.radius);
    z_hi = std::max(z_hi, s.position.z() + s.radius);
  }
}

/// Flat platens on the specimen's end faces, or curved jaws on its rim: jaw axes
/// parallel to the disc's, each arc brought down (up) until it meets the first sphere —
/// the jaw axis sits where no sphere overlaps the arc, |c − axis| + r ≤ R_j, so the test
/// starts without a contact impact.
std::pair<std::unique_ptr<Boundary>, std::unique_ptr<Boundary>> make_platens(const std::vector<SphereSpec>& spheres,
                                                                             const PlatenLoadingOptions& o,
                                                                             const ContactLawPtr& platen_law,
                                                                             double z_lo, double z_hi) {
  if (o.shape == PlatenShape::Flat)
    return {
        std::make_unique<PlanarWall>("bottom platen", platen_law, Eigen::Vector3d(0, 0, z_lo),
                                     Eigen::Vector3d(0, 0, 1)),
        std::make_unique<PlanarWall>("top platen", platen_law, Eigen::Vector3d(0, 0, z_hi), Eigen::Vector3d(0, 0, -1))};
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  axis[o.jaw_axis] = 1.0;
  const int across = 1 - o.jaw_axis;  // the in-plane horizontal axis (x when the jaw axis is y)
  double top_axis = z_hi - o.jaw_radius, bottom_axis = z_lo + o.jaw_radius;
  for (const auto& sp : spheres) {
    const double h = sp.position[across], reach = o.jaw_radius - sp.radius;
    if (std::abs(h) >= reach) continue;
    const double rise = std::sqrt(reach * reach - h * h);
    top_axis = std::max(top_axis, sp.position.z() - rise);
    bottom_axis = std::min(bottom_axis, sp.position.z() + rise);
  }
  return {std::make_unique<CurvedJaw>("bottom jaw", platen_law, Eigen::Vector3d(0, 0, bottom_axis), axis,
                                      Eigen::Vector3d(0, 0, -1), o.jaw_radius, o.jaw_half_angle),
          std::make_unique<CurvedJaw>("top jaw", platen_law, Eigen::Vector3d(0, 0, top_axis), axis,
                                      Eigen::Vector3d(0, 0, 1), o.jaw_radius, o.jaw_half_angle)};
}

/// Closes the platens at the strain rate, a sample every sample_every steps, until the
/// load falls below stop_fraction of its peak (once bonds break) or max_strain.
void load_to_failure(Simulation& sim, Boundary& bottom, Boundary& top, double gap, const PlatenLoadingOptions& o,
                     const std::function<Gauges(const Simulation&)>& gauges, PlatenLoadingResult& result) {
  const double separation0 = top.pivot().z() - bottom.pivot().z();
  const double speed = 0.5 * o.strain_rate * gap;
  bottom.set_velocity(Eigen::Vector3d(0, 0, speed));
  top.set_velocity(Eigen::Vector3d(0, 0, -speed));
  double peak = 0.0;
  while (true) {
    sim.run(o.sample_every);
    PlatenSample s;
    s.time = sim.time();
    s.strain = (separation0 - (top.pivot().z() - bottom.pivot().z())) / gap;
    s.load = 0.5 * (top.loads().force.z() - bottom.loads().force.z());
    if (gauges) s.gauges = gauges(sim);
    const BondCounts counts = sim.bond_counts();
    s.broken_tension = counts.broken_tension;
    s.broken_shear = counts.broken_shear;
    if (!std::isfinite(s.load) || !std::isfinite(s.gauges[0]) || !std::isfinite(s.gauges[1]))
      throw SimulationError("the platen load became non-finite at step " + std::to_string(sim.step()) +
                            ": the time step is too large for the stiffness.");
    result.samples.push_back(s);
    const std::vector<DamageCount> damage = sim.law_damage_counts();
    if (s.load > peak) {
      peak = s.load;
      result.peak_index = result.samples.size() - 1;
      result.damage_at_peak = damage;
    }
    // Past the peak only once the specimen has started to fail: contact settling
    // at the start may wobble the load before any bond (or part of one) breaks.
    const bool failing = s.broken_tension + s.broken_shear > 0 || broken_pieces(damage) > 0;
    const bool past_peak = failing && result.samples.size() - 1 > result.peak_index && peak > 0.0;
    if ((past_peak && s.load < o.stop_fraction * peak) || s.strain >= o.max_strain) break;
  }
}

}  // namespace

PlatenLoadingResult run_platen_loading(const std::vector<SphereSpec>& spheres, const LabMaterial& material,
                                       const PlatenLoadingOptions& o,
                                       const std::function<Gauges(const Simulation&)>& gauges, tbb::task_arena* arena) {
  material.validate();
  o.validate();
  const auto t0 = std::chrono::steady_clock::now();
  PlatenLoadingResult result;
  auto body = [&] {
    SimulationOptions so;
    so.local_damping = material.local_damping;
    so.safety_factor = o.safety_factor;
    Simulation sim(spheres, material.law, so);
    result.bonds = sim.bond_pairs_within(material.assembly.bond_range);
    result.particles = sim.size();
    double z_lo = 0.0, z_hi = 0.0;
    vertical_extent(spheres, z_lo, z_hi);
    const double gap = z_hi - z_lo;
    result.initial_gap = gap;
    const auto platen_law = make_platen_law(material, o.platen_friction, o.platen_stiffness);
    if (o.shape == PlatenShape::CurvedJaw) require_positive("jaw radius (m)", o.jaw_radius);
    auto [lower, upper] = make_platens(spheres, o, platen_law, z_lo, z_hi);
    Boundary& bottom = sim.add_boundary(std::move(lower));
    Boundary& top = sim.add_boundary(std::move(upper));
    load_to_failure(sim, bottom, top, gap, o, gauges, result);
    result.broken_bonds = sim.broken_bonds();
    result.damage_at_end = sim.law_damage_counts();
    result.steps = sim.step();
    result.time_step = sim.time_step();
  };
  if (arena)
    arena->execute(body);
  else
    body();
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace tbmdem::dem

#include "tbmdem/scenes/cutting_block.hpp"

#include <algorithm>
#include <cmath>

#include "tbmdem/engine/neighbour_search.hpp"
#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/models/validation.hpp"
#include "tbmdem/scenes/container.hpp"
#include "tbmdem/scenes/linear_cutting.hpp"
#include "tbmdem/scenes/packing.hpp"
#include "tbmdem/tools/disc_cutter_tool.hpp"

namespace tbmdem::dem {

namespace {
constexpr double kGravity = 9.81;             // m/s²
constexpr double kCarveLayers = 3.0;          // mean radii of packing above z = 0, cut away
constexpr double kClearance = 2.0;            // mean radii between the cutter and the block at the start/end
constexpr double kSleepSpeedFraction = 2e-3;  // at rest: slower than 0.2 % of the cutter speed
constexpr double kWakeChords = 1.0;           // spheres within one contact chord of the cutter stay awake
constexpr double kEjectionMargin = 0.25;      // spheres beyond R/4 of the block (54 mm for a 17-inch disc) are ejected
constexpr double kZoneTolerance = 0.05;  // a sphere's local mean radius within 5 % of fine/coarse counts as that zone
constexpr double kDefaultBandDepthFactor = 3.0;  // graded band: 3 p below the top face ...
constexpr double kDefaultBandSideFactor = 1.0;   // ... and p beyond each outer groove edge

/// The graded block's radii and gradient with every default filled in (the band's extent
/// is CuttingBlockGeometry's), m.
struct GradedField {
  double fine, coarse, gradient;
};

GradedField graded_field(const LabMaterial& material, const LinearCuttingOptions& o) {
  const GradedBlock& g = o.graded;
  const double p = o.penetration;
  GradedField f{};
  f.fine = g.fine_radius > 0.0 ? g.fine_radius : p / (2.0 * g.penetration_diameters);
  f.coarse = g.coarse_radius > 0.0 ? g.coarse_radius : material.assembly.radii.mean;
  f.coarse = std::max(f.coarse, f.fine);
  f.gradient = g.gradient;
  return f;
}

/// Distance of x from the band (y and z only: the band runs the block's whole length), m.
double distance_from_band(const CuttingBlockGeometry& b, const Eigen::Vector3d& x) {
  const double dy = std::max({0.0, b.band_y_low - x.y(), x.y() - b.band_y_high});
  const double dz = std::max(0.0, -b.band_depth - x.z());
  return std::sqrt(dy * dy + dz * dz);
}

/// The spheres that keep at least `fewest` bonds among themselves: every sphere with
/// fewer neighbours within the bond range is left out, which can leave a neighbour short
/// in turn, so they are peeled until none is (the k-core of the bond graph).
std::vector<bool> held_by_bonds(const Packing& packing, double range, std::uint32_t fewest) {
  const std::size_t n = packing.size();
  std::vector<double> x(n), y(n), z(n);
  double r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = packing.centres[i].x();
    y[i] = packing.centres[i].y();
    z[i] = packing.centres[i].z();
    r_max = std::max(r_max, packing.radii[i]);
  }
  std::vector<bool> held(n, true);
  if (n == 0) return held;
  CellGrid grid;
  grid.build(x.data(), y.data(), z.data(), n, 2.0 * range * r_max);
  std::vector<std::vector<std::uint32_t>> neighbours(n);
  for (std::size_t i = 0; i < n; ++i)
    grid.for_each_near(grid.cell_of_particle(std::uint32_t(i)), [&](std::uint32_t j) {
      if (j == i) return;
      const double dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i];
      const double reach = range * (packing.radii[i] + packing.radii[j]);
      if (dx * dx + dy * dy + dz * dz < reach * reach) neighbours[i].push_back(j);
    });
  std::vector<std::uint32_t> bonds(n), short_of_bonds;
  for (std::size_t i = 0; i < n; ++i) {
    bonds[i] = std::uint32_t(neighbours[i].size());
    if (bonds[i] < fewest) short_of_bonds.push_back(std::uint32_t(i)), held[i] = false;
  }
  while (!short_of_bonds.empty()) {  // the order of peeling does not change the core
    const std::uint32_t i = short_of_bonds.back();
    short_of_bonds.pop_back();
    for (const std::uint32_t j : neighbours[i])
      if (held[j] && --bonds[j] < fewest) held[j] = false, short_of_bonds.push_back(j);
  }
  return held;
}
}  // namespace

void GradedBlock::validate() const {
  require_non_negative("graded block fine radius (m)", fine_radius);
  require_in_range("graded block penetration per fine diameter", penetration_diameters, 0.5, 10.0);
  require_non_negative("graded block coarse radius (m)", coarse_radius);
  require_non_negative("graded block band depth (m)", band_depth);
  require_non_negative("graded block band side margin (m)", band_side);
  require_in_range("graded block radius gradient (dr/ds)", gradient, 0.0, 0.5, false, true);
}

CuttingBlockGeometry cutting_block_geometry(const LinearCuttingOptions& o, const models::DiscCutter& cutter) {
  const DiscCutterProfile profile = DiscCutterTool::profile_from(cutter);
  const double R = profile.max_radius(), p = o.penetration, S = o.spacing;
  CuttingBlockGeometry b;
  b.chord = std::sqrt(2.0 * R * p - p * p);
  b.groove_half_width = profile.half_width_at(p);
  if (o.paper_block) {
    b.length = o.paper.length;
    b.width = o.paper.width;
    b.depth = o.paper.depth;
    b.first_cut_y = 0.5 * (b.width - S);
  } else {
    const BlockMargins m = effective_margins(o, cutter);
    b.length = b.chord + m.steady_length + m.exit;
    b.width = 2.0 * (m.side + b.groove_half_width) + S;
    b.depth = p + m.below;
    b.first_cut_y = m.side + b.groove_half_width;
  }
  b.second_cut_y = b.first_cut_y + S;
  const double side = o.graded.band_side > 0.0 ? o.graded.band_side : kDefaultBandSideFactor * p;
  b.band_y_low = std::max(0.0, b.first_cut_y - b.groove_half_width - side);
  b.band_y_high = std::min(b.width, b.second_cut_y + b.groove_half_width + side);
  b.band_depth = std::min(b.depth, o.graded.band_depth > 0.0 ? o.graded.band_depth : kDefaultBandDepthFactor * p);
  return b;
}

CuttingBlock make_cutting_block(const LabMaterial& material, const models::DiscCutter& cutter,
                                const LinearCuttingOptions& o) {
  CuttingBlock block;
  block.geometry = cutting_block_geometry(o, cutter);
  const CuttingBlockGeometry& b = block.geometry;
  const double L = b.length, W = b.width, H = b.depth;

  // Pack a box a little taller than the block and cut its top at z = 0 (centres
  // below it): the cutter meets bulk-like rock, not a wall-ordered skin.
  PackingOptions po;
  po.radii = material.assembly.radii;
  po.porosity = material.assembly.porosity;
  po.seed = o.seed;
  double fine = material.assembly.radii.mean, coarse = fine;
  if (o.graded.enabled) {
    const GradedField f = graded_field(material, o);
    fine = f.fine;
    coarse = f.coarse;
    po.field.smallest = f.fine;
    po.field.largest = f.coarse;
    po.field.mean_at = [f, b](const Eigen::Vector3d& x) {
      return std::min(f.coarse, f.fine + f.gradient * distance_from_band(b, x));
    };
  }
  block.surface_radius = fine;
  const Packing box =
      generate_packing(BoxContainer(Eigen::Vector3d(0, 0, -H), Eigen::Vector3d(L, W, kCarveLayers * fine)), po);
  block.packing_seconds = box.seconds;
  Packing carved;
  for (std::size_t k = 0; k < box.size(); ++k)
    if (box.centres[k].z() <= 0.0) carved.centres.push_back(box.centres[k]), carved.radii.push_back(box.radii[k]);
  if (material.law->can_bond()) {
    // A bond without moments holds a sphere at one point: with one or two bonds it rolls
    // about them (about the contact, or the line through both) with no spring stretched,
    // and under gravity it rolls off. Three hold it; a moment-carrying bond holds it alone.
    const std::uint32_t fewest = material.law->carries_moments() ? 1u : 3u;
    const std::vector<bool> held = held_by_bonds(carved, material.assembly.bond_range, fewest);
    Packing kept;
    for (std::size_t k = 0; k < carved.size(); ++k) {
      if (held[k]) {
        kept.centres.push_back(carved.centres[k]);
        kept.radii.push_back(carved.radii[k]);
      } else {
        ++block.loose_removed;
      }
    }
    carved = std::move(kept);
  }
  block.spheres = make_spheres(carved, material.assembly.density);
  double z_low = INFINITY;
  for (const auto& s : block.spheres) z_low = std::min(z_low, s.position.z());
  for (auto& s : block.spheres)
    if (s.position.z() < z_low + coarse) s.motion = Motion::Fixed;  // the base

  for (const auto& s : block.spheres) block.highest_cap = std::max(block.highest_cap, s.position.z() + s.radius);
  block.zones.fine_radius = fine;
  block.zones.coarse_radius = coarse;
  for (const auto& s : block.spheres) {
    if (!o.graded.enabled) {
      ++block.zones.fine;
      continue;
    }
    const double local = po.field.mean_at(s.position);
    if (local <= fine * (1.0 + kZoneTolerance))
      ++block.zones.fine;
    else if (local >= coarse * (1.0 - kZoneTolerance))
      ++block.zones.coarse;
    else
      ++block.zones.graded;
  }
  return block;
}

SimulationOptions cutting_simulation_options(const LabMaterial& material, const models::DiscCutter& cutter,
                                             const LinearCuttingOptions& o, const CuttingBlockGeometry& b) {
  SimulationOptions so;
  so.safety_factor = o.safety_factor;
  so.local_damping = o.local_damping >= 0.0 ? o.local_damping : material.local_damping;
  if (o.gravity) so.gravity = Eigen::Vector3d(0, 0, -kGravity);
  // Chips flung further than this from the block stop mattering: they are held still.
  const double reach = kEjectionMargin * cutter.radius();
  so.domain_lower = Eigen::Vector3d(-reach, -reach, -b.depth - reach);
  so.domain_upper = Eigen::Vector3d(b.length + reach, b.width + reach, reach);
  // Sleeping: spheres far from the cutter and at rest are not integrated.
  so.sleep.enabled = o.sleeping;
  so.sleep.sleep_speed = kSleepSpeedFraction * o.speed;
  so.sleep.wake_distance = kWakeChords * b.chord;
  return so;
}

PassTravel cutting_pass_travel(const models::DiscCutter& cutter, const LinearCuttingOptions& o,
                               const CuttingBlock& block) {
  const double R = DiscCutterTool::profile_from(cutter).max_radius();
  // The rim at the height of the tallest cap reaches this far ahead of the lowest point.
  const double h = std::min(o.penetration + block.highest_cap, R);
  const double ahead = std::sqrt(2.0 * R * h - h * h);
  const double clearance = kClearance * block.surface_radius;
  return {-ahead - clearance, block.geometry.length + clearance};
}

std::size_t broken_bonds_outside_band(const Simulation& sim, const CuttingBlockGeometry& geometry) {
  std::size_t n = 0;
  for (const auto& b : sim.broken_bonds()) n += geometry.in_band(b.position) ? 0 : 1;
  return n;
}

std::vector<std::size_t> debris_spheres(const Simulation& sim) {
  const auto& pr = sim.pairs();
  const auto& pa = sim.particles();
  const std::size_t n = sim.size();
  std::vector<std::vector<std::uint32_t>> bonded(n);
  for (std::size_t q = 0; q < pr.size(); ++q)
    if (pr.bonded[q] == kBonded) bonded[pr.i[q]].push_back(pr.j[q]), bonded[pr.j[q]].push_back(pr.i[q]);
  // A walk over the bond graph from the fixed base: what it reaches is rock.
  std::vector<std::uint8_t> tied(n, 0);
  std::vector<std::uint32_t> front;
  for (std::uint32_t k = 0; k < n; ++k)
    if (pa.motion[k] == std::uint8_t(Motion::Fixed)) tied[k] = 1, front.push_back(k);
  while (!front.empty()) {
    const std::uint32_t k = front.back();
    front.pop_back();
    for (const std::uint32_t m : bonded[k])
      if (!tied[m]) tied[m] = 1, front.push_back(m);
  }
  std::vector<std::size_t> debris;
  for (std::uint32_t k = 0; k < n; ++k)
    if (!tied[k] && pa.motion[k] == std::uint8_t(Motion::Free)) debris.push_back(pa.id[k]);
  std::sort(debris.begin(), debris.end());
  return debris;
}

ContactLawPtr make_cutter_contact_law(const LabMaterial& material, const LinearCuttingOptions& o) {
  const PairStiffness bond = material.law->stiffness(1.0, 1.0, true);
  const double cutter_modulus = o.cutter_youngs_modulus > 0.0 ? o.cutter_youngs_modulus : bond.normal / kPi;
  return make_frictional_contact_law(CoulombContact{cutter_modulus, bond.tangential / bond.normal, o.cutter_friction},
                                     NormalViscousDamping{material.law->damping_ratio()});
}

BlockAtRest run_block_at_rest(const LabMaterial& material, const models::DiscCutter& cutter,
                              const LinearCuttingOptions& o, double seconds) {
  material.validate();
  cutter.validate("cutter");
  o.validate(cutter);
  const CuttingBlock block = make_cutting_block(material, cutter, o);
  Simulation sim(block.spheres, material.law, cutting_simulation_options(material, cutter, o, block.geometry));
  BlockAtRest r;
  r.bonds = material.law->can_bond() ? sim.bond_pairs_within(material.assembly.bond_range) : 0;
  r.spheres = sim.size();
  // The cutter, parked high above the block: the same boundary (and so the same time
  // step) as in the cut, touching nothing.
  const DiscCutterProfile profile = DiscCutterTool::profile_from(cutter);
  sim.add_boundary(std::make_unique<DiscCutterTool>(
      "cutter", make_cutter_contact_law(material, o),
      Eigen::Vector3d(0.5 * block.geometry.length, block.geometry.first_cut_y, 4.0 * profile.max_radius()), profile));
  const PassTravel travel = cutting_pass_travel(cutter, o, block);
  const int passes = o.second_pass ? 2 : 1;
  r.simulated_seconds = seconds > 0.0 ? seconds : passes * (travel.end - travel.start) / o.speed;
  const auto steps = std::uint64_t(std::ceil(r.simulated_seconds / sim.time_step()));
  sim.run(steps);
  r.steps = sim.step();
  r.broken_bonds = sim.bond_counts().broken();
  r.ejected = sim.statistics().ejected;
  const std::vector<std::uint32_t> bonds = sim.intact_bonds_per_sphere();
  for (std::size_t i = 0; i < sim.size(); ++i) {
    if (sim.motion(i) != Motion::Free) continue;
    const double v = sim.velocity(i).norm();
    if (v > r.max_speed) {
      r.max_speed = v;
      r.fastest_position = sim.position(i);
      r.fastest_bonds = bonds[i];
    }
    r.kinetic_energy += 0.5 * sim.mass(i) * v * v;
  }
  return r;
}

}  // namespace tbmdem::dem

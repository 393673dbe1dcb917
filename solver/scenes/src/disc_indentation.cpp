#include "tbmdem/scenes/disc_indentation.hpp"

#include <chrono>
#include <cmath>

#include "tbmdem/models/validation.hpp"
#include "tbmdem/scenes/cutting_block.hpp"
#include "tbmdem/tools/disc_cutter_tool.hpp"

namespace tbmdem::dem {

namespace {
constexpr double kFinalDepthFraction = 0.95;  // the force at depth: mean over the last 5 % of it
constexpr double kStartClearance = 0.1;       // the rim starts this many surface radii above the tallest cap
constexpr std::size_t kProgressSteps = 2000;  // steps between progress reports
}  // namespace

void DiscIndentationOptions::validate(const models::DiscCutter& cutter) const {
  scene.validate(cutter);
  require_in_range("indentation speed (m/s)", speed, 1e-4, 10.0);
  require_in_range("sample every (steps)", double(sample_every), 1.0, 1e6);
}

DiscIndentationResult run_disc_indentation(const LabMaterial& material, const models::DiscCutter& cutter,
                                           const DiscIndentationOptions& o, tbb::task_arena* arena) {
  material.validate();
  cutter.validate("cutter");
  o.validate(cutter);
  const auto t0 = std::chrono::steady_clock::now();
  DiscIndentationResult r;
  auto body = [&] {
    LinearCuttingOptions scene = o.scene;
    scene.speed = o.speed;  // sleeping's thresholds follow the disc's speed
    const DiscCutterProfile profile = DiscCutterTool::profile_from(cutter);
    const double R = profile.max_radius(), p = scene.penetration;
    const CuttingBlock block = make_cutting_block(material, cutter, scene);
    const CuttingBlockGeometry& g = block.geometry;
    r.geometry = g;
    Simulation sim(block.spheres, material.law, cutting_simulation_options(material, cutter, scene, g));
    r.bonds = material.law->can_bond() ? sim.bond_pairs_within(material.assembly.bond_range) : 0;
    r.particles = sim.size();

    // The disc upright over the first groove's line at mid-length, its rim clear of every cap.
    const double start = block.highest_cap + kStartClearance * block.surface_radius;
    auto& tool = static_cast<DiscCutterTool&>(sim.add_boundary(
        std::make_unique<DiscCutterTool>("cutter", make_cutter_contact_law(material, scene),
                                         Eigen::Vector3d(0.5 * g.length, g.first_cut_y, R + start), profile)));
    tool.set_velocity(Eigen::Vector3d(0, 0, -o.speed));

    std::size_t since_progress = 0;
    while (-tool.lowest_point().z() < p) {
      double force = 0.0;
      std::size_t contacts = 0;
      sim.run(o.sample_every, [&](const Simulation&) {
        force += tool.loads().force.z();
        contacts = tool.loads().contacts;
      });
      force /= double(o.sample_every);
      // The depth at the middle of the sample's steps, as the force is their mean.
      const double depth = -tool.lowest_point().z() - 0.5 * o.speed * sim.time_step() * double(o.sample_every);
      if (!std::isfinite(force))
        throw SimulationError("the disc's load became non-finite at step " + std::to_string(sim.step()) +
                              ": the time step is too large for the stiffness.");
      r.curve.push_back({depth, force, contacts, sim.bond_counts().broken()});
      r.peak_force = std::max(r.peak_force, force);
      since_progress += o.sample_every;
      if (o.progress && since_progress >= kProgressSteps) {
        since_progress = 0;
        o.progress({depth, p, -start, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()});
      }
    }
    double sum = 0.0;
    std::size_t n = 0;
    for (const auto& s : r.curve)
      if (s.depth >= kFinalDepthFraction * p) sum += s.force, ++n;
    r.force_at_depth = n > 0 ? sum / double(n) : 0.0;
    r.mean_pressure = r.force_at_depth / (2.0 * g.chord * cutter.tip_width);
    r.broken_bonds = sim.bond_counts().broken();
    r.broken_bonds_outside_band = broken_bonds_outside_band(sim, g);
    r.ejected = sim.statistics().ejected;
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

}  // namespace tbmdem::dem

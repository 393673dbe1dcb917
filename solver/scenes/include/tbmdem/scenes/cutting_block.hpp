#pragma once
// The rock block of the linear cutting test: its size from the scene, its spheres
// (packed, carved at the top face z = 0, loose grains dropped, base fixed), the
// engine options a cut runs with, and the check that the block stands on its own.
//
// Frame (DESIGN.md): cutting along +x, the cutter's axle along y, up +z; the block
// spans x ∈ [0, L], y ∈ [0, W], z ∈ [−H, 0]; the grooves run along y = y1 and y2.
//
// A graded block (DESIGN.md "model only what a scene requires") has fine spheres only
// in the cutting band — both grooves and the ridge between them, widened by a side
// margin, from the top face down to a band depth — and spheres growing by a bounded
// gradient to the coarse radius away from it, all in one packing (no seams) and bonded
// across sizes. The bond law's micro-parameters are resolution-independent (k_n =
// E_c·A/L0, strengths ∝ A with A = π r_min²), so one material serves every size.

#include <cstdint>
#include <vector>

#include "tbmdem/engine/particles.hpp"
#include "tbmdem/engine/simulation.hpp"
#include "tbmdem/models/disc_cutter.hpp"
#include "tbmdem/scenes/platen_loading.hpp"

namespace tbmdem::dem {

struct LinearCuttingOptions;

/// Fine spheres where the disc cuts, coarse elsewhere. All lengths m; 0 picks the default.
struct GradedBlock {
  bool enabled = false;
  double fine_radius = 0.0;            ///< mean radius in the band; default p / (2 · penetration_diameters)
  double penetration_diameters = 3.0;  ///< p over the fine diameter when fine_radius is 0, in [0.5, 10]
  double coarse_radius = 0.0;          ///< mean radius far from the band; default the material's
  double band_depth = 0.0;             ///< the band reaches this far below the top face; default 3 p
  double band_side = 0.0;              ///< and this far beyond each outer groove edge; default p
  double gradient = 0.15;              ///< dr/ds: radius growth per metre away from the band, in (0, 0.5]
  void validate() const;
};

/// Where things are in the block, m.
struct CuttingBlockGeometry {
  double length = 0.0, width = 0.0, depth = 0.0;  ///< L, W, H
  double first_cut_y = 0.0, second_cut_y = 0.0;   ///< y1, y2
  double chord = 0.0;                             ///< contact length √(2Rp − p²) at depth p
  double groove_half_width = 0.0;                 ///< half the groove's width at the surface
  /// The cutting band (graded blocks' fine zone; the "outside the band" of damage counts).
  double band_y_low = 0.0, band_y_high = 0.0, band_depth = 0.0;
  bool in_band(const Eigen::Vector3d& x) const {
    return x.y() >= band_y_low && x.y() <= band_y_high && x.z() >= -band_depth;
  }
};

/// Sphere counts of a graded block by zone (an ungraded block counts all as fine).
struct BlockZones {
  std::size_t fine = 0;                           ///< mean radius within 5 % of the fine radius
  std::size_t graded = 0;                         ///< between
  std::size_t coarse = 0;                         ///< within 5 % of the coarse radius
  double fine_radius = 0.0, coarse_radius = 0.0;  ///< m
};

struct CuttingBlock {
  CuttingBlockGeometry geometry;
  std::vector<SphereSpec> spheres;  ///< base spheres Fixed, the rest Free
  BlockZones zones;
  std::size_t loose_removed = 0;  ///< spheres the bonds would not hold, left out (see make_cutting_block)
  double packing_seconds = 0.0;
  double surface_radius = 0.0;  ///< mean radius of the spheres the cutter meets, m
  double highest_cap = 0.0;     ///< top of the highest sphere above the top face z = 0, m
};

/// The block's size and cut lines for these options (scene-sized or the paper's block).
CuttingBlockGeometry cutting_block_geometry(const LinearCuttingOptions& options, const models::DiscCutter& cutter);

/// Packs, carves and fixes the block's base. A bonding law's block leaves out the
/// spheres its bonds would not hold: with no bond (loose grains in pores or on the
/// surface), or, for bonds without moments, fewer than three (a sphere bonded at one or
/// two points rolls about them with no spring stretched). No rock holds them, and under
/// gravity they roll off the block.
CuttingBlock make_cutting_block(const LabMaterial& material, const models::DiscCutter& cutter,
                                const LinearCuttingOptions& options);

/// The engine options of a cut on this block (damping, gravity, domain, sleeping).
SimulationOptions cutting_simulation_options(const LabMaterial& material, const models::DiscCutter& cutter,
                                             const LinearCuttingOptions& options, const CuttingBlockGeometry& geometry);

/// Bonds broken so far whose contact point lies outside the geometry's cutting band.
std::size_t broken_bonds_outside_band(const Simulation& sim, const CuttingBlockGeometry& geometry);

/// Debris: the free spheres (user indices, ascending) that bonds no longer tie to the
/// block's fixed base — chips, crushed grains, a loose sphere in flight.
std::vector<std::size_t> debris_spheres(const Simulation& sim);

/// The cutter's contact law: unbonded, its own stiffness and friction (steel on rock),
/// the material's contact damping.
ContactLawPtr make_cutter_contact_law(const LabMaterial& material, const LinearCuttingOptions& options);

/// The x of the cutter's lowest point where a pass starts and ends, m: far enough ahead
/// of the block that the disc's rim clears the tallest sphere cap (centres at z ≤ 0,
/// caps up to one radius above), so a pass starts in the air, not with a blow.
struct PassTravel {
  double start = 0.0, end = 0.0;
};
PassTravel cutting_pass_travel(const models::DiscCutter& cutter, const LinearCuttingOptions& options,
                               const CuttingBlock& block);

/// What a block did when left alone (no cutter) for the time of a cut.
struct BlockAtRest {
  std::size_t spheres = 0, bonds = 0;
  std::size_t broken_bonds = 0;
  std::uint64_t ejected = 0;
  double max_speed = 0.0;                                      ///< the fastest free sphere at the end, m/s
  Eigen::Vector3d fastest_position = Eigen::Vector3d::Zero();  ///< where it is, m
  std::uint32_t fastest_bonds = 0;                             ///< the bonds it still has
  double kinetic_energy = 0.0;                                 ///< J at the end
  double simulated_seconds = 0.0;
  std::uint64_t steps = 0;
};

/// Builds the block of these options exactly as a cut does, bonds it, and runs it with
/// the cut's damping, gravity and time step, without a cutter, for the simulated time
/// both passes of the cut would take (or `seconds` if > 0).
BlockAtRest run_block_at_rest(const LabMaterial& material, const models::DiscCutter& cutter,
                              const LinearCuttingOptions& options, double seconds = 0.0);

}  // namespace tbmdem::dem

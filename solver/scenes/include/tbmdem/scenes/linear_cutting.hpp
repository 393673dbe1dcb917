#pragma once
// The linear cutting test in DEM (paper §1, §3.6, Figs. 14–16): a disc cutter rolls
// over a bonded rock block at penetration p, first along y0 (pass 1, unrelieved),
// then beside that groove along y0 + S (pass 2, relieved: "the force at spacing S").
//
// Frame (DESIGN.md): cutting along +x, the cutter's axle along y, up +z; the rock's
// top face is z = 0 and the block spans x ∈ [0, L], y ∈ [0, W], z ∈ [−H, 0]. The
// cutter's lowest point runs at z = −p. Forces are the reactions on the cutter:
// F_N = +F_z (upward, positive), F_R = −F_x (against the cut, positive), F_S = F_y.
//
// The block is sized from the scene (DESIGN.md "model only what a scene requires"):
// length = entry (the contact chord √(2Rp)) + steady part + exit, width = both
// grooves plus side margins, depth = p plus a margin below; its top is cut from a
// deeper packing (no wall-ordered skin where the cutter works), its base fixed.

#include <tbb/task_arena.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "tbmdem/engine/simulation.hpp"
#include "tbmdem/models/disc_cutter.hpp"
#include "tbmdem/scenes/cutting_block.hpp"
#include "tbmdem/scenes/platen_loading.hpp"

namespace tbmdem::dem {

/// Changes whenever the same options make a different cut (part of every cut's identity,
/// so no checkpoint or cached result of an older scene is ever taken for a new one).
/// 2: loose grains left out of the block; each pass starts with the rim clear of the tallest sphere;
/// the first pass's debris cleared before the second.
inline constexpr int kCuttingSceneRevision = 2;

/// Margins of the scene-sized block, m (0 picks the default named beside it).
struct BlockMargins {
  double steady_length = 0.12;  ///< length of each pass's steady part
  double exit = 0.0;            ///< beyond the steady part; default: half the contact chord
  double side = 0.0;            ///< beyond each outer groove edge; default max(S, 40 mm)
  double below = 0.0;           ///< below the cut's depth p; default max(5p, 45 mm)
  // Every preset cuts the full defaults: half of them (side S/2, below 3.75 p at S 80, p 6)
  // read the relieved pass 22–25 % low (F_N beyond its packing scatter) and the unrelieved
  // pass 18–20 % low (docs/studies/2026-12-12-fidelity/README.md "The presets", the relieved-pass check).
  void validate() const;
};

/// The paper's block (§3.6): 0.4 × 0.2 × 0.05 m.
struct FixedBlock {
  double length = 0.4, width = 0.2, depth = 0.05;  ///< m
};

class DiscCutterTool;

/// Called once when the block is bonded (pass 0, before any cut), then every
/// `frame_every` of cutter travel and at the end of each pass: output frames (VTK).
using CuttingFrameCallback = std::function<void(const Simulation&, const DiscCutterTool&, int pass)>;

/// Checkpoints of a cut (a killed run resumes to bitwise the same result).
struct CuttingCheckpointing {
  std::filesystem::path file;         ///< empty: no checkpoints
  double every_seconds = 300.0;       ///< wall time between checkpoints, s
  bool resume = false;                ///< continue from `file` when it exists
  std::uint64_t stop_after_step = 0;  ///< tests: checkpoint and stop at the first sample past this step (0: never)
};

/// How the disc turns about its axle.
enum class DiscSpin {
  Prescribed,  ///< ω = v/R: rolling without slip, whatever the rock does (the moment that holds it is reported)
  Free,        ///< on its bearing, spun by the rock's friction against the bearing's drag (a linear cutting machine)
};

struct LinearCuttingOptions {
  double spacing = 0.08;       ///< S, m
  double penetration = 0.006;  ///< p, m
  double speed = 2.0;          ///< cutter translation speed v, m/s (rolling spin v/R)
  bool paper_block = false;    ///< the paper's fixed 0.4 × 0.2 × 0.05 m block instead of a scene-sized one
  BlockMargins margins{};
  FixedBlock paper{};
  GradedBlock graded{};  ///< fine spheres only in the cutting band (off: the material's radius throughout)
  DiscSpin spin = DiscSpin::Prescribed;
  double spin_inertia = 0.0;           ///< free spin: kg·m² about the axle; 0: the steel ring of the cutter's profile
  double cutter_youngs_modulus = 0.0;  ///< cutter–sphere contact E, Pa; 0: the rock's bond E_c
  double cutter_friction = 0.3;        ///< cutter–sphere friction (steel on rock)
  bool gravity = true;
  /// Cundall local damping α in the cut; < 0 takes the material's (the value its lab
  /// tests, and so its calibration, used). Without it the released bond energy
  /// throws single spheres out at 10–20 m/s and shatters the block far from the cutter.
  double local_damping = -1.0;
  bool sleeping = true;        ///< particles far from the cutter and at rest are not integrated
  bool second_pass = true;     ///< false: the unrelieved pass only (quick checks)
  double frame_every = 0.0;    ///< m of cutter travel between frames (0: start and pass ends only)
  CuttingFrameCallback frame;  ///< output frames, if set
  CuttingCheckpointing checkpoint{};
  std::size_t sample_every = 20;  ///< steps per force sample (forces are averaged over them)
  std::uint64_t seed = 1;         ///< packing seed
  double safety_factor = 0.5;     ///< Δt / Δt_crit
  void validate(const models::DiscCutter& cutter) const;
};

/// Statistics of one force component over a pass's steady part, N.
struct ForceStatistics {
  double mean = 0.0, standard_deviation = 0.0, maximum = 0.0, percentile95 = 0.0;
  /// Standard error of the mean by batch means (consecutive batches of `batch_samples`
  /// samples, sd of the batch means / √batches): how far another stretch of the same
  /// rock would move the mean. 0 with fewer than two batches (see `batches`).
  double standard_error = 0.0;
  std::size_t batches = 0;
  bool has_standard_error() const { return batches >= 2; }
};

struct ForceSample {
  int pass;         ///< 1 or 2
  double time;      ///< s
  double cutter_x;  ///< x of the cutter's lowest point, m
  double normal;    ///< F_N, N (mean over the sample's steps)
  double rolling;   ///< F_R, N
  double side;      ///< F_S, N
  std::size_t broken_bonds;
  std::size_t contacts;  ///< spheres touching the cutter
  double contact_dx;     ///< force-weighted mean contact point, x relative to the lowest point, m
  double contact_z;      ///< its height, m (the rock's top is z = 0)
  /// T_y, N·m: the rock's moment on the disc about its axle (mean over the sample's steps).
  /// A prescribed spin (ω = v/R) is held there by it; a free disc's balances its bearing and inertia.
  double spin_torque;
  double spin;  ///< ω_y, rad/s (mean over the sample's steps): v/R when prescribed
};

struct PassResult {
  ForceStatistics normal, rolling, side;
  /// F_R − T_y·ω/v, N: the rolling force that alone would do the cutter's work, i.e. with the
  /// spin's share (T_y·ω; ω = v/R when prescribed) added — for a prescribed spin, what a
  /// free-rolling disc's load cell would read if the rock responded alike. Its integral over
  /// a pass is the cutter's work.
  ForceStatistics rolling_equivalent;
  double steady_from = 0.0, steady_to = 0.0;  ///< x of the cutter's lowest point, m
  std::size_t steady_samples = 0;
  double specific_energy = 0.0;            ///< SE = mean F_R/(p S), J/m³ (eq. 1)
  double cutter_work = 0.0;                ///< J done by the cutter during the pass
  double excavated_volume = 0.0;           ///< m³ of spheres that lost their last bond during the pass
  double specific_energy_by_volume = 0.0;  ///< work / excavated volume, J/m³
  std::size_t broken_bonds_tension = 0, broken_bonds_shear = 0;
  /// Bonds the pass broke outside the cutting band (both grooves and the ridge, widened by
  /// the band's side margin, down to its depth; CuttingBlockGeometry::in_band): damage
  /// the cut should not reach.
  std::size_t broken_bonds_outside_band = 0;
  std::size_t detached_particles = 0;
  /// Spheres cleared before the pass as debris (free, and no longer tied to the base by
  /// bonds): the earlier pass's chips and crushed grains, as a linear cutting machine's
  /// operator sweeps them away. 0 for the first pass.
  std::size_t debris_cleared = 0;
  std::size_t steps = 0;
  double wall_seconds = 0.0;
};

struct LinearCuttingProgress {
  int pass;
  double cutter_x, pass_end_x;  ///< m
  double simulated_time, wall_seconds, eta_seconds;
  std::size_t step;
};

struct LinearCuttingResult {
  PassResult pass1, pass2;
  std::vector<ForceSample> history;
  std::vector<BrokenBond> broken_bonds;
  std::size_t particles = 0, bonds = 0, steps = 0;
  double block_length = 0.0, block_width = 0.0, block_depth = 0.0;  ///< m
  double first_cut_y = 0.0, second_cut_y = 0.0;                     ///< m
  CuttingBlockGeometry geometry;                                    ///< the block, its cut lines and cutting band
  BlockZones zones;                                                 ///< sphere counts by radius zone (graded blocks)
  std::size_t loose_removed = 0;  ///< spheres no bond would hold, left out of the block
  double time_step = 0.0, wall_seconds = 0.0, packing_seconds = 0.0;
  /// Process CPU seconds of the run, all threads (cpu_time.hpp); a resumed run counts the
  /// time before its checkpoint too. Meaningful when nothing else runs in the process.
  double cpu_seconds = 0.0;
  double awake_fraction = 1.0;  ///< mean share of free spheres integrated per step (sleeping)
  StageSeconds
      engine_seconds;  ///< the engine's wall time per stage, s (the rest of wall_seconds: packing, sampling, output)
  std::uint64_t ejected = 0;     ///< spheres flung out of the domain (chips), then removed
  std::uint64_t state_hash = 0;  ///< the engine's state hash at the end
  bool resumed = false;          ///< continued from a checkpoint
  bool interrupted = false;      ///< stopped by CuttingCheckpointing::stop_after_step (results incomplete)
  std::size_t checkpoints_written = 0;
};

/// Runs both passes. `progress` (if set) is called every few hundred steps.
LinearCuttingResult run_linear_cutting_test(const LabMaterial& material, const models::DiscCutter& cutter,
                                            const LinearCuttingOptions& options, tbb::task_arena* arena = nullptr,
                                            const std::function<void(const LinearCuttingProgress&)>& progress = {});

/// The scene-sized block's margins with every default (0) filled in, m.
BlockMargins effective_margins(const LinearCuttingOptions& options, const models::DiscCutter& cutter);

/// The steady part of one pass, found from its force history: the moving average of
/// F_N (over one contact chord) first and last reaching 80 % of its median while the
/// cutter is fully inside the block. Returns the sample index range [first, last).
std::pair<std::size_t, std::size_t> find_steady_part(const std::vector<ForceSample>& pass_samples, double chord,
                                                     double block_length);

/// Mean, sample standard deviation, maximum, nearest-rank 95th percentile and the
/// batch-means standard error of the mean (batches of `batch_samples` consecutive
/// values; a trailing partial batch is left out of the error, not of the mean).
ForceStatistics force_statistics(std::vector<double> values, std::size_t batch_samples);

/// Travel per batch of the standard error: a quarter of the contact chord. The force
/// history decorrelates within about 4 mm of travel at the paper's case (2.7 mm spheres,
/// p 6 mm: autocorrelation 0.14 at 4 mm, below 0.1 beyond), and a quarter chord is 13 mm
/// there, so batch means are nearly independent.
constexpr double kStandardErrorBatchChords = 0.25;

}  // namespace tbmdem::dem

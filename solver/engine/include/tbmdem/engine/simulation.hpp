#pragma once
// The DEM engine: spheres, pairs, boundaries and the explicit step.
//
// One step (DESIGN.md "Solver design"), each stage parallel over fixed blocks:
//   1. neighbour update     — only when a sphere moved more than skin/2 (or a boundary did)
//   2. pair forces          — every sphere pair, stored per pair
//   3. boundary forces      — every sphere–boundary pair
//   4. gather               — per sphere, its pairs in a fixed slot order; then boundaries
//   5. bond breakage        — bonds that reached their strength in stage 2 break now,
//                             so results never depend on the order pairs are visited
//   6. integrate            — central differences (paper eqs. 9–10); a sphere whose
//                             velocity or spin is non-finite, or that moved or turned
//                             more than its radius in the step (a diverging run: Δt too
//                             large for the stiffness), stops the run with a
//                             SimulationError naming the step, the sphere and the cause
//                             (cheaply: Σ|v|² per block against (r_min/Δt)², then the
//                             exact check sphere by sphere, spins included, when it trips)
// The engine owns no threads: it runs in the caller's tbb::task_arena. Results are
// bitwise identical for any thread count.

#include <tbb/task_arena.h>

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string_view>
#include <vector>

#include "tbmdem/engine/boundary.hpp"
#include "tbmdem/engine/contact_law.hpp"
#include "tbmdem/engine/energy.hpp"
#include "tbmdem/engine/neighbour_search.hpp"
#include "tbmdem/engine/pair_list.hpp"
#include "tbmdem/engine/particles.hpp"

namespace tbmdem::dem {

/// The basis the engine's FNV-1a hashes start from (the state hash, a checkpoint's
/// checksum): FNV's offset basis 14695981039346656037 with its last digit lost when the
/// engine was first written. Kept: checkpoint files on disk carry checksums made with it.
inline constexpr std::uint64_t kEngineHashBasis = 1469598103934665603ull;

/// Sleeping (DESIGN.md "model only what a scene requires"): a free sphere found at
/// rest at `calm_checks` checks in a row, and not near a waking boundary, stops
/// being integrated; pairs whose spheres are both at rest are not recomputed (their
/// forces cannot change). It wakes when a waking boundary comes within
/// `wake_distance` or a neighbour moves faster than `wake_speed`. Decisions are
/// taken every `check_every` steps, the same on any thread count. Off by default;
/// its effect on a scene's results must be measured, not assumed.
struct SleepOptions {
  bool enabled = false;
  std::size_t check_every = 50;  ///< steps between sleep/wake decisions
  std::size_t calm_checks = 4;   ///< checks in a row at rest before a sphere sleeps
  double sleep_speed = 1e-3;     ///< m/s: |v| and |ω|·r below this count as at rest
  double wake_speed = 0.0;       ///< m/s: a neighbour faster than this wakes a sleeper (0: 10 × sleep_speed)
  double wake_distance = 0.0;    ///< m: sleepers within this of a waking boundary's surface wake
  void validate() const;
};

/// The largest safety factor allow_unstable_time_step accepts.
inline constexpr double kMaxForcedSafetyFactor = 100.0;

struct SimulationOptions {
  double time_step = 0.0;      ///< Δt, s; 0 picks safety_factor·Δt_crit. A Δt above Δt_crit is refused.
  double safety_factor = 0.5;  ///< Δt = safety·Δt_crit when time_step is 0; in (0, 1]
  /// Experts and stability tests only: accept a Δt above the critical estimate
  /// (time_step > Δt_crit, safety_factor up to kMaxForcedSafetyFactor). Such a run
  /// diverges; the engine stops it (SimulationError) at the first runaway sphere.
  bool allow_unstable_time_step = false;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< m/s² (e.g. (0, 0, −9.81))
  double local_damping = 0.0;  ///< Cundall's non-viscous local damping α in [0, 1): F −= α|F|·sign(v)
  double skin = 0.0;           ///< Verlet skin, m; 0 = 0.1·mean radius
  unsigned resort_every = 20;  ///< re-sort spheres along the grid every this many rebuilds (0: only the first)
  /// The region that matters, m. A free sphere that leaves it (a chip flung away) is
  /// held still where it is and counted as ejected; the neighbour grid covers only
  /// this box. Unset (lower ≥ upper): no limit.
  Eigen::Vector3d domain_lower = Eigen::Vector3d::Zero();
  Eigen::Vector3d domain_upper = Eigen::Vector3d::Zero();
  bool has_domain() const { return (domain_lower.array() < domain_upper.array()).all(); }
  SleepOptions sleep{};

  void validate() const;  ///< throws InputError
};

/// Times spent in each stage, s (stage 1 includes list rebuilds and re-sorts).
struct StageSeconds {
  double neighbour = 0.0;
  double pair_forces = 0.0;
  double boundary_forces = 0.0;
  double gather = 0.0;
  double breakage = 0.0;
  double integrate = 0.0;
  double total() const { return neighbour + pair_forces + boundary_forces + gather + breakage + integrate; }
};

struct RunStatistics {
  std::uint64_t steps = 0;
  std::uint64_t rebuilds = 0;           ///< full neighbour-list rebuilds
  std::uint64_t boundary_rebuilds = 0;  ///< sphere–boundary list rebuilds alone
  std::uint64_t resorts = 0;
  std::uint64_t ejected = 0;            ///< free spheres that left the domain and were stopped
  double awake_sphere_steps = 0.0;      ///< Σ over steps of free spheres integrated (sleeping)
  double free_sphere_steps = 0.0;       ///< Σ over steps of free spheres
  double interacting_pair_steps = 0.0;  ///< Σ over steps of pairs bonded or touching
  double listed_pair_steps = 0.0;       ///< Σ over steps of pairs in the list
  double min_critical_time_step = 0.0;  ///< smallest Δt_crit estimated at any rebuild, s
  StageSeconds seconds;
};

struct BondCounts {
  std::size_t intact = 0;
  std::size_t broken_tension = 0;
  std::size_t broken_shear = 0;
  std::size_t removed_with_spheres = 0;  ///< intact bonds of spheres ejected from the domain
  std::size_t broken() const { return broken_tension + broken_shear; }
};

/// A bond that broke: where, when and how (the damage field).
struct BrokenBond {
  Eigen::Vector3d position;          ///< contact point at breakage, m
  std::uint32_t sphere_a, sphere_b;  ///< the user's indices
  BreakMode mode;
  std::uint64_t step;
  double time;  ///< s
};

class Simulation {
 public:
  /// Validates every sphere and the law; throws InputError naming the first bad field.
  Simulation(const std::vector<SphereSpec>& spheres, ContactLawPtr particle_law, const SimulationOptions& options = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Adds a boundary (walls, platens, cutter); returns it for motion control.
  Boundary& add_boundary(std::unique_ptr<Boundary> boundary);
  std::size_t boundary_count() const { return boundaries_.size(); }
  Boundary& boundary(std::size_t k) { return *boundaries_.at(k); }
  const Boundary& boundary(std::size_t k) const { return *boundaries_.at(k); }

  /// Bonds every pair with d < range_factor·(r_i + r_j), L0 = d (stress-free).
  /// `accept(a, b)` (user indices) may veto a pair. Returns the bonds created.
  std::size_t bond_pairs_within(double range_factor);
  template <class Accept>
  std::size_t bond_pairs_within(double range_factor, Accept&& accept);

  /// Advances `steps` steps in the calling thread's TBB arena, or in `arena`.
  /// The last step measures the energy state. The first call fixes Δt and refuses
  /// (InputError) a time_step above the critical estimate: the bonds must exist
  /// before the estimate can be made.
  void run(std::size_t steps);
  void run(std::size_t steps, tbb::task_arena& arena);
  /// The same, calling `after_step(*this)` after every step (probes that average
  /// over steps, e.g. the cutter's forces). The last step measures the energy.
  void run(std::size_t steps, const std::function<void(const Simulation&)>& after_step);

  double time_step() const;           ///< Δt in use, s (the first run fixes it)
  double critical_time_step() const;  ///< Δt_crit estimate at the last rebuild, s
  std::uint64_t step() const { return step_; }
  double time() const { return time_; }

  // State by the user's sphere index. After run(), position() is x(n+1) and
  // velocity()/spin() the half step v(n+½) that led there, while force()/torque()
  // are those of step n (computed at x(n) = x(n+1) − Δt·v(n+½)).
  std::size_t size() const { return particles_.size(); }
  Eigen::Vector3d position(std::size_t sphere) const;
  Eigen::Vector3d velocity(std::size_t sphere) const;  ///< at the last half step
  Eigen::Vector3d spin(std::size_t sphere) const;
  Eigen::Vector3d force(std::size_t sphere) const;   ///< total force of the last step, N
  Eigen::Vector3d torque(std::size_t sphere) const;  ///< total torque of the last step, N·m
  double radius(std::size_t sphere) const;
  double mass(std::size_t sphere) const;
  Motion motion(std::size_t sphere) const;
  void set_velocity(std::size_t sphere, const Eigen::Vector3d& v);
  void set_spin(std::size_t sphere, const Eigen::Vector3d& w);
  void set_motion(std::size_t sphere, Motion m);
  /// Takes free spheres (user indices) out of the scene, as the domain does with an
  /// ejected one: held still, in no pair, their kinetic energy booked as ejected, their
  /// intact bonds counted as removed with them at the list rebuild this forces. Spheres
  /// that are not free are left as they are. Returns how many were removed.
  std::size_t remove_spheres(const std::vector<std::size_t>& spheres);

  const EnergyBudget& energy() const { return energy_; }
  BondCounts bond_counts() const;
  /// The law's own damage counts (a flat joint's elements; none for most laws).
  std::vector<DamageCount> law_damage_counts() const;
  /// Per sphere (the user's index), the mean share broken of the bonds it had, counting
  /// a bond that breaks in part (ContactLaw::breaks_in_part) by its share; empty for other laws.
  std::vector<double> partial_damage_per_sphere() const;
  /// The intact bonds of every sphere now, by the user's index.
  std::vector<std::uint32_t> intact_bonds_per_sphere() const;
  const std::vector<BrokenBond>& broken_bonds() const { return broken_; }
  const RunStatistics& statistics() const { return stats_; }
  /// 64-bit FNV-1a hash (from kEngineHashBasis) of positions, velocities, spins (by user
  /// index), bonds and step.
  std::uint64_t state_hash() const;
  /// Bytes held by particle, pair and boundary arrays.
  std::size_t memory_bytes() const;

  /// Checkpoints (checkpoint.hpp, simulation_checkpoint.cpp): save_state writes every
  /// field that evolves in a run; restore_state reads them into a Simulation built from
  /// the same spheres, law, options and boundaries, which then continues bitwise as the
  /// saved one would. `scene_tag` is the caller's opaque check that both belong to the
  /// same inputs (a RunIdentity's text, whose first differing row a refusal names).
  /// `scene_state`: the scene's own bytes (written with checkpoint_fields.hpp), kept
  /// under the same checksum and returned by restore_state. restore_state refuses
  /// (InputError, the Simulation unchanged) a stream that is no checkpoint, damaged,
  /// truncated, longer than the checkpoint, or of another scene or tag.
  void save_state(std::ostream& out, std::string_view scene_tag = {}, std::string_view scene_state = {}) const;
  std::string restore_state(std::istream& in, std::string_view scene_tag = {});

  // Engine internals, read-only (slot order, not user order).
  const ParticleArrays& particles() const { return particles_; }
  const PairList& pairs() const { return pairs_; }
  const BoundaryPairList& boundary_pairs() const { return boundary_pairs_; }
  const ContactLaw& law() const { return *law_; }
  const SimulationOptions& options() const { return options_; }
  double skin() const { return skin_; }

 private:
  friend struct SimulationCheckpoint;  // simulation_checkpoint.cpp: the list of serialized fields
  void initialize();
  void step_once(bool measure_energy);
  void rebuild_lists(bool allow_resort);
  void update_pair_constants();
  void update_sleep(bool decide);
  void list_sleep_chunks();  ///< the chunk lists below, from the dormant flags
  std::uint32_t slot(std::size_t sphere) const;
  std::size_t bond_pairs_filtered(double range_factor, const std::function<bool(std::uint32_t, std::uint32_t)>& accept);

  // stages
  PassSums pair_forces(const StepContext& c);
  PassSums boundary_forces(const StepContext& c, double& boundary_power);
  void gather();
  void breakage(const StepContext& c);
  void integrate(bool measure_energy);
  void check_divergence() const;  ///< throws SimulationError naming the first diverged sphere

  ParticleArrays particles_;
  PairList pairs_;
  BoundaryPairList boundary_pairs_;
  std::vector<std::unique_ptr<Boundary>> boundaries_;
  ContactLawPtr law_;
  SimulationOptions options_;
  NeighbourSearch search_;
  std::vector<std::uint32_t> slot_of_sphere_;
  std::vector<PassSums> block_sums_;
  std::vector<std::uint8_t> dormant_pair_chunk_;      ///< per kSleepChunk pairs: all spheres at rest
  std::vector<std::uint8_t> dormant_particle_chunk_;  ///< per kSleepChunk spheres: all asleep, fixed or removed
  // Derived from the flags above (list_sleep_chunks): the chunks each pass works on.
  std::vector<std::uint32_t> awake_particle_chunks_, awake_pair_chunks_, resting_pair_chunks_;
  std::vector<PassSums> chunk_sums_;  ///< per pair chunk, scratch of the pair pass
  std::size_t free_spheres_ = 0;

  double skin_ = 0.0;
  double min_radius_ = 0.0;  ///< m, the divergence check's yardstick
  double dt_ = 0.0;
  double dt_critical_ = 0.0;
  double time_ = 0.0;
  std::uint64_t step_ = 0;
  bool initialized_ = false;
  bool needs_rebuild_ = true;
  unsigned rebuilds_since_resort_ = 0;

  EnergyBudget energy_;
  BondCounts bonds_;
  std::vector<BrokenBond> broken_;
  RunStatistics stats_;
};

template <class Accept>
std::size_t Simulation::bond_pairs_within(double range_factor, Accept&& accept) {
  return bond_pairs_filtered(range_factor, std::function<bool(std::uint32_t, std::uint32_t)>(accept));
}

}  // namespace tbmdem::dem

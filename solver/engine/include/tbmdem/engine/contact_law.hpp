#pragma once
// The one small interface every contact law implements. The step loop calls it
// once per block of pairs, never per pair, so a virtual call costs nothing; the
// per-pair work is an inlined kernel (see contact_kernel.hpp, contact_law_model.hpp).
// New laws (Mohr–Coulomb bonds, moment-carrying bonds) are new kernels: the step
// loop does not change.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tbmdem/engine/pair_kinematics.hpp"
#include "tbmdem/engine/run_identity.hpp"

namespace tbmdem::dem {

struct ParticleArrays;
struct PairList;

/// What every pass needs to know about the step.
struct StepContext {
  double dt = 0.0;              ///< time step, s
  bool measure_energy = false;  ///< also sum the elastic energy stored in pairs
};

/// Sums over one block of pairs (added block by block in a fixed order).
struct PassSums {
  double damping_energy = 0.0;    ///< J dissipated by contact damping this step
  double slip_energy = 0.0;       ///< J dissipated by Coulomb slip this step
  double elastic_energy = 0.0;    ///< J stored (only when measured)
  /// J released by parts of a pair's bond that broke inside the pass (a law that breaks
  /// piece by piece, such as the flat joint's elements); whole bonds release theirs in
  /// ContactLaw::release_bond.
  double breakage_energy = 0.0;
  std::uint32_t breaks = 0;       ///< bonds that reached their strength this step
  std::uint32_t interacting = 0;  ///< pairs bonded or touching

  /// Adds a block's sums (its counts summed in doubles, one vector width for every reduction).
  void add(double damping, double slip, double block_breaks, double block_interacting) {
    damping_energy += damping;
    slip_energy += slip;
    breaks += std::uint32_t(block_breaks);
    interacting += std::uint32_t(block_interacting);
  }
  PassSums& operator+=(const PassSums& o) {
    damping_energy += o.damping_energy;
    slip_energy += o.slip_energy;
    elastic_energy += o.elastic_energy;
    breakage_energy += o.breakage_energy;
    breaks += o.breaks;
    interacting += o.interacting;
    return *this;
  }
};

/// Per-pair state a law keeps beyond the engine's own (PairList::law_state, law_flags).
struct PairStateLayout {
  std::uint32_t doubles = 0;  ///< doubles per pair
  std::uint32_t bytes = 0;    ///< bytes per pair
};

/// A named count of a law's own damage state (e.g. flat-joint elements broken in tension).
struct DamageCount {
  std::string name;
  std::uint64_t count = 0;
  bool broken = false;  ///< it counts pieces that broke (the specimen is failing once any did)
};

/// The sum of the counts of broken pieces.
inline std::uint64_t broken_pieces(const std::vector<DamageCount>& counts) {
  std::uint64_t n = 0;
  for (const DamageCount& c : counts) n += c.broken ? c.count : 0;
  return n;
}

class ContactLaw {
 public:
  virtual ~ContactLaw() = default;

  /// Registered name, e.g. "elastic-brittle".
  virtual std::string name() const = 0;
  /// Throws InputError naming `prefix`.field for a parameter out of range.
  virtual void validate(const std::string& prefix) const = 0;
  /// Every parameter that changes its forces ("law = name", then a row per parameter
  /// under the law table's key): the law's share of a run's identity.
  virtual RunIdentity identity() const = 0;
  /// Whether pairs under this law can carry a bond.
  virtual bool can_bond() const = 0;
  /// Whether its bonds resist relative rotation (the pairs then keep a rotation
  /// state and the pass writes a moment per pair).
  virtual bool carries_moments() const = 0;
  /// Stiffness of a pair with contact radius r (m) and reference length L (m).
  virtual PairStiffness stiffness(double contact_radius, double reference_length, bool bonded) const = 0;
  /// Contact damping as a fraction of critical.
  virtual double damping_ratio() const = 0;

  /// Sets the per-pair constants (k_n, damping coefficient) of pairs [begin, end)
  /// from their radii, masses and bond state. Called when pairs enter the list,
  /// bond or break.
  virtual void update_constants(const ParticleArrays& particles, PairList& pairs, std::size_t begin,
                                std::size_t end) const = 0;

  /// Elastic energy stored in pairs [begin, end) in their present state, J (reads only).
  virtual double stored_energy(const ParticleArrays& particles, const PairList& pairs, std::size_t begin,
                               std::size_t end) const = 0;

  /// Forces of sphere pairs [begin, end): writes force, torque lever, moment (laws
  /// that carry moments) and break flag per pair and advances u_t (and the rotation
  /// state). Pure per pair: any order, any thread.
  virtual PassSums particle_pairs(const ParticleArrays& particles, PairList& pairs, std::size_t begin, std::size_t end,
                                  const StepContext& context) const = 0;

  /// One pair from its PairInput (boundary pairs, tests, energy of a breaking bond).
  /// Advances ut[3] and rotation[4] (twist θ_t, bending θ_b x, y, z, rad; untouched
  /// by laws without moments) like the pass does; always fills elastic_energy.
  virtual PairResponse respond(const PairInput& input, bool bonded, double rest_length, double ut[3],
                               double rotation[4], double dt) const = 0;

  // Laws with a state of their own per pair (the flat joint's elements). The defaults
  // are those of a law without one.

  /// The per-pair state it keeps beyond u_t and the rotation state.
  virtual PairStateLayout pair_state_layout() const { return {}; }
  /// Pair q was just bonded at its present positions (bonded = 1, L0 = d, u_t and the
  /// rotation state zero): sets up its law state. Returns whether it carries a bond;
  /// false leaves it unbonded (a law that installs some pairs without one).
  virtual bool install_bond(const ParticleArrays& particles, PairList& pairs, std::size_t q) const;
  /// Pair q's spheres swapped sides (i < j kept after a resort; u_t and bending already
  /// flipped): mirrors the law's own state to match.
  virtual void swap_sides(PairList& pairs, std::size_t q) const;
  /// Pair q's bond broke this step (pairs.broke[q] set): leaves the pair as what carries
  /// on after it and returns the elastic energy released, J. The default: an unbonded
  /// contact at the same positions (its u_t capped at friction, no rotation state).
  virtual double release_bond(const ParticleArrays& particles, PairList& pairs, std::size_t q) const;
  /// Counts of its own damage state over all pairs (none for most laws).
  virtual std::vector<DamageCount> damage_counts(const PairList& pairs) const;
  /// Whether its bonds break in part (a flat joint's elements): then pair_damage says how far.
  virtual bool breaks_in_part() const { return false; }
  /// The share of pair q's bond that has broken, in [0, 1]; negative for a pair without one.
  virtual double pair_damage(const PairList& pairs, std::size_t q) const;
};

using ContactLawPtr = std::shared_ptr<const ContactLaw>;

}  // namespace tbmdem::dem

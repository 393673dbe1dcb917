#pragma once
// Flat lists of interacting pairs (structure of arrays) and the per-particle
// gather slots. Pairs are sorted by (i, j), i < j; their state (bonded flag, L0,
// tangential spring u_t, and the rotation state of moment-carrying bonds) survives
// every neighbour rebuild.

#include <cstdint>
#include <vector>

namespace tbmdem::dem {

/// Reasons a bond breaks (paper eqs. 14–15).
enum class BreakMode : std::uint8_t { None = 0, Tension = 1, Shear = 2 };

/// Values of PairList::bonded.
inline constexpr std::uint8_t kUnbonded = 0, kBonded = 1, kHeld = 2;

/// Fixed block size for every parallel pass over pairs: block boundaries never
/// depend on the thread count, which keeps results bitwise identical.
inline constexpr std::size_t kPairBlock = 1024;

/// Particles gathered together (one SIMD group of lanes) that share a slot count.
inline constexpr std::size_t kGatherGroup = 8;

/// Particle–particle pairs.
struct PairList {
  std::vector<std::uint32_t> i, j;   ///< particle slots, i < j
  /// kBonded while the bond is intact; kHeld for a pair the law holds by its own state
  /// without a bond (a flat joint whose elements all broke): listed however far apart,
  /// like a bond, but counted as none; kUnbonded otherwise.
  std::vector<std::uint8_t> bonded;
  /// 1 for a bond created at the current positions: its first step adds no
  /// tangential increment (the velocity v(n−½) moved the spheres before it existed).
  std::vector<std::uint8_t> fresh;
  std::vector<std::uint8_t> broke;    ///< BreakMode set by this step's force pass
  std::vector<double> rest_length;    ///< L0 of a bond, m (centre distance at bonding)
  std::vector<double> utx, uty, utz;  ///< tangential relative displacement of j's surface w.r.t. i's, m
  /// Set once from the law (ContactLaw::carries_moments): only then are the rotation
  /// state and the moments below sized (state n, moments n + 1); otherwise empty.
  bool rotational = false;
  std::vector<double> twist;                ///< relative rotation of j w.r.t. i about n, rad
  std::vector<double> bendx, bendy, bendz;  ///< relative rotation of j w.r.t. i normal to n (bending), rad
  /// State a law keeps per pair beyond the above (ContactLaw::pair_state_layout, set once
  /// from the law): pair q's doubles at [q·law_doubles, (q+1)·law_doubles) of law_state,
  /// its bytes at [q·law_bytes, (q+1)·law_bytes) of law_flags. Zero for the other laws.
  std::uint32_t law_doubles = 0, law_bytes = 0;
  std::vector<double> law_state;
  std::vector<std::uint8_t> law_flags;
  std::vector<double> stiffness;            ///< k_n for the pair's current state, N/m (ContactLaw::update_constants)
  std::vector<double> damping;              ///< damping coefficient, N·s/m (ContactLaw::update_constants)
  // Per-step results; one extra zero entry at index size() is the target of padded slots.
  std::vector<double> fx, fy, fz;  ///< force on i, N (−F on j)
  std::vector<double> sx, sy, sz;  ///< torque lever: torque on i = r_i·S, on j = r_j·S, N
  std::vector<double> mx, my, mz;  ///< bond moment on i, N·m (−M on j); rotational lists only
  // Gather slots: slots_per_particle entries per particle, each (pair << 1) | side,
  // side = 1 when the particle is the pair's j. Unused slots point at the zero entry.
  std::uint32_t slots_per_particle = 0;
  std::vector<std::uint32_t> slot;
  /// Per group of kGatherGroup consecutive particles, the most slots any of them
  /// uses: the gather stops there, since the rest of the group's slots are padding
  /// (adding their +0.0 changes no sum, so the result is the same bits).
  std::vector<std::uint32_t> group_slots;

  std::size_t size() const { return i.size(); }
  std::size_t blocks() const { return (size() + kPairBlock - 1) / kPairBlock; }
  /// Resizes the state arrays to n pairs and the result arrays to n + 1.
  void resize(std::size_t n);
  /// Only what survives a rebuild: i, j, bonded, fresh, rest_length, u_t, rotation, law state.
  void resize_state(std::size_t n);
  /// Only what is recomputed: constants, break flags, forces (zeroed, n + 1).
  void resize_results(std::size_t n);
  /// Moves the recomputed arrays (their storage, not their meaning) from `other`.
  void take_results(PairList& other);
  /// Copies pair `from` of `source`'s persistent state (bonded .. law state, not i, j)
  /// into pair `to`, or resets it (an unbonded new pair) when `from` is negative.
  void copy_state(std::size_t to, const PairList& source, std::int64_t from);
  /// The persistent per-pair double arrays (rest_length, u_t, rotation if any).
  std::vector<std::vector<double>*> state_arrays();
  /// The same layout of law state (strides), for a list built beside this one.
  void copy_layout(const PairList& other) {
    rotational = other.rotational;
    law_doubles = other.law_doubles;
    law_bytes = other.law_bytes;
  }
  std::size_t bytes() const;
};

/// Particle–boundary pairs (walls, platens, the disc cutter). Sorted by
/// (particle, boundary).
struct BoundaryPairList {
  std::vector<std::uint32_t> particle;
  std::vector<std::uint16_t> boundary;
  std::vector<double> utx, uty, utz;  ///< tangential displacement of the boundary surface w.r.t. the sphere's, m
  std::vector<double> fx, fy, fz;     ///< force on the particle, N
  std::vector<double> tx, ty, tz;     ///< torque on the particle, N·m
  std::vector<double> cx, cy, cz;     ///< contact point, m
  std::vector<double> power;          ///< boundary power into the particle this step, W

  std::size_t size() const { return particle.size(); }
  void resize(std::size_t n);
  std::size_t bytes() const;
};

}  // namespace tbmdem::dem

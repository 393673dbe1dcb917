#pragma once
// The flat joint (Potyondy 2012, "A flat-jointed bonded-particle material for hard
// rock", ARMA 12-501; PFC's flat-joint model): every pair installed by the assembly's
// bond range gets a notional interface disc of radius R = λ_F·r_min in the contact
// plane, split into N_r × N_α elements (flat_joint_interface.hpp). Each element has
// its own state and forces; the pair's force and moment are their sums, so a joint
// with some elements broken still carries compression and bending through the rest.
//
// Kinematics. The interface normal is the centre line n. The pair keeps its relative
// rotation θ (bending θ_b ⊥ n and twist θ_t about n, as the parallel bond does) and a
// frame vector e1 ⊥ n carried like u_t (e2 = n × e1). Element k at centroid
// ρ_k = x_k e1 + y_k e2 (m) opens by
//   u_k = (d − L0) + n·(θ_b × ρ_k)                  (m, + opening; L0 = d at installation)
// and shears by s_k, the relative tangential displacement at ρ_k (j w.r.t. i),
// advanced by (v_t + ω_n n × ρ_k)·Δt and kept in (e1, e2) components.
// Stiffness per unit area k̂_n = E_c/L0, k̂_s = (k_s/k_n)·k̂_n (the κ = k_n/k_s is
// 1/stiffness_ratio); element k has area A_k, k_n,k = k̂_n A_k, k_s,k = k̂_s A_k.
//
// Element states and forces on sphere i (tension positive):
//   bonded    F_n,k = k_n,k u_k, F_s,k = k_s,k s_k; breaks in tension when
//             σ_k = F_n,k/A_k ≥ σ_b, else in shear when |F_s,k|/A_k ≥ c − σ_k tan φ_b
//             (PFC's Mohr–Coulomb envelope with cohesion c and friction angle φ_b);
//   unbonded  (installed unbonded, or broken) compression only, F_n,k = min(k_n,k (u_k + g), 0),
//             |F_s,k| ≤ μ|F_n,k| (Coulomb slip rescales s_k); g the joint's initial gap
//             (installed unbonded: max(d − r_i − r_j, 0), the gapped joints; broken: 0).
// Pair: F = Σ F_n,k n + Σ F_s,k,   M = Σ ρ_k × (F_n,k n + F_s,k)  (bending and twist
// both from the elements), plus the normal viscous damping on the whole pair.
// An element that breaks keeps this step's forces; its stored energy less what the
// broken element keeps (compression, shear capped at friction) is released.
//
// Pair states (PairList::bonded): bonded while any element is bonded; held (kHeld) once
// none is (a crack is recorded when the last one breaks) or when installed unbonded;
// a held joint whose every element has opened by more than r_min/2 beyond its gap
// becomes a plain Coulomb contact (the pieces have separated). Pairs that were never
// installed are Coulomb contacts (coulomb_contact.hpp).
//
// Deviations from PFC: the interface normal is the centre line (PFC averages the two
// pieces' face normals); the frame and the element shears are carried like u_t
// (projected on the new contact plane), not rotated by the pieces' mean spin.

#include <cstdint>
#include <string>

#include "tbmdem/engine/run_identity.hpp"
#include "tbmdem/laws/law_registry.hpp"

namespace tbmdem::dem {

/// What an element of a flat joint is (its byte in PairList::law_flags, low bits).
enum class JointElement : std::uint8_t { None = 0, Bonded = 1, Unbonded = 2, BrokenTension = 3, BrokenShear = 4 };
/// Set in an element's byte while it slipped at its friction limit in the last step.
inline constexpr std::uint8_t kJointElementSlipping = 0x10;
inline constexpr std::uint8_t kJointElementStateMask = 0x0f;

/// A flat joint's parameters (the bonded interface).
struct FlatJoint {
  double youngs_modulus = 0.0;        ///< E_c, Pa: k̂_n = E_c/L0
  double stiffness_ratio = 0.0;       ///< k_s/k_n, in [0, 1]
  double tensile_strength = 0.0;      ///< σ_b, Pa (> 0)
  double shear_strength = 0.0;        ///< cohesion c, Pa (> 0)
  double friction_coefficient = 0.0;  ///< tan φ_b, ≥ 0
  double radius_factor = 1.0;         ///< λ_F: interface radius R = λ_F·r_min, in [0.1, 2]
  double elements_radial = 1.0;       ///< N_r, an integer in [1, 3]
  double elements_around = 4.0;       ///< N_α, an integer in [3, 8]
  double bonded_fraction = 1.0;       ///< φ_B: share of the joints installed bonded, in [0, 1]

  void validate(const std::string& prefix) const;
  /// Its parameters under the law table's keys (ContactLaw::identity).
  void describe(RunIdentity& id) const;
};

/// Per-pair law state of a flat joint with `elements` elements: doubles
/// [e1 x, y, z, gap g (m), s_k along e1 (m) × elements, s_k along e2 × elements] and
/// one byte per element.
inline constexpr std::uint32_t flat_joint_doubles(int elements) { return 4 + 2 * std::uint32_t(elements); }

/// "flat-joint": its parameter table and factory.
const LawDescriptor& flat_joint_law();

}  // namespace tbmdem::dem

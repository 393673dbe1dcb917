#pragma once
// A moment-carrying bond (parallel bond, Potyondy & Cundall 2004, "A bonded-particle
// model for rock", IJRMMS 41): a cylinder of cement of radius R = λ·r_min between
// the spheres. Besides the force springs of the paper's bond (eqs. 12–13, with the
// area A = π R² of the cement) it resists the relative rotation θ of the spheres:
//   bending  M_b = k_n/A·I·θ_b = E_c·I/L0·θ_b,          I = π R⁴/4
//   twisting M_t = k_t/A·J·θ_t = (k_t/k_n)·E_c·J/L0·θ_t, J = π R⁴/2
// (θ_b the part of θ normal to the centre line, θ_t the part along it). It breaks,
// replacing eqs. 14–15, when the largest stresses on its cross-section reach the
// strengths:
//   tension  σ = F_n/A + β·|M_b|·R/I ≥ σ_b        (F_n tension positive)
//   shear    τ = |F_t|/A + β·|M_t|·R/J ≥ τ_b + tan φ_b·σ_c,  σ_c = max(−F_n, 0)/A
// (the Mohr–Coulomb term as in mohr_coulomb_bond.hpp; tan φ_b = 0, β = 1 is PFC's
// parallel bond; β in [0, 1] is PFC5's moment-contribution factor: β = 0 lets the
// bond resist rotation without the moment loading its strength). The paper's law caps UCS/BTS near 6: a bond breaks
// only when its two spheres separate or slide, and the bending a column of spheres carries under compression is free. λ
// = 1 with no rotation is the paper's bond exactly.

#include <cmath>
#include <cstdint>
#include <string>

#include "tbmdem/engine/pair_kinematics.hpp"
#include "tbmdem/engine/pair_list.hpp"
#include "tbmdem/engine/run_identity.hpp"
#include "tbmdem/laws/contact_kernel.hpp"
#include "tbmdem/laws/law_registry.hpp"

namespace tbmdem::dem {

struct ParallelBond {
  static constexpr bool kCarriesMoment = true;

  double youngs_modulus = 0.0;        ///< E_c, Pa: k_n = E_c·A/L0
  double stiffness_ratio = 0.0;       ///< k_t/k_n, in [0, 1]
  double tensile_strength = 0.0;      ///< σ_b, Pa (> 0)
  double shear_strength = 0.0;        ///< τ_b, Pa (> 0)
  double friction_coefficient = 0.0;  ///< tan φ_b, ≥ 0
  double radius_factor = 1.0;         ///< λ: bond radius R = λ·r_min, in [0.1, 2]
  double moment_factor = 1.0;         ///< β: share of the moments' stresses in the strength test, in [0, 1]

  void validate(const std::string& prefix) const;
  /// Its parameters under the law tables' keys (ContactLaw::identity).
  void describe(RunIdentity& id) const;

  /// Bending stiffness k_b = k_n·R²/4 (= E_c·I/L0), N·m/rad, from the bond's k_n (N/m)
  /// and radius R (m).
  static double bending_stiffness(double normal_stiffness, double radius) {
    return 0.25 * normal_stiffness * radius * radius;
  }
  /// Twisting stiffness k_t·R²/2 (= (k_t/k_n)·E_c·J/L0), N·m/rad.
  static double twisting_stiffness(double tangential_stiffness, double radius) {
    return 0.5 * tangential_stiffness * radius * radius;
  }

  /// normal_force tension positive, N; tangential_force_squared N²; bending_moment_squared
  /// (N·m)²; twisting_moment |M_t|, N·m; radius R, m.
  std::uint8_t failure(double normal_force, double tangential_force_squared, double bending_moment_squared,
                       double twisting_moment, double radius) const {
    const double area = kPi * radius * radius;
    const double inertia = 0.25 * area * radius * radius;  // I = π R⁴/4, m⁴; J = 2I
    const double sigma = normal_force / area + moment_factor * std::sqrt(bending_moment_squared) * radius / inertia;
    const double tau =
        std::sqrt(tangential_force_squared) / area + moment_factor * twisting_moment * radius / (2.0 * inertia);
    const double compression = normal_force < 0.0 ? -normal_force / area : 0.0;
    const bool tension = sigma >= tensile_strength;
    const bool shear = tau >= shear_strength + friction_coefficient * compression;
    return tension ? std::uint8_t(BreakMode::Tension) : (shear ? std::uint8_t(BreakMode::Shear) : 0);
  }
};

/// Moment-carrying (parallel) bonds, then Coulomb contacts.
using ParallelBondKernel = ContactKernel<ParallelBond>;
/// Moment-carrying (parallel) bonds, then Coulomb contacts that resist rolling.
using RollingParallelBondKernel = ContactKernel<ParallelBond, true>;

/// Lowest β a calibration may give the parallel bond: below it the lab specimens are
/// damage-dominated (docs/studies/2026-12-12-parallel-bond/README.md). 0.6: at 0.5 the
/// paper-resolution fit met ν on its own packing (0.239) and gave ν 1.55 and 1.47
/// (E 12.7, 13.2 GPa) on two of three held-out ones (docs/calibration/README.md, run H);
/// β 0.6 is the lowest value with a sound ν on the packings tried at range 1.5.
inline constexpr double kLowestBondMomentFactor = 0.6;

/// "parallel-bond": its parameter table and factory (rolling_friction > 0 gives the
/// rolling kernel).
const LawDescriptor& parallel_bond_law();

}  // namespace tbmdem::dem

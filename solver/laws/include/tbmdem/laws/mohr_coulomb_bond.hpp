#pragma once
// A bond whose shear strength grows with the compression it carries (Mohr–Coulomb):
// R_t = (τ_b + tan φ_b·σ_c)·A, σ_c = max(−F_n, 0)/A the bond's compressive stress;
// tension as the paper's bond, R_n = σ_b·A (eq. 14). Stiffness as ElasticBrittleBond.
// The paper's plain law caps UCS/BTS near 6 (a UCS specimen fails by bonds
// breaking in shear and tension at low confinement); strength that rises with
// compression lets the UCS rise without the BTS, as in rock. tan φ_b = 0 is the
// plain law exactly.

#include <cstdint>
#include <string>

#include "tbmdem/engine/pair_list.hpp"
#include "tbmdem/engine/run_identity.hpp"
#include "tbmdem/laws/contact_kernel.hpp"
#include "tbmdem/laws/law_registry.hpp"

namespace tbmdem::dem {

struct MohrCoulombBond {
  double youngs_modulus = 0.0;        ///< E_c, Pa
  double stiffness_ratio = 0.0;       ///< k_t/k_n, in [0, 1]
  double tensile_strength = 0.0;      ///< σ_b, Pa
  double shear_strength = 0.0;        ///< τ_b (cohesion), Pa
  double friction_coefficient = 0.0;  ///< tan φ_b, ≥ 0

  void validate(const std::string& prefix) const;
  /// Its parameters under the law tables' keys (ContactLaw::identity).
  void describe(RunIdentity& id) const;

  /// normal_force tension-positive, N; tangential_force_squared N²; area m².
  std::uint8_t failure(double normal_force, double tangential_force_squared, double area) const {
    const double compression = normal_force < 0.0 ? -normal_force : 0.0;
    const double shear_limit = shear_strength * area + friction_coefficient * compression;
    const bool tension = normal_force >= tensile_strength * area;
    const bool shear = tangential_force_squared >= shear_limit * shear_limit;
    return tension ? std::uint8_t(BreakMode::Tension) : (shear ? std::uint8_t(BreakMode::Shear) : 0);
  }
};

/// Bonds with Mohr–Coulomb shear strength, then Coulomb contacts.
using MohrCoulombKernel = ContactKernel<MohrCoulombBond>;

/// "mohr-coulomb": its parameter table and factory.
const LawDescriptor& mohr_coulomb_law();

}  // namespace tbmdem::dem

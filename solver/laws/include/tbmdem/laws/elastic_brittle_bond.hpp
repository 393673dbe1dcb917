#pragma once
// Elastic-brittle bond (paper eqs. 12–15) with resolution-independent
// micro-parameters (DESIGN.md "Physics"): k_n = E_c·A/L0, k_t = (k_t/k_n)·k_n,
// R_n = σ_b·A, R_t = τ_b·A, A = π r_min².

#include <cstdint>
#include <string>

#include "tbmdem/engine/pair_list.hpp"
#include "tbmdem/engine/run_identity.hpp"
#include "tbmdem/laws/contact_kernel.hpp"
#include "tbmdem/laws/law_registry.hpp"

namespace tbmdem::dem {

struct ElasticBrittleBond {
  double youngs_modulus = 0.0;    ///< E_c, Pa (> 0)
  double stiffness_ratio = 0.0;   ///< k_t/k_n, in [0, 1]
  double tensile_strength = 0.0;  ///< σ_b, Pa (> 0): R_n = σ_b·A (eq. 14)
  double shear_strength = 0.0;    ///< τ_b, Pa (> 0): R_t = τ_b·A (eq. 15)

  /// Throws InputError naming `prefix`.field when a parameter is out of range.
  void validate(const std::string& prefix) const;
  /// Its parameters under the law tables' keys (ContactLaw::identity).
  void describe(RunIdentity& id) const;

  /// Failure test of eqs. 14–15: tension first (σ ≥ R_n), then shear (|τ| ≥ R_t).
  /// normal_force is tension-positive, N; tangential_force_squared |F_t|², N²; area m².
  std::uint8_t failure(double normal_force, double tangential_force_squared, double area) const {
    const double shear_limit = shear_strength * area;
    const bool tension = normal_force >= tensile_strength * area;
    const bool shear = tangential_force_squared >= shear_limit * shear_limit;
    return tension ? std::uint8_t(BreakMode::Tension) : (shear ? std::uint8_t(BreakMode::Shear) : 0);
  }
};

/// The paper's law: elastic-brittle bonds, then Coulomb contacts.
using ElasticBrittleKernel = ContactKernel<ElasticBrittleBond>;

/// The paper's law (eqs. 12–17) with contact damping. Validated on construction.
ContactLawPtr make_elastic_brittle_law(const ElasticBrittleBond& bond, const CoulombContact& contact,
                                       const NormalViscousDamping& damping);
/// "elastic-brittle": its parameter table and factory.
const LawDescriptor& elastic_brittle_law();

}  // namespace tbmdem::dem

#pragma once
// Unbonded contact (paper eqs. 16–17): compression only, F_n = −k_n·δ with
// δ = r_i + r_j − d > 0, tangential spring limited by Coulomb friction |F_t| ≤ μ|F_n|.
// k_n = E_c·A/(r_i + r_j), A = π r_min² (DESIGN.md).

#include <string>

#include "tbmdem/engine/run_identity.hpp"

namespace tbmdem::dem {

struct CoulombContact {
  double youngs_modulus = 0.0;   ///< E_c, Pa (> 0)
  double stiffness_ratio = 0.0;  ///< k_t/k_n, in [0, 1]
  double friction = 0.0;         ///< μ, ≥ 0
  /// μ_r, in [0, 1]: rolling resistance of the contact (laws whose pairs keep a rotation
  /// state, i.e. moment-carrying bonds; 0 elsewhere). Broken rock is angular: its grains
  /// do not roll like bearings. The elastic-plastic spring of Ai, Chen, Rotter & Ooi
  /// (2011, "Assessment of rolling resistance models in discrete element simulations",
  /// Powder Technology 206, model C without its damper): M_r = k_r θ_r with the relative
  /// rolling rotation θ_r (the part of ∫(ω_j − ω_i)dt normal to n), k_r = 2.25 k_n μ_r² R_r²,
  /// R_r = r_i r_j/(r_i + r_j), and |M_r| ≤ μ_r R_r |F_n|: it rolls at the limit moment.
  double rolling_friction = 0.0;

  void validate(const std::string& prefix) const;
  /// Its parameters under the law tables' keys (ContactLaw::identity).
  void describe(RunIdentity& id) const;
  /// R_r from r_min and r_i + r_j, m.
  static double rolling_radius(double contact_radius, double radius_sum) {
    return contact_radius * (radius_sum - contact_radius) / radius_sum;
  }
  /// k_r, N·m/rad, from the contact's k_n (N/m) and R_r (m).
  double rolling_stiffness(double normal_stiffness, double rolling_radius_m) const {
    return 2.25 * normal_stiffness * rolling_friction * rolling_friction * rolling_radius_m * rolling_radius_m;
  }
};

}  // namespace tbmdem::dem

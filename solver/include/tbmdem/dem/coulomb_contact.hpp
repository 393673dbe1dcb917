#pragma once
// Unbonded contact (paper eqs. 16–17): compression only, F_n = −k_n·δ with
// δ = r_i + r_j − d > 0, tangential spring limited by Coulomb friction |F_t| ≤ μ|F_n|.
// k_n = E_c·A/(r_i + r_j), A = π r_min² (DESIGN.md).

#include <string>

namespace tbmdem::dem {

struct CoulombContact {
  double youngs_modulus = 0.0;   ///< E_c, Pa (> 0)
  double stiffness_ratio = 0.0;  ///< k_t/k_n, in [0, 1]
  double friction = 0.0;         ///< μ, ≥ 0

  void validate(const std::string& prefix) const;
};

}  // namespace tbmdem::dem

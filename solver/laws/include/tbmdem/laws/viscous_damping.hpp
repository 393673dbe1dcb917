#pragma once
// Contact damping (paper §3.3): F_d = c_n·2·√(m_eff·k_n)·v_n along the normal,
// c_n a fraction of critical damping. Acts while a pair is bonded or touching;
// an unbonded contact's total normal force stays compressive (eq. 16).

#include <string>

#include "tbmdem/engine/run_identity.hpp"

namespace tbmdem::dem {

struct NormalViscousDamping {
  double ratio = 0.0;  ///< c_n, fraction of critical, in [0, 1]

  void validate(const std::string& prefix) const;
  /// Its parameters under the law tables' keys (ContactLaw::identity).
  void describe(RunIdentity& id) const;
};

}  // namespace tbmdem::dem

#pragma once
// Estimate of the central-difference stability limit (DESIGN.md "Physics").
//
// Each pair p adds a stiffness block whose largest eigenvalue in mass-scaled
// coordinates is λ_p = max(k_n (1/m_i + 1/m_j), k_t (1/m_i + 1/m_j + a_i²/I_i + a_j²/I_j))
// (normal mode; tangential mode with both spins; a moment-carrying bond's bending
// and twisting modes join them, see pair_eigenvalue). By Cauchy–Schwarz,
// ω_max² ≤ max_i Σ_{p∋i} λ_p, which for equal spheres and normal springs is the
// Σ 2k/m rule. Then Δt_crit = 2/ω_max·(√(1+ζ²) − ζ) for damping ratio ζ.
// Every sphere is also assumed to touch as many partners of its own size as it has
// neighbours within 5 % of contact (at least one), and a boundary: an unbonded bed
// that packs tighter under load, or a free-flying sphere, still has a safe limit.

#include <memory>
#include <vector>

#include "tbmdem/engine/boundary.hpp"
#include "tbmdem/engine/contact_law.hpp"
#include "tbmdem/engine/pair_list.hpp"
#include "tbmdem/engine/particles.hpp"

namespace tbmdem::dem {

/// Largest stable Δt for the current pairs, s.
double estimate_critical_time_step(const ParticleArrays& particles, const PairList& pairs, const ContactLaw& law,
                                   const BoundaryPairList& boundary_pairs,
                                   const std::vector<std::unique_ptr<Boundary>>& boundaries);

}  // namespace tbmdem::dem

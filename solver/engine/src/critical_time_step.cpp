#include "critical_time_step.hpp"

#include <algorithm>
#include <cmath>

namespace tbmdem::dem {

namespace {
constexpr double kNearGap = 0.05;  // gap, as a fraction of r_i + r_j, of a neighbour that counts as nearly touching

/// Largest eigenvalue of a pair's mass-scaled stiffness: normal mode, and the
/// tangential mode with both spins. A moment-carrying bond adds its twisting mode,
/// k_tw (1/I_i + 1/I_j), and bending, which shares the tangential mode's coordinates
/// (translation along e, spins about n × e): the block k_t g gᵀ + k_b h hᵀ with
/// g = (−1, 1, −a_i, −a_j), h = (0, 0, −1, 1) in mass-scaled form has the
/// eigenvalues of the 2×2 Gram matrix [[k_t g·g, √(k_t k_b) g·h], [·, k_b h·h]].
double pair_eigenvalue(const PairStiffness& k, double inv_mi, double inv_mj, double ai, double aj, double inv_Ii,
                       double inv_Ij) {
  const double normal = k.normal * (inv_mi + inv_mj);
  const double gg = inv_mi + inv_mj + ai * ai * inv_Ii + aj * aj * inv_Ij;
  const double tangential = k.tangential * gg;
  if (k.bending <= 0.0 && k.twisting <= 0.0) return std::max(normal, tangential);
  const double hh = inv_Ii + inv_Ij, gh = ai * inv_Ii - aj * inv_Ij;
  const double a = tangential, d = k.bending * hh, b2 = k.tangential * k.bending * gh * gh;
  const double bending = 0.5 * (a + d) + std::sqrt(0.25 * (a - d) * (a - d) + b2);
  return std::max({normal, bending, k.twisting * hh});
}
}  // namespace

double estimate_critical_time_step(const ParticleArrays& p, const PairList& pairs, const ContactLaw& law,
                                   const BoundaryPairList& bp,
                                   const std::vector<std::unique_ptr<Boundary>>& boundaries) {
  const std::size_t n = p.size();
  std::vector<double> omega2(n, 0.0);
  std::vector<std::uint32_t> near(n, 0);  // listed neighbours closer than (1 + kNearGap)(r_i + r_j)
  for (std::size_t q = 0; q < pairs.size(); ++q) {
    const std::uint32_t i = pairs.i[q], j = pairs.j[q];
    const double ri = p.radius[i], rj = p.radius[j];
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    const bool bonded = pairs.bonded[q] != 0;
    if (d < (1.0 + kNearGap) * (ri + rj)) ++near[i], ++near[j];
    // Pairs merely listed (within the skin, not touching) do not count: the
    // estimate must not depend on the skin. Every sphere still gets the floor below.
    if (!bonded && d >= ri + rj) continue;
    const double length = bonded ? pairs.rest_length[q] : ri + rj;
    const double ai = std::max(d, ri + rj) * ri / (ri + rj), aj = std::max(d, ri + rj) * rj / (ri + rj);
    const double lam = pair_eigenvalue(law.stiffness(std::min(ri, rj), length, bonded), 1.0 / p.mass[i],
                                       1.0 / p.mass[j], ai, aj, p.inv_inertia[i], p.inv_inertia[j]);
    omega2[i] += lam;
    omega2[j] += lam;
  }
  for (std::size_t q = 0; q < bp.size(); ++q) {
    const std::uint32_t i = bp.particle[q];
    const double r = p.radius[i];
    const auto k = boundaries[bp.boundary[q]]->law().stiffness(r, r, false);
    omega2[i] += pair_eigenvalue(k, 1.0 / p.mass[i], 0.0, r, 0.0, p.inv_inertia[i], 0.0);
  }
  double zeta = law.damping_ratio();
  for (const auto& b : boundaries) zeta = std::max(zeta, b->law().damping_ratio());
  double w2_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = p.radius[i], inv_m = 1.0 / p.mass[i], inv_I = p.inv_inertia[i];
    // A loose sphere will touch the neighbours that are nearly touching it now (an
    // unbonded bed packs tighter under load), at least one of its own size, plus a boundary.
    const double partners = std::max<double>(1.0, near[i]);
    double floor = partners * pair_eigenvalue(law.stiffness(r, 2.0 * r, false), inv_m, inv_m, r, r, inv_I, inv_I);
    for (const auto& b : boundaries)
      floor +=
          pair_eigenvalue(b->law().stiffness(r, r, false), inv_m, 0.0, r, 0.0, inv_I, 0.0) / double(boundaries.size());
    w2_max = std::max(w2_max, std::max(omega2[i], floor));
  }
  if (!(w2_max > 0.0)) return INFINITY;
  return 2.0 / std::sqrt(w2_max) * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

}  // namespace tbmdem::dem

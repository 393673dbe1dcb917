#pragma once
// Builds the PairInput of a sphere pair from the particle arrays. Inlined into the
// vectorized pair pass; the same function serves tests and the breakage stage.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "tbmdem/engine/pair_kinematics.hpp"
#include "tbmdem/engine/particles.hpp"

namespace tbmdem::dem {

inline constexpr double kCoincidentDistance = 1e-300;  // m

/// Raw, non-aliasing pointers into ParticleArrays for the hot loops.
struct ParticleView {
  const double* __restrict x;
  const double* __restrict y;
  const double* __restrict z;
  const double* __restrict vx;
  const double* __restrict vy;
  const double* __restrict vz;
  const double* __restrict wx;
  const double* __restrict wy;
  const double* __restrict wz;
  const double* __restrict radius;
  const double* __restrict mass;

  explicit ParticleView(const ParticleArrays& p)
      : x(p.x.data()),
        y(p.y.data()),
        z(p.z.data()),
        vx(p.vx.data()),
        vy(p.vy.data()),
        vz(p.vz.data()),
        wx(p.wx.data()),
        wy(p.wy.data()),
        wz(p.wz.data()),
        radius(p.radius.data()),
        mass(p.mass.data()) {}
};

/// Contact point splits the centre line in the ratio of the radii: arms
/// a_i = d·r_i/(r_i+r_j), a_j = d·r_j/(r_i+r_j). Relative surface velocity
/// v_j − v_i − (a_i ω_i + a_j ω_j) × n; relative spin ω_j − ω_i.
inline PairInput sphere_pair_input(const ParticleView& p, std::uint32_t i, std::uint32_t j) {
  PairInput in;
  const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
  const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
  // Coincident centres have no normal: n = 0 (dx = 0), no division by zero.
  const double inv_d = 1.0 / std::max(d, kCoincidentDistance);
  in.nx = dx * inv_d;
  in.ny = dy * inv_d;
  in.nz = dz * inv_d;
  in.distance = d;
  const double ri = p.radius[i], rj = p.radius[j];
  in.radius_sum = ri + rj;
  in.contact_radius = std::min(ri, rj);
  const double lever = d / in.radius_sum;
  const double ai = lever * ri, aj = lever * rj;
  const double sx = ai * p.wx[i] + aj * p.wx[j];
  const double sy = ai * p.wy[i] + aj * p.wy[j];
  const double sz = ai * p.wz[i] + aj * p.wz[j];
  in.rvx = p.vx[j] - p.vx[i] - (sy * in.nz - sz * in.ny);
  in.rvy = p.vy[j] - p.vy[i] - (sz * in.nx - sx * in.nz);
  in.rvz = p.vz[j] - p.vz[i] - (sx * in.ny - sy * in.nx);
  const double mi = p.mass[i], mj = p.mass[j];
  in.mass_eff = mi * mj / (mi + mj);
  in.rwx = p.wx[j] - p.wx[i];
  in.rwy = p.wy[j] - p.wy[i];
  in.rwz = p.wz[j] - p.wz[i];
  return in;
}

}  // namespace tbmdem::dem

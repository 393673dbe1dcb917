#pragma once
// The paper's contact model as one inlined, branch-free kernel, composed from its
// pieces (STYLE.md, MercuryDPM): a Bond (elastic-brittle, eqs. 12–15) while the
// pair is bonded, a CoulombContact (eqs. 16–17) once it is not, NormalViscousDamping
// throughout. Bond = NoBond gives a frictional contact law (walls, cutter, sand).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>

#include "tbmdem/dem/coulomb_contact.hpp"
#include "tbmdem/dem/elastic_brittle_bond.hpp"
#include "tbmdem/dem/mohr_coulomb_bond.hpp"
#include "tbmdem/dem/pair_kinematics.hpp"
#include "tbmdem/dem/viscous_damping.hpp"

namespace tbmdem::dem {

/// Placeholder bond for laws whose pairs never bond.
struct NoBond {
  double youngs_modulus = 1.0;
  double stiffness_ratio = 0.0;
  void validate(const std::string&) const {}
  std::uint8_t failure(double, double, double) const { return 0; }  // never bonded
};

// Floors that keep every division defined, so the kernel has no branches to
// guard them (selects only) and the pair loop vectorizes. Far below any physical value.
inline constexpr double kTinySquare = 1e-200;  // m²
inline constexpr double kTinyForce = 1e-200;   // N

template <class Bond>
struct ContactKernel {
  static constexpr bool kCanBond = !std::is_same_v<Bond, NoBond>;

  Bond bond{};
  CoulombContact contact{};
  NormalViscousDamping damping{};

  void validate(const std::string& prefix) const {
    if constexpr (kCanBond) bond.validate(prefix + "bond.");
    contact.validate(prefix + "contact.");
    damping.validate(prefix + "damping.");
  }

  PairStiffness stiffness(double contact_radius, double length, bool bonded) const {
    const double area = kPi * contact_radius * contact_radius;
    const bool b = kCanBond && bonded;
    const double kn = (b ? bond.youngs_modulus : contact.youngs_modulus) * area / length;
    return {kn, (b ? bond.stiffness_ratio : contact.stiffness_ratio) * kn};
  }

  /// k_n = E_c·A/L (L = L0 bonded, r_i + r_j otherwise), c = c_n·2√(m_eff k_n).
  PairConstants constants(double contact_radius, double radius_sum, double rest_length, bool bonded,
                          double mass_eff) const {
    const double kn = stiffness(contact_radius, kCanBond && bonded ? rest_length : radius_sum, bonded).normal;
    return {kn, damping.ratio * 2.0 * std::sqrt(mass_eff * kn)};
  }

  /// Force on i for one pair at step n; advances the tangential spring (ux, uy, uz)
  /// by the relative surface velocity v(n−½) times dt (the motion from x(n−1) to
  /// x(n); the pass gives dt = 0 on a bond's first step). Written without branches
  /// so that the pair loop vectorizes.
  template <bool Energy>
  inline void respond(const PairInput& in, const PairConstants& k, std::uint8_t bonded_flag, double rest_length,
                      double& ux, double& uy, double& uz, double dt, PairResponse& out) const {
    const bool bonded = kCanBond && bonded_flag != 0;
    const double area = kPi * in.contact_radius * in.contact_radius;
    const double length = bonded ? rest_length : in.radius_sum;
    const double kn = k.normal_stiffness;
    const double kt = (bonded ? bond.stiffness_ratio : contact.stiffness_ratio) * kn;
    const double stretch = in.distance - length;  // bond: elongation (+ tension); contact: −overlap δ
    const bool touching = bonded || stretch < 0.0;

    // Keep u_t in the current tangent plane: project, then restore its length
    // (the pair rotated; the spring rotates with it).
    const double u_n = ux * in.nx + uy * in.ny + uz * in.nz;
    double px = ux - u_n * in.nx, py = uy - u_n * in.ny, pz = uz - u_n * in.nz;
    const double old2 = ux * ux + uy * uy + uz * uz;
    const double new2 = px * px + py * py + pz * pz;
    const double keep = new2 > 0.0 ? std::sqrt(old2 / std::max(new2, kTinySquare)) : 1.0;
    // Advance by the tangential relative velocity at the contact point (spins included).
    const double v_n = in.rvx * in.nx + in.rvy * in.ny + in.rvz * in.nz;
    px = touching ? px * keep + (in.rvx - v_n * in.nx) * dt : 0.0;
    py = touching ? py * keep + (in.rvy - v_n * in.ny) * dt : 0.0;
    pz = touching ? pz * keep + (in.rvz - v_n * in.nz) * dt : 0.0;

    // Elastic forces: eq. 12 (bond, tension positive) or eq. 16 (contact, compression only).
    const double f_elastic = bonded ? kn * stretch : std::min(kn * stretch, 0.0);
    double ftx = kt * px, fty = kt * py, ftz = kt * pz;
    const double ft2 = ftx * ftx + fty * fty + ftz * ftz;

    // Coulomb limit of an unbonded contact (eq. 17): slip rescales u_t.
    const double limit = contact.friction * -f_elastic;  // ≥ 0 while touching
    const bool slipping = !bonded && ft2 > limit * limit;
    const double scale = slipping ? limit / std::max(std::sqrt(ft2), kTinyForce) : 1.0;
    // Energy the slip dissipates: the Coulomb force μN = k_t|u_slipped| times the slip
    // |u_trial| − |u_slipped|. (Not ½k_t(|u_trial|² − |u_slipped|²): that books the
    // ½k_t·slip² of a spring never stretched as lost, all of the trial at μ = 0.)
    const double u2_trial = px * px + py * py + pz * pz;
    px *= scale;
    py *= scale;
    pz *= scale;
    ftx *= scale;
    fty *= scale;
    ftz *= scale;
    out.slip_energy = slipping ? kt * u2_trial * scale * (1.0 - scale) : 0.0;

    // Bond failure (eqs. 14–15) on this step's forces; applied by the breakage stage.
    out.broke = bonded ? bond.failure(f_elastic, ft2, area) : std::uint8_t(0);

    // Normal contact damping; an unbonded contact never pulls (eq. 16).
    const double f_damped = f_elastic + (touching ? k.damping_coefficient * v_n : 0.0);
    const double f_normal = bonded ? f_damped : std::min(f_damped, 0.0);
    out.damping_power = (f_normal - f_elastic) * v_n;

    out.fx = f_normal * in.nx + ftx;
    out.fy = f_normal * in.ny + fty;
    out.fz = f_normal * in.nz + ftz;
    out.ftx = ftx;
    out.fty = fty;
    out.ftz = ftz;
    ux = px;
    uy = py;
    uz = pz;
    if constexpr (Energy) {
      const double kt_part = 0.5 * kt * (px * px + py * py + pz * pz);
      out.elastic_energy = touching ? 0.5 * kn * stretch * stretch + kt_part : 0.0;
    } else {
      out.elastic_energy = 0.0;
    }
  }
};

/// The paper's law: elastic-brittle bonds, then Coulomb contacts.
using ElasticBrittleKernel = ContactKernel<ElasticBrittleBond>;
/// Bonds with Mohr–Coulomb shear strength, then Coulomb contacts.
using MohrCoulombKernel = ContactKernel<MohrCoulombBond>;
/// Unbonded frictional contact only (boundaries, granular beds).
using FrictionalContactKernel = ContactKernel<NoBond>;

}  // namespace tbmdem::dem

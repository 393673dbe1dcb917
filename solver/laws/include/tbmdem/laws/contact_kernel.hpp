#pragma once
// The paper's contact model as one inlined, branch-free kernel, composed from its
// pieces (STYLE.md, MercuryDPM): a Bond while the pair is bonded, a CoulombContact
// (eqs. 16–17) once it is not, NormalViscousDamping throughout. It names no law: a
// law's file supplies the Bond (its stiffness fields, failure test and validate) and
// instantiates the kernel with it. Bond = NoBond gives a frictional contact law
// (walls, cutter, sand). A Bond with kCarriesMoment (a moment-carrying bond) also
// resists the relative rotation of its spheres; the kernel then keeps the rotation
// state and returns the moment.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>

#include "tbmdem/engine/pair_kinematics.hpp"
#include "tbmdem/engine/run_identity.hpp"
#include "tbmdem/laws/coulomb_contact.hpp"
#include "tbmdem/laws/viscous_damping.hpp"

namespace tbmdem::dem {

/// Placeholder bond for laws whose pairs never bond.
struct NoBond {
  double youngs_modulus = 1.0;
  double stiffness_ratio = 0.0;
  void validate(const std::string&) const {}
  void describe(RunIdentity&) const {}
  std::uint8_t failure(double, double, double) const { return 0; }  // never bonded
};

// Floors that keep every division defined, so the kernel has no branches to
// guard them (selects only) and the pair loop vectorizes. Far below any physical value.
inline constexpr double kTinySquare = 1e-200;  // m²
inline constexpr double kTinyForce = 1e-200;   // N

/// Whether a Bond type carries moments (declares kCarriesMoment = true).
template <class Bond>
constexpr bool carries_moment() {
  if constexpr (requires { Bond::kCarriesMoment; }) return Bond::kCarriesMoment;
  return false;
}

/// Carries a tangential state vector (x, y, z) of a pair along with it: projects it
/// on the current tangent plane and restores its length (the pair rotated, the
/// state rotates with it), then adds the tangential part of the rate (rx, ry, rz)
/// times dt; zero when not `active`. Returns the rate's normal component.
inline double advance_tangential(const PairInput& in, double rx, double ry, double rz, bool active, double dt,
                                 double& x, double& y, double& z) {
  const double s_n = x * in.nx + y * in.ny + z * in.nz;
  const double px = x - s_n * in.nx, py = y - s_n * in.ny, pz = z - s_n * in.nz;
  const double old2 = x * x + y * y + z * z;
  const double new2 = px * px + py * py + pz * pz;
  const double keep = new2 > 0.0 ? std::sqrt(old2 / std::max(new2, kTinySquare)) : 1.0;
  const double r_n = rx * in.nx + ry * in.ny + rz * in.nz;
  x = active ? px * keep + (rx - r_n * in.nx) * dt : 0.0;
  y = active ? py * keep + (ry - r_n * in.ny) * dt : 0.0;
  z = active ? pz * keep + (rz - r_n * in.nz) * dt : 0.0;
  return r_n;
}

/// `Rolling`: unbonded contacts resist rolling (CoulombContact::rolling_friction), for a
/// Bond that carries moments (its pairs keep the rotation state). A separate
/// instantiation, so that a law without rolling resistance runs the very same code, to
/// the last bit, as before it existed.
template <class Bond, bool Rolling = false>
struct ContactKernel {
  static constexpr bool kCanBond = !std::is_same_v<Bond, NoBond>;
  static constexpr bool kCarriesMoment = carries_moment<Bond>();
  static constexpr bool kRollingResistance = Rolling && kCarriesMoment;

  Bond bond{};
  CoulombContact contact{};
  NormalViscousDamping damping{};

  void validate(const std::string& prefix) const {
    if constexpr (kCanBond) bond.validate(prefix + "bond.");
    contact.validate(prefix + "contact.");
    damping.validate(prefix + "damping.");
  }
  /// The parameters of its pieces, under the law tables' keys (ContactLaw::identity).
  void describe(RunIdentity& id) const {
    bond.describe(id);
    if constexpr (kCarriesMoment) id.add("rolling_resistance", kRollingResistance);
    contact.describe(id);
    damping.describe(id);
  }

  /// Radius of the area A = π R² a pair's springs and strengths act on, m: r_min,
  /// or λ·r_min for a bond with a radius factor.
  double area_radius(double contact_radius, bool bonded) const {
    if constexpr (kCarriesMoment) return bonded ? bond.radius_factor * contact_radius : contact_radius;
    return contact_radius;
  }

  PairStiffness stiffness(double contact_radius, double length, bool bonded) const {
    const bool b = kCanBond && bonded;
    const double radius = area_radius(contact_radius, b);
    const double area = kPi * radius * radius;
    const double kn = (b ? bond.youngs_modulus : contact.youngs_modulus) * area / length;
    const double kt = (b ? bond.stiffness_ratio : contact.stiffness_ratio) * kn;
    if constexpr (kCarriesMoment) {
      if (b) return {kn, kt, Bond::bending_stiffness(kn, radius), Bond::twisting_stiffness(kt, radius)};
      // An unbonded contact's rolling spring resists relative rotation like bending does.
      if constexpr (kRollingResistance)
        return {kn, kt, contact.rolling_stiffness(kn, CoulombContact::rolling_radius(contact_radius, length)), 0.0};
    }
    return {kn, kt};
  }

  /// k_n = E_c·A/L (L = L0 bonded, r_i + r_j otherwise), c = c_n·2√(m_eff k_n).
  PairConstants constants(double contact_radius, double radius_sum, double rest_length, bool bonded,
                          double mass_eff) const {
    const double kn = stiffness(contact_radius, kCanBond && bonded ? rest_length : radius_sum, bonded).normal;
    return {kn, damping.ratio * 2.0 * std::sqrt(mass_eff * kn)};
  }

  /// The bending and twisting moments of a pair, N·m (all zero for a law without moments).
  struct BondMoments {
    double bx = 0.0, by = 0.0, bz = 0.0, twist = 0.0;
  };

  /// Advances a moment-carrying pair's rotation state (bending θ_b in bx, by, bz, twist θ_t
  /// in `twist`) and returns its moments; a law without moments returns zeros.
  [[gnu::always_inline]] inline BondMoments moments(const PairInput& in, bool bonded, [[maybe_unused]] bool touching,
                                                    double kn, [[maybe_unused]] double kt,
                                                    [[maybe_unused]] double bond_radius,
                                                    [[maybe_unused]] double f_elastic, [[maybe_unused]] double dt,
                                                    double& twist, double& bx, double& by, double& bz) const {
    // A moment-carrying bond: bending θ_b follows the pair like u_t, twist θ_t is
    // about n; M on i = k_b·θ_b + k_tw·θ_t·n.
    // An unbonded contact of such a law with rolling friction keeps θ_b as its rolling
    // rotation θ_r: M_r = k_r θ_r, capped at μ_r R_r |F_n| (the cap rescales θ_r, as slip
    // rescales u_t).
    double mbx = 0.0, mby = 0.0, mbz = 0.0, mt = 0.0, kb = 0.0, ktw = 0.0;
    if constexpr (kCarriesMoment && !kRollingResistance) {
      const double w_n = advance_tangential(in, in.rwx, in.rwy, in.rwz, bonded, dt, bx, by, bz);
      twist = bonded ? twist + w_n * dt : 0.0;
      kb = Bond::bending_stiffness(kn, bond_radius);
      ktw = Bond::twisting_stiffness(kt, bond_radius);
      mbx = kb * bx;
      mby = kb * by;
      mbz = kb * bz;
      mt = ktw * twist;
    }
    if constexpr (kRollingResistance) {
      const bool rolling = !bonded && touching && contact.rolling_friction > 0.0;
      const double w_n = advance_tangential(in, in.rwx, in.rwy, in.rwz, bonded || rolling, dt, bx, by, bz);
      twist = bonded ? twist + w_n * dt : 0.0;
      const double r_r = CoulombContact::rolling_radius(in.contact_radius, in.radius_sum);
      kb = bonded ? Bond::bending_stiffness(kn, bond_radius) : contact.rolling_stiffness(kn, r_r);
      ktw = Bond::twisting_stiffness(kt, bond_radius);
      const double m2 = kb * kb * (bx * bx + by * by + bz * bz);
      const double m_limit = contact.rolling_friction * r_r * std::max(-f_elastic, 0.0);
      const bool capped = rolling && m2 > m_limit * m_limit;
      const double keep = capped ? m_limit / std::max(std::sqrt(m2), kTinyForce) : 1.0;
      bx *= keep;
      by *= keep;
      bz *= keep;
      mbx = kb * bx;
      mby = kb * by;
      mbz = kb * bz;
      mt = bonded ? ktw * twist : 0.0;
    }
    return {mbx, mby, mbz, mt};
  }

  /// Force on i for one pair at step n; advances the tangential spring (ux, uy, uz)
  /// by the relative surface velocity v(n−½) times dt (the motion from x(n−1) to
  /// x(n); the pass gives dt = 0 on a bond's first step). A moment-carrying bond
  /// also advances its relative rotation — twist θ_t about n and bending θ_b normal
  /// to it, rad — by (ω_j − ω_i)(n−½)·dt; other laws leave them untouched. Written
  /// without branches so that the pair loop vectorizes.
  template <bool Energy>
  inline void respond(const PairInput& in, const PairConstants& k, std::uint8_t bonded_flag, double rest_length,
                      double& ux, double& uy, double& uz, double& twist, double& bx, double& by, double& bz, double dt,
                      PairResponse& out) const {
    const bool bonded = kCanBond && bonded_flag != 0;
    const double bond_radius = area_radius(in.contact_radius, bonded);
    const double area = kPi * bond_radius * bond_radius;
    const double length = bonded ? rest_length : in.radius_sum;
    const double kn = k.normal_stiffness;
    const double kt = (bonded ? bond.stiffness_ratio : contact.stiffness_ratio) * kn;
    const double stretch = in.distance - length;  // bond: elongation (+ tension); contact: −overlap δ
    const bool touching = bonded || stretch < 0.0;

    // u_t follows the pair: kept in the current tangent plane, advanced by the
    // tangential relative velocity at the contact point (spins included).
    double px = ux, py = uy, pz = uz;
    const double v_n = advance_tangential(in, in.rvx, in.rvy, in.rvz, touching, dt, px, py, pz);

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

    const BondMoments m = moments(in, bonded, touching, kn, kt, bond_radius, f_elastic, dt, twist, bx, by, bz);
    const double mbx = m.bx, mby = m.by, mbz = m.bz, mt = m.twist;
    out.mx = mbx + mt * in.nx;
    out.my = mby + mt * in.ny;
    out.mz = mbz + mt * in.nz;

    // Bond failure (eqs. 14–15, or the moment bond's stresses) on this step's
    // forces; applied by the breakage stage.
    if constexpr (kCarriesMoment) {
      out.broke = bonded ? bond.failure(f_elastic, ft2, mbx * mbx + mby * mby + mbz * mbz, std::abs(mt), bond_radius)
                         : std::uint8_t(0);
    } else {
      out.broke = bonded ? bond.failure(f_elastic, ft2, area) : std::uint8_t(0);
    }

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
    out.elastic_energy = Energy ? stored_energy(in, kn, bonded_flag, rest_length, px, py, pz, twist, bx, by, bz) : 0.0;
  }

  /// Elastic energy a pair stores in its state after a step, J: ½k_n s² + ½k_t|u_t|²
  /// (+ ½k_b|θ_b|² + ½k_tw θ_t² for a moment-carrying bond) while bonded or touching.
  /// A function of the state alone, so that measuring it never changes a trajectory.
  double stored_energy(const PairInput& in, double kn, std::uint8_t bonded_flag, double rest_length, double ux,
                       double uy, double uz, double twist, double bx, double by, double bz) const {
    const bool bonded = kCanBond && bonded_flag != 0;
    const double kt = (bonded ? bond.stiffness_ratio : contact.stiffness_ratio) * kn;
    const double stretch = in.distance - (bonded ? rest_length : in.radius_sum);
    double springs = 0.5 * kt * (ux * ux + uy * uy + uz * uz);
    if constexpr (kRollingResistance) {
      const double radius = area_radius(in.contact_radius, bonded);
      const double kb =
          bonded ? Bond::bending_stiffness(kn, radius)
                 : contact.rolling_stiffness(kn, CoulombContact::rolling_radius(in.contact_radius, in.radius_sum));
      springs += 0.5 * kb * (bx * bx + by * by + bz * bz) + 0.5 * Bond::twisting_stiffness(kt, radius) * twist * twist;
    } else if constexpr (kCarriesMoment) {
      const double radius = area_radius(in.contact_radius, bonded);
      springs += 0.5 * Bond::bending_stiffness(kn, radius) * (bx * bx + by * by + bz * bz) +
                 0.5 * Bond::twisting_stiffness(kt, radius) * twist * twist;
    } else {
      (void)twist, (void)bx, (void)by, (void)bz;
    }
    return bonded || stretch < 0.0 ? 0.5 * kn * stretch * stretch + springs : 0.0;
  }
};

}  // namespace tbmdem::dem

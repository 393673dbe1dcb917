#include "tbmdem/laws/flat_joint.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "tbmdem/engine/pair_geometry.hpp"
#include "tbmdem/engine/pair_list.hpp"
#include "tbmdem/laws/flat_joint_interface.hpp"
#include "tbmdem/laws/frictional_contact.hpp"
#include "tbmdem/laws/law_parameters.hpp"
#include "tbmdem/models/fnv1a.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

namespace {

/// tan φ_b of the elements' Mohr–Coulomb envelope: 0 unless given; fitted in [0.05, 5].
LawParameterSpec joint_friction_row() {
  LawParameterSpec s = law_rows::bond_friction_coefficient(0.0);
  s.meaning = "friction coefficient of the bonded elements tan φ_b: shear strength c − σ tan φ_b";
  s.calibration = CalibrationRange{0.05, 5.0, true};
  return s;
}
LawParameterSpec interface_radius_row() {
  return law_rows::own_row("bond_radius_factor", "1", "interface radius over the smaller sphere's radius λ_F",
                           "radius_factor (interface radius / r_min)", 0.1, 2.0, 1.0, {0.3, 1.5, true});
}
LawParameterSpec uncalibrated(LawParameterSpec s) {
  s.calibration.reset();
  return s;
}
LawParameterSpec count_row(LawParameterSpec s) {
  s.whole = true;
  return uncalibrated(std::move(s));
}
LawParameterSpec radial_row() {
  return count_row(law_rows::own_row("joint_elements_radial", "1", "rings of elements of the interface N_r",
                                        "elements_radial (rings of elements)", FlatJointInterface::kMinRadial,
                                        FlatJointInterface::kMaxRadial, 1.0, {}));
}
LawParameterSpec around_row() {
  return count_row(law_rows::own_row("joint_elements_around", "1", "elements around each ring N_α",
                                        "elements_around (elements per ring)", FlatJointInterface::kMinAround,
                                        FlatJointInterface::kMaxAround, 4.0, {}));
}
LawParameterSpec bonded_fraction_row() {
  return uncalibrated(law_rows::own_row("bonded_fraction", "1", "share of the joints installed bonded φ_B",
                                        "bonded_fraction (share of joints bonded)", 0.0, 1.0, 1.0, {}));
}

// Layout of a pair's law state (flat_joint_doubles).
constexpr int kFrame = 0, kGap = 3, kShear = 4;

/// A unit vector normal to n: the axis least aligned with n, made normal to it.
void canonical_frame(const PairInput& in, double e1[3]) {
  const double ax = std::abs(in.nx), ay = std::abs(in.ny), az = std::abs(in.nz);
  double t[3] = {0.0, 0.0, 0.0};
  t[ax <= ay && ax <= az ? 0 : (ay <= az ? 1 : 2)] = 1.0;
  const double tn = t[0] * in.nx + t[1] * in.ny + t[2] * in.nz;
  double x = t[0] - tn * in.nx, y = t[1] - tn * in.ny, z = t[2] - tn * in.nz;
  const double len = std::sqrt(x * x + y * y + z * z);
  e1[0] = x / len, e1[1] = y / len, e1[2] = z / len;
}

/// Carries e1 onto the current contact plane (projected, renormalised), like u_t.
void carry_frame(const PairInput& in, double e1[3]) {
  const double en = e1[0] * in.nx + e1[1] * in.ny + e1[2] * in.nz;
  const double x = e1[0] - en * in.nx, y = e1[1] - en * in.ny, z = e1[2] - en * in.nz;
  const double len2 = x * x + y * y + z * z;
  if (!(len2 > 0.25)) {  // n turned by 60° or more within one step: start a frame afresh
    canonical_frame(in, e1);
    return;
  }
  const double inv = 1.0 / std::sqrt(len2);
  e1[0] = x * inv, e1[1] = y * inv, e1[2] = z * inv;
}

/// Uniform in [0, 1) from the pair's two sphere indices (its installation draw).
double pair_draw(std::uint32_t a, std::uint32_t b) {
  const std::uint32_t ids[2] = {std::min(a, b), std::max(a, b)};
  const std::uint64_t h = models::fnv1a_64(ids, sizeof ids, 0x666a5f696e7374ull);  // "fj_inst"
  return double(h >> 11) * 0x1.0p-53;
}

std::uint8_t state_of(std::uint8_t byte) { return byte & kJointElementStateMask; }

/// Elastic energy an element stores: ½k_n h² while bonded or touching (h = u + g) and
/// ½k_s|s|², J.
double element_energy(bool bonded, double kn, double ks, double h, double sa, double sb) {
  const double normal = bonded || h < 0.0 ? 0.5 * kn * h * h : 0.0;
  return normal + 0.5 * ks * (sa * sa + sb * sb);
}

/// What a joint's step tells the pass besides its forces.
struct JointOutcome {
  double breakage_energy = 0.0;  ///< J released by elements that broke
  std::uint8_t last_break = 0;   ///< BreakMode of the last element that broke this step
  bool any_bonded = false;       ///< an element is bonded after the step
  bool any_touching = false;     ///< a bonded element, or an unbonded one in compression
  bool separated = true;         ///< every element open by more than the release gap
};

/// The pair's geometry in the interface's frame.
struct InterfaceFrame {
  double e1[3], e2[3];
  double stretch;           ///< d − L0, m
  double open_a, open_b;    ///< (n × θ_b)·e1, ·e2: the opening's gradient across the disc, rad
  double slide_a, slide_b;  ///< v·e1, v·e2: tangential relative velocity at the centre, m/s
  double spin_n;            ///< ω_rel·n, rad/s
  double radius;            ///< R = λ_F r_min, m
};

}  // namespace

void FlatJoint::validate(const std::string& prefix) const {
  law_rows::check_bond_fields(*this, prefix);
  joint_friction_row().check(prefix, friction_coefficient);
  interface_radius_row().check(prefix, radius_factor);
  radial_row().check(prefix, elements_radial);
  around_row().check(prefix, elements_around);
  bonded_fraction_row().check(prefix, bonded_fraction);
}

void FlatJoint::describe(RunIdentity& id) const {
  law_rows::describe_bond_fields(*this, id);
  id.add("bond_friction_coefficient", friction_coefficient);
  id.add("bond_radius_factor", radius_factor);
  id.add("joint_elements_radial", elements_radial);
  id.add("joint_elements_around", elements_around);
  id.add("bonded_fraction", bonded_fraction);
}

namespace {

class FlatJointLaw final : public ContactLaw {
 public:
  FlatJointLaw(const FlatJoint& joint, const CoulombContact& contact, const NormalViscousDamping& damping)
      : joint_(joint),
        contacts_{NoBond{}, contact, damping},
        interface_(int(joint.elements_radial), int(joint.elements_around)),
        elements_(interface_.elements()),
        doubles_(flat_joint_doubles(elements_)) {}

  std::string name() const override { return "flat-joint"; }
  void validate(const std::string& prefix) const override {
    joint_.validate(prefix + "bond.");
    contacts_.validate(prefix);
  }
  RunIdentity identity() const override {
    RunIdentity id;
    id.add("law", name());
    contacts_.describe(id);  // contact and damping rows (NoBond adds none)
    joint_.describe(id);
    return id;
  }
  bool can_bond() const override { return true; }
  bool carries_moments() const override { return true; }
  double damping_ratio() const override { return contacts_.damping.ratio; }
  PairStateLayout pair_state_layout() const override { return {doubles_, std::uint32_t(elements_)}; }

  /// A joint: k_n = E_c π R²/L, k_s = (k_s/k_n) k_n, bending k_n R²/4 and twist k_s R²/2 (the
  /// whole disc's: no fewer elements are stiffer, so the time step stays safe). A contact: its own.
  PairStiffness stiffness(double contact_radius, double length, bool joint) const override {
    if (!joint) return contacts_.stiffness(contact_radius, length, false);
    const double radius = joint_.radius_factor * contact_radius;
    const double kn = joint_.youngs_modulus * kPi * radius * radius / length;
    const double ks = joint_.stiffness_ratio * kn;
    return {kn, ks, 0.25 * kn * radius * radius, 0.5 * ks * radius * radius};
  }

  void update_constants(const ParticleArrays& particles, PairList& pairs, std::size_t begin,
                        std::size_t end) const override {
    const auto& r = particles.radius;
    const auto& m = particles.mass;
    for (std::size_t q = begin; q < end; ++q) {
      const std::uint32_t i = pairs.i[q], j = pairs.j[q];
      const PairConstants k = constants(std::min(r[i], r[j]), r[i] + r[j], pairs.rest_length[q],
                                        installed(pairs, q), m[i] * m[j] / (m[i] + m[j]));
      pairs.stiffness[q] = k.normal_stiffness;
      pairs.damping[q] = k.damping_coefficient;
    }
  }

  double stored_energy(const ParticleArrays& particles, const PairList& pairs, std::size_t begin,
                       std::size_t end) const override {
    const ParticleView pv(particles);
    double energy = 0.0;
    for (std::size_t q = begin; q < end; ++q) {
      const PairInput in = sphere_pair_input(pv, pairs.i[q], pairs.j[q]);
      if (installed(pairs, q)) {
        const double bend[3] = {pairs.bendx[q], pairs.bendy[q], pairs.bendz[q]};
        energy += joint_energy(in, pairs.stiffness[q], pairs.rest_length[q], bend, state(pairs, q), flags(pairs, q));
      } else {
        energy += contacts_.stored_energy(in, pairs.stiffness[q], 0, 0.0, pairs.utx[q], pairs.uty[q], pairs.utz[q],
                                          0.0, 0.0, 0.0, 0.0);
      }
    }
    return energy;
  }

  PassSums particle_pairs(const ParticleArrays& particles, PairList& pairs, std::size_t begin, std::size_t end,
                          const StepContext& context) const override;

  PairResponse respond(const PairInput& in, bool bonded, double rest_length, double ut[3], double rotation[4],
                       double dt) const override;

  bool install_bond(const ParticleArrays& particles, PairList& pairs, std::size_t q) const override {
    const std::uint32_t i = pairs.i[q], j = pairs.j[q];
    const PairInput in = sphere_pair_input(ParticleView(particles), i, j);
    const bool bonded = pair_draw(particles.id[i], particles.id[j]) < joint_.bonded_fraction;
    double* s = state(pairs, q);
    std::fill(s, s + doubles_, 0.0);
    canonical_frame(in, s + kFrame);
    // Installed unbonded: gapped by the surfaces' gap, or slit (touching, no force) when they overlap.
    s[kGap] = bonded ? 0.0 : std::max(in.distance - in.radius_sum, 0.0);
    std::fill(flags(pairs, q), flags(pairs, q) + elements_,
              std::uint8_t(bonded ? JointElement::Bonded : JointElement::Unbonded));
    return bonded;
  }

  /// n → −n flips e2 = n × e1 (e1 stays): the element at (x, y) is now at (x, −y), and
  /// s (j w.r.t. i) changes sign: (s_a, s_b) → (−s_a, s_b) at the mirrored element.
  void swap_sides(PairList& pairs, std::size_t q) const override {
    double* s = state(pairs, q);
    std::uint8_t* f = flags(pairs, q);
    double sa[FlatJointInterface::kMaxElements], sb[FlatJointInterface::kMaxElements];
    std::uint8_t fl[FlatJointInterface::kMaxElements];
    for (int k = 0; k < elements_; ++k) sa[k] = s[kShear + k], sb[k] = s[kShear + elements_ + k], fl[k] = f[k];
    for (int k = 0; k < elements_; ++k) {
      const int m = interface_.mirrored(k);
      s[kShear + m] = -sa[k];
      s[kShear + elements_ + m] = sb[k];
      f[m] = fl[k];
    }
  }

  /// The last bonded element broke in the pass (which released its energy): the joint
  /// carries on, held, unbonded.
  double release_bond(const ParticleArrays&, PairList& pairs, std::size_t q) const override {
    pairs.bonded[q] = kHeld;
    return 0.0;
  }

  std::vector<DamageCount> damage_counts(const PairList& pairs) const override;
  bool breaks_in_part() const override { return true; }
  /// Broken elements over the elements installed bonded (−1 for a joint installed unbonded).
  double pair_damage(const PairList& pairs, std::size_t q) const override {
    int broken = 0, bonded = 0;
    for (int e = 0; e < elements_; ++e) {
      const auto st = JointElement(state_of(flags(pairs, q)[e]));
      broken += st == JointElement::BrokenTension || st == JointElement::BrokenShear;
      bonded += st == JointElement::Bonded;
    }
    return broken + bonded > 0 ? double(broken) / double(broken + bonded) : -1.0;
  }

 private:
  bool installed(const PairList& pairs, std::size_t q) const {
    return state_of(pairs.law_flags[q * elements_]) != std::uint8_t(JointElement::None);
  }
  double* state(PairList& pairs, std::size_t q) const { return pairs.law_state.data() + q * doubles_; }
  const double* state(const PairList& pairs, std::size_t q) const { return pairs.law_state.data() + q * doubles_; }
  std::uint8_t* flags(PairList& pairs, std::size_t q) const { return pairs.law_flags.data() + q * elements_; }
  const std::uint8_t* flags(const PairList& pairs, std::size_t q) const {
    return pairs.law_flags.data() + q * elements_;
  }

  PairConstants constants(double contact_radius, double radius_sum, double rest_length, bool joint,
                          double mass_eff) const {
    if (!joint) return contacts_.constants(contact_radius, radius_sum, rest_length, false, mass_eff);
    const double kn = stiffness(contact_radius, rest_length, true).normal;
    return {kn, contacts_.damping.ratio * 2.0 * std::sqrt(mass_eff * kn)};
  }

  InterfaceFrame frame(const PairInput& in, double rest_length, const double bend[3], const double e1[3]) const;
  void joint_step(const PairInput& in, const PairConstants& k, bool bonded, double rest_length, double& twist,
                  double bend[3], double* s, std::uint8_t* f, double dt, PairResponse& out, JointOutcome& o) const;
  double joint_energy(const PairInput& in, double kn, double rest_length, const double bend[3], const double* s,
                      const std::uint8_t* f) const;

  FlatJoint joint_;
  FrictionalContactKernel contacts_;  ///< pairs that are not joints, and the damping of all
  FlatJointInterface interface_;
  int elements_;
  std::uint32_t doubles_;
};

InterfaceFrame FlatJointLaw::frame(const PairInput& in, double rest_length, const double bend[3],
                                   const double e1[3]) const {
  InterfaceFrame g;
  for (int c = 0; c < 3; ++c) g.e1[c] = e1[c];
  g.e2[0] = in.ny * e1[2] - in.nz * e1[1];
  g.e2[1] = in.nz * e1[0] - in.nx * e1[2];
  g.e2[2] = in.nx * e1[1] - in.ny * e1[0];
  g.stretch = in.distance - rest_length;
  // n·(θ_b × ρ) = ρ·(n × θ_b)
  const double cx = in.ny * bend[2] - in.nz * bend[1], cy = in.nz * bend[0] - in.nx * bend[2],
               cz = in.nx * bend[1] - in.ny * bend[0];
  g.open_a = cx * g.e1[0] + cy * g.e1[1] + cz * g.e1[2];
  g.open_b = cx * g.e2[0] + cy * g.e2[1] + cz * g.e2[2];
  g.slide_a = in.rvx * g.e1[0] + in.rvy * g.e1[1] + in.rvz * g.e1[2];
  g.slide_b = in.rvx * g.e2[0] + in.rvy * g.e2[1] + in.rvz * g.e2[2];
  g.spin_n = in.rwx * in.nx + in.rwy * in.ny + in.rwz * in.nz;
  g.radius = joint_.radius_factor * in.contact_radius;
  return g;
}

double FlatJointLaw::joint_energy(const PairInput& in, double kn, double rest_length, const double bend[3],
                                  const double* s, const std::uint8_t* f) const {
  const InterfaceFrame g = frame(in, rest_length, bend, s + kFrame);
  double energy = 0.0;
  for (int k = 0; k < elements_; ++k) {
    const double rx = g.radius * interface_.centroid_x(k), ry = g.radius * interface_.centroid_y(k);
    const double knk = kn * interface_.area_fraction(k), ksk = joint_.stiffness_ratio * knk;
    const std::uint8_t st = state_of(f[k]);
    const bool bonded = st == std::uint8_t(JointElement::Bonded);
    const double gap = st == std::uint8_t(JointElement::Unbonded) ? s[kGap] : 0.0;
    const double h = g.stretch + rx * g.open_a + ry * g.open_b + (bonded ? 0.0 : gap);
    energy += element_energy(bonded, knk, ksk, h, s[kShear + k], s[kShear + elements_ + k]);
  }
  return energy;
}

/// One joint's step: advances its rotation state, frame and element shears by dt,
/// breaks elements at their strength and returns the pair's force and moment.
void FlatJointLaw::joint_step(const PairInput& in, const PairConstants& k, bool bonded, double rest_length,
                              double& twist, double bend[3], double* s, std::uint8_t* f, double dt, PairResponse& out,
                              JointOutcome& o) const {
  const double w_n = advance_tangential(in, in.rwx, in.rwy, in.rwz, true, dt, bend[0], bend[1], bend[2]);
  twist += w_n * dt;
  carry_frame(in, s + kFrame);
  const InterfaceFrame g = frame(in, rest_length, bend, s + kFrame);
  const double area = kPi * g.radius * g.radius;
  const double mu = contacts_.contact.friction, release = 0.5 * in.contact_radius;
  double fn_sum = 0.0, fa_sum = 0.0, fb_sum = 0.0, ma = 0.0, mb = 0.0, mt = 0.0, slip = 0.0;
  for (int e = 0; e < elements_; ++e) {
    const double rx = g.radius * interface_.centroid_x(e), ry = g.radius * interface_.centroid_y(e);
    const double fraction = interface_.area_fraction(e);
    const double area_e = area * fraction;
    const double knk = k.normal_stiffness * fraction, ksk = joint_.stiffness_ratio * knk;
    const double u = g.stretch + rx * g.open_a + ry * g.open_b;
    double sa = s[kShear + e] + (g.slide_a - w_n * ry) * dt;
    double sb = s[kShear + elements_ + e] + (g.slide_b + w_n * rx) * dt;
    const std::uint8_t st = state_of(f[e]);
    double fn = 0.0, fa = 0.0, fb = 0.0;
    std::uint8_t next = st;
    if (st == std::uint8_t(JointElement::Bonded)) {
      fn = knk * u;
      fa = ksk * sa;
      fb = ksk * sb;
      const double sigma = fn / area_e, tau = std::sqrt(fa * fa + fb * fb) / area_e;
      const bool tension = sigma >= joint_.tensile_strength;
      const bool shear = !tension && tau >= joint_.shear_strength - sigma * joint_.friction_coefficient;
      o.any_touching = true;
      o.separated = false;
      if (tension || shear) {
        // The broken element at the same positions: compression only, its shear capped at friction.
        const double before = element_energy(true, knk, ksk, u, sa, sb);
        const double limit = mu * std::max(-knk * u, 0.0), ft = ksk * std::sqrt(sa * sa + sb * sb);
        const double keep = ft > limit ? limit / ft : 1.0;
        sa *= keep;
        sb *= keep;
        o.breakage_energy += before - element_energy(false, knk, ksk, u, sa, sb);
        next = std::uint8_t(tension ? JointElement::BrokenTension : JointElement::BrokenShear);
        o.last_break = std::uint8_t(tension ? BreakMode::Tension : BreakMode::Shear);
      } else {
        o.any_bonded = true;
      }
    } else {
      const double gap = st == std::uint8_t(JointElement::Unbonded) ? s[kGap] : 0.0;
      const double h = u + gap;
      const bool touching = h < 0.0;
      sa = touching ? sa : 0.0;
      sb = touching ? sb : 0.0;
      fn = touching ? knk * h : 0.0;
      fa = ksk * sa;
      fb = ksk * sb;
      const double limit = -mu * fn, ft2 = fa * fa + fb * fb;
      const bool slipping = ft2 > limit * limit;
      if (slipping) {  // as in the Coulomb contact: μN times the slip
        const double keep = limit / std::sqrt(ft2);
        slip += ksk * (sa * sa + sb * sb) * keep * (1.0 - keep);
        sa *= keep, sb *= keep, fa *= keep, fb *= keep;
      }
      next = std::uint8_t(st | (slipping ? kJointElementSlipping : 0));
      o.any_touching = o.any_touching || touching;
      o.separated = o.separated && h > release;
    }
    f[e] = next;
    s[kShear + e] = sa;
    s[kShear + elements_ + e] = sb;
    fn_sum += fn;
    fa_sum += fa;
    fb_sum += fb;
    ma += fn * ry;  // ρ × n = y e1 − x e2
    mb -= fn * rx;
    mt += rx * fb - ry * fa;  // ρ × F_s = (x F_b − y F_a) n
  }
  const double v_n = in.rvx * in.nx + in.rvy * in.ny + in.rvz * in.nz;
  const double damped = fn_sum + (o.any_touching ? k.damping_coefficient * v_n : 0.0);
  const double f_normal = bonded ? damped : std::min(damped, 0.0);  // an unbonded joint never pulls
  const double ftx = fa_sum * g.e1[0] + fb_sum * g.e2[0], fty = fa_sum * g.e1[1] + fb_sum * g.e2[1],
               ftz = fa_sum * g.e1[2] + fb_sum * g.e2[2];
  out.fx = f_normal * in.nx + ftx;
  out.fy = f_normal * in.ny + fty;
  out.fz = f_normal * in.nz + ftz;
  out.ftx = ftx, out.fty = fty, out.ftz = ftz;
  out.mx = ma * g.e1[0] + mb * g.e2[0] + mt * in.nx;
  out.my = ma * g.e1[1] + mb * g.e2[1] + mt * in.ny;
  out.mz = ma * g.e1[2] + mb * g.e2[2] + mt * in.nz;
  out.damping_power = (f_normal - fn_sum) * v_n;
  out.slip_energy = slip;
  out.broke = bonded && !o.any_bonded && o.last_break != 0 ? o.last_break : std::uint8_t(0);
  out.elastic_energy = 0.0;
}

PassSums FlatJointLaw::particle_pairs(const ParticleArrays& particles, PairList& pairs, std::size_t begin,
                                      std::size_t end, const StepContext& context) const {
  const ParticleView pv(particles);
  PassSums sums;
  for (std::size_t q = begin; q < end; ++q) {
    const PairInput in = sphere_pair_input(pv, pairs.i[q], pairs.j[q]);
    const double dt = pairs.fresh[q] ? 0.0 : context.dt;  // a new bond has no increment yet
    pairs.fresh[q] = 0;
    const PairConstants k{pairs.stiffness[q], pairs.damping[q]};
    PairResponse r{};
    bool interacting = false;
    if (installed(pairs, q)) {
      JointOutcome o;
      double bend[3] = {pairs.bendx[q], pairs.bendy[q], pairs.bendz[q]};
      joint_step(in, k, pairs.bonded[q] == kBonded, pairs.rest_length[q], pairs.twist[q], bend, state(pairs, q),
                 flags(pairs, q), dt, r, o);
      pairs.bendx[q] = bend[0], pairs.bendy[q] = bend[1], pairs.bendz[q] = bend[2];
      sums.breakage_energy += o.breakage_energy;
      interacting = o.any_touching;
      if (pairs.bonded[q] == kHeld && o.separated) {  // the pieces parted: a plain contact from now on
        pairs.bonded[q] = kUnbonded;
        std::fill(flags(pairs, q), flags(pairs, q) + elements_, std::uint8_t(0));
        std::fill(state(pairs, q), state(pairs, q) + doubles_, 0.0);
        pairs.twist[q] = pairs.bendx[q] = pairs.bendy[q] = pairs.bendz[q] = 0.0;
        update_constants(particles, pairs, q, q + 1);
      }
    } else {
      double none[4] = {0.0, 0.0, 0.0, 0.0};
      contacts_.respond<false>(in, k, 0, 0.0, pairs.utx[q], pairs.uty[q], pairs.utz[q], none[0], none[1], none[2],
                               none[3], dt, r);
      r.mx = r.my = r.mz = 0.0;
      interacting = in.distance < in.radius_sum;
    }
    pairs.fx[q] = r.fx, pairs.fy[q] = r.fy, pairs.fz[q] = r.fz;
    pairs.mx[q] = r.mx, pairs.my[q] = r.my, pairs.mz[q] = r.mz;
    // torque on i = a_i n × F_t = r_i·S, on j = r_j·S, with S = d/(r_i+r_j)·(n × F_t)
    const double lever = in.distance / in.radius_sum;
    pairs.sx[q] = lever * (in.ny * r.ftz - in.nz * r.fty);
    pairs.sy[q] = lever * (in.nz * r.ftx - in.nx * r.ftz);
    pairs.sz[q] = lever * (in.nx * r.fty - in.ny * r.ftx);
    pairs.broke[q] = r.broke;
    sums.damping_energy += r.damping_power * context.dt;
    sums.slip_energy += r.slip_energy;
    sums.breaks += r.broke != 0 ? 1u : 0u;
    sums.interacting += interacting ? 1u : 0u;
  }
  if (context.measure_energy) sums.elastic_energy = stored_energy(particles, pairs, begin, end);
  return sums;
}

/// One pair on its own: `bonded` is an intact joint (every element bonded, its element
/// shears u_t + θ_t n × ρ_k, a frame of its own), otherwise a Coulomb contact.
PairResponse FlatJointLaw::respond(const PairInput& in, bool bonded, double rest_length, double ut[3],
                                   double rotation[4], double dt) const {
  PairResponse r{};
  if (!bonded) {
    const PairConstants k = contacts_.constants(in.contact_radius, in.radius_sum, 0.0, false, in.mass_eff);
    contacts_.respond<true>(in, k, 0, 0.0, ut[0], ut[1], ut[2], rotation[0], rotation[1], rotation[2], rotation[3],
                            dt, r);
    r.mx = r.my = r.mz = 0.0;
    return r;
  }
  std::vector<double> s(doubles_, 0.0);
  std::vector<std::uint8_t> f(std::size_t(elements_), std::uint8_t(JointElement::Bonded));
  canonical_frame(in, s.data() + kFrame);
  const double* e1 = s.data() + kFrame;
  const double e2[3] = {in.ny * e1[2] - in.nz * e1[1], in.nz * e1[0] - in.nx * e1[2], in.nx * e1[1] - in.ny * e1[0]};
  const double ua = ut[0] * e1[0] + ut[1] * e1[1] + ut[2] * e1[2], ub = ut[0] * e2[0] + ut[1] * e2[1] + ut[2] * e2[2];
  const double radius = joint_.radius_factor * in.contact_radius;
  for (int e = 0; e < elements_; ++e) {
    s[kShear + e] = ua - rotation[0] * radius * interface_.centroid_y(e);
    s[kShear + elements_ + e] = ub + rotation[0] * radius * interface_.centroid_x(e);
  }
  const PairConstants k = constants(in.contact_radius, in.radius_sum, rest_length, true, in.mass_eff);
  double bend[3] = {rotation[1], rotation[2], rotation[3]};
  JointOutcome o;
  joint_step(in, k, true, rest_length, rotation[0], bend, s.data(), f.data(), dt, r, o);
  rotation[1] = bend[0], rotation[2] = bend[1], rotation[3] = bend[2];
  advance_tangential(in, in.rvx, in.rvy, in.rvz, true, dt, ut[0], ut[1], ut[2]);
  r.elastic_energy = joint_energy(in, k.normal_stiffness, rest_length, bend, s.data(), f.data());
  return r;
}

std::vector<DamageCount> FlatJointLaw::damage_counts(const PairList& pairs) const {
  std::uint64_t bonded = 0, tension = 0, shear = 0, unbonded = 0, slipping = 0, partial = 0;
  for (std::size_t q = 0; q < pairs.size(); ++q) {
    const std::uint8_t* f = flags(pairs, q);
    std::uint64_t joint_bonded = 0, joint_broken = 0;
    for (int e = 0; e < elements_; ++e) {
      const auto st = JointElement(state_of(f[e]));
      joint_bonded += st == JointElement::Bonded;
      joint_broken += st == JointElement::BrokenTension || st == JointElement::BrokenShear;
      tension += st == JointElement::BrokenTension;
      shear += st == JointElement::BrokenShear;
      unbonded += st == JointElement::Unbonded;
      slipping += (f[e] & kJointElementSlipping) != 0;
    }
    bonded += joint_bonded;
    partial += joint_bonded > 0 && joint_broken > 0;
  }
  return {{"joint elements bonded", bonded, false},
          {"joint elements broken in tension", tension, true},
          {"joint elements broken in shear", shear, true},
          {"joint elements installed unbonded", unbonded, false},
          {"joint elements slipping", slipping, false},
          {"joints partly broken", partial, false}};
}

}  // namespace

const LawDescriptor& flat_joint_law() {
  static const LawDescriptor law{
      "flat-joint",
      "a flat joint of N_r × N_α elements on an interface of radius λ_F·r_min (Potyondy 2012), breaking element by "
      "element, then Coulomb contacts",
      true,
      {law_rows::bond_youngs_modulus(), law_rows::bond_stiffness_ratio(), law_rows::bond_tensile_strength(),
       [] {
         LawParameterSpec s = law_rows::bond_shear_strength();
         s.meaning = "cohesion c of the bonded elements: shear strength c − σ tan φ_b";
         return s;
       }(),
       joint_friction_row(), interface_radius_row(), radial_row(), around_row(), bonded_fraction_row(),
       law_rows::contact_youngs_modulus(), law_rows::contact_stiffness_ratio(), law_rows::contact_friction(),
       law_rows::damping_ratio()},
      [](const LawParameters& p) -> ContactLawPtr {
        const FlatJoint joint{p.at("youngs_modulus_Pa"),         p.at("stiffness_ratio"),
                              p.at("tensile_strength_Pa"),       p.at("shear_strength_Pa"),
                              p.at("bond_friction_coefficient"), p.at("bond_radius_factor"),
                              p.at("joint_elements_radial"),     p.at("joint_elements_around"),
                              p.at("bonded_fraction")};
        const CoulombContact contact{p.at("contact_youngs_modulus_Pa"), p.at("contact_stiffness_ratio"),
                                     p.at("friction")};
        const NormalViscousDamping damping{p.at("damping_ratio")};
        joint.validate("flat-joint.bond.");  // before the interface is built from N_r, N_α
        auto made = std::make_shared<FlatJointLaw>(joint, contact, damping);
        made->validate("flat-joint.");
        return made;
      }};
  return law;
}

}  // namespace tbmdem::dem

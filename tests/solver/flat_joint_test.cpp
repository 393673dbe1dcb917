// The flat joint between two spheres against closed forms: the tension stiffness is
// the sum of its elements' and they all break at σ_b·A; bending and twisting moments
// are those of the discretised disc, and its outermost element in tension (or shear)
// breaks first, at its own stress; after partial breakage the rest carry the moment,
// broken elements carry compression and slip at μ·F_n; a gapped joint touches once
// its gap closes; undamped, a joint swinging in bending and twist keeps its energy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>
#include <vector>

#include "tbmdem/laws/flat_joint.hpp"
#include "tbmdem/laws/flat_joint_interface.hpp"
#include "tbmdem/models/validation.hpp"
#include "test_scenes.hpp"

namespace flat_joint_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using namespace tbmdem::dem::test;

namespace {
constexpr double kR = 1e-3, kEc = 50e9, kRatio = 0.4, kMu = 0.5;
constexpr double kL0 = 2 * kR;  // the spheres touch when joined
constexpr double kDt = 1e-8;    // s, far below Δt_crit of these pairs (~1e-7 s)
constexpr double kOmega = 0.5;  // rad/s

struct JointSpec {
  double lambda = 1.0, sigma_b = kUnbreakable, cohesion = kUnbreakable, tan_phi = 0.0;
  int radial = 2, around = 4;
  double bonded_fraction = 1.0;
};

ContactLawPtr joint_law(const JointSpec& j) {
  return make_contact_law("flat-joint", {{"youngs_modulus_Pa", kEc},
                                         {"stiffness_ratio", kRatio},
                                         {"tensile_strength_Pa", j.sigma_b},
                                         {"shear_strength_Pa", j.cohesion},
                                         {"bond_friction_coefficient", j.tan_phi},
                                         {"bond_radius_factor", j.lambda},
                                         {"joint_elements_radial", double(j.radial)},
                                         {"joint_elements_around", double(j.around)},
                                         {"bonded_fraction", j.bonded_fraction},
                                         {"friction", kMu}});
}

/// Element k of an N_r × N_α disc of radius R, computed here from its definition: the
/// centroid (x along e1, y along e2) of the annular sector, and its area.
struct Element {
  double x, y, area;
};
std::vector<Element> disc_elements(int radial, int around, double R) {
  std::vector<Element> e;
  const double span = 2 * kPi / around;
  for (int a = 0; a < radial; ++a) {
    const double r1 = R * a / radial, r2 = R * (a + 1) / radial;
    const double rc = 2.0 / 3.0 * (std::pow(r2, 3) - std::pow(r1, 3)) / (r2 * r2 - r1 * r1) *
                      std::sin(span / 2) / (span / 2);
    for (int b = 0; b < around; ++b) {
      const double phi = (b + 0.5) * span;
      e.push_back({rc * std::cos(phi), rc * std::sin(phi), span / 2 * (r2 * r2 - r1 * r1)});
    }
  }
  return e;
}

/// Two touching spheres on the x axis joined by a flat joint: n = x, the interface's
/// frame e1 = y, e2 = z; optional spins −ω·axis on sphere 0 and +ω·axis on sphere 1.
std::unique_ptr<Simulation> joined_pair(const ContactLawPtr& law, Motion motion, double dt,
                                        const Eigen::Vector3d& spin = Eigen::Vector3d::Zero(), double gap = 0.0) {
  std::vector<SphereSpec> s{make_sphere({0, 0, 0}, kR, kRockDensity, motion, Eigen::Vector3d::Zero(), -spin),
                            make_sphere({kL0 + gap, 0, 0}, kR, kRockDensity, motion, Eigen::Vector3d::Zero(), spin)};
  SimulationOptions o;
  o.time_step = dt;
  auto sim = std::make_unique<Simulation>(s, law, o);
  sim->bond_pairs_within(1.05);
  return sim;
}

std::uint8_t element_state(const Simulation& sim, int k) {
  return sim.pairs().law_flags.at(std::size_t(k)) & kJointElementStateMask;
}
int count_state(const Simulation& sim, JointElement state) {
  int n = 0;
  for (std::size_t k = 0; k < sim.pairs().law_bytes; ++k) n += element_state(sim, int(k)) == std::uint8_t(state);
  return n;
}
std::uint64_t damage(const Simulation& sim, const std::string& name) {
  for (const DamageCount& c : sim.law_damage_counts())
    if (c.name == name) return c.count;
  ADD_FAILURE() << "no damage count " << name;
  return 0;
}

double joint_kn(double lambda = 1.0, double length = kL0) { return kEc * kPi * std::pow(lambda * kR, 2) / length; }
}  // namespace

// The interface's own geometry: areas add up to the disc, centroids are the sectors',
// and a mirror across e1 maps (x, y) to (x, −y).
TEST(FlatJoint, InterfaceElementsTileTheDisc) {
  for (auto [radial, around] : {std::pair{1, 3}, std::pair{2, 4}, std::pair{3, 8}}) {
    const FlatJointInterface disc(radial, around);
    const auto expected = disc_elements(radial, around, 1.0);
    double sum = 0.0;
    for (int k = 0; k < disc.elements(); ++k) {
      sum += disc.area_fraction(k);
      EXPECT_NEAR(disc.area_fraction(k), expected[k].area / kPi, 1e-15);
      EXPECT_NEAR(disc.centroid_x(k), expected[k].x, 1e-15);
      EXPECT_NEAR(disc.centroid_y(k), expected[k].y, 1e-15);
      const int m = disc.mirrored(k);
      EXPECT_NEAR(disc.centroid_x(m), disc.centroid_x(k), 1e-15);
      EXPECT_NEAR(disc.centroid_y(m), -disc.centroid_y(k), 1e-15);
    }
    EXPECT_NEAR(sum, 1.0, 1e-15);
  }
}

// Pulled apart at a constant speed, the pair's force is Σ k_n,k·(d − L0) = E_c π R²/L0·(d − L0)
// (every element opens alike), and all its elements break in the step where
// E_c (d − L0)/L0 = σ_b, each at σ_b·A_k: set 1e-6 below, it breaks at step N; 1e-6 above, not.
TEST(FlatJoint, TensionStiffnessIsTheSumOfItsElementsAndAllBreakAtSigmaBTimesA) {
  const double lambda = 0.8, speed = 1e-2;  // m/s: 1e-10 m a step
  const int steps = 400;
  const double stretch = speed * kDt * (steps - 1);
  const double sigma = kEc * stretch / kL0;
  for (double margin : {-1e-6, 1e-6}) {
    SCOPED_TRACE(margin);
    auto sim = joined_pair(joint_law({.lambda = lambda, .sigma_b = sigma * (1 + margin)}), Motion::Prescribed, kDt);
    ASSERT_EQ(sim->bond_counts().intact, 1u);
    sim->set_velocity(1, Eigen::Vector3d(speed, 0, 0));
    sim->run(steps - 1);
    const double d = sim->position(1).x() - sim->position(0).x() - speed * kDt;  // the last force's positions
    EXPECT_NEAR(sim->force(0).x(), joint_kn(lambda) * (d - kL0), 1e-9 * joint_kn(lambda) * (d - kL0));
    EXPECT_EQ(count_state(*sim, JointElement::Bonded), 8);
    sim->run(1);
    if (margin < 0) {
      EXPECT_EQ(count_state(*sim, JointElement::BrokenTension), 8);
      ASSERT_EQ(sim->bond_counts().broken_tension, 1u);  // the joint lost its bond: one crack
      EXPECT_EQ(sim->broken_bonds().at(0).step, std::uint64_t(steps - 1));
      EXPECT_EQ(sim->pairs().bonded[0], kHeld);
      sim->run(1);
      EXPECT_LT(sim->force(0).norm(), 1e-30);  // broken elements carry no tension
    } else {
      EXPECT_EQ(count_state(*sim, JointElement::Bonded), 8);
      EXPECT_EQ(sim->bond_counts().intact, 1u);
    }
  }
}

// Bending by spins ∓ω about y: element k opens by θ·y_k (y_k its centroid along z), so the
// moment about y is θ·Σ k_n,k y_k² — the discretised disc's, with its centroids, not
// the continuous E_c·I/L0 — and there is no net force. The first elements to break are
// the two outermost in tension (outer ring, y > 0), in the step where E_c θ y_k/L0 = σ_b.
// Held there, the moment and the force are the remaining elements' (the broken two,
// opened, carry nothing); bent back past zero, the broken ones carry compression and
// the moment is the whole disc's again.
TEST(FlatJoint, BendingMomentIsTheDiscretisedDiscsAndTheOutermostTensileElementsBreakFirst) {
  const double lambda = 1.2, R = lambda * kR, kn = joint_kn(lambda);
  const auto elements = disc_elements(2, 4, R);
  double sum_y2 = 0.0;
  for (const auto& e : elements) sum_y2 += kn * e.area / (kPi * R * R) * e.y * e.y;
  const int steps = 600;
  const double theta_n = 2 * kOmega * kDt * (steps - 1);
  const double y_outer = elements[4].y;
  const double sigma_b = kEc * theta_n * y_outer / kL0 * (1 - 1e-6);
  auto sim = joined_pair(joint_law({.lambda = lambda, .sigma_b = sigma_b}), Motion::Prescribed, kDt,
                         kOmega * Eigen::Vector3d::UnitY());
  ASSERT_EQ(sim->pairs().i[0], 0u);
  sim->run(steps / 2);
  const double theta = sim->pairs().bendy[0];
  EXPECT_NEAR(theta, 2 * kOmega * kDt * (steps / 2 - 1), 1e-12 * theta);
  // The pass advances θ, then evaluates the moment with it: the torque is the state's.
  EXPECT_NEAR(sim->torque(0).y(), theta * sum_y2, 1e-9 * theta * sum_y2);
  EXPECT_NEAR(sim->torque(1).y(), -theta * sum_y2, 1e-9 * theta * sum_y2);
  EXPECT_LT(std::abs(sim->force(0).x()), 1e-9 * theta * sum_y2 / R);
  sim->run(steps / 2 - 1);
  EXPECT_EQ(count_state(*sim, JointElement::Bonded), 8);
  sim->run(1);
  EXPECT_EQ(count_state(*sim, JointElement::BrokenTension), 2);
  EXPECT_EQ(element_state(*sim, 4), std::uint8_t(JointElement::BrokenTension));
  EXPECT_EQ(element_state(*sim, 5), std::uint8_t(JointElement::BrokenTension));
  EXPECT_EQ(sim->bond_counts().intact, 1u);  // partly broken: still a bonded joint
  EXPECT_EQ(damage(*sim, "joints partly broken"), 1u);

  // Held: the six left carry it.
  sim->set_spin(0, Eigen::Vector3d::Zero());
  sim->set_spin(1, Eigen::Vector3d::Zero());
  sim->run(1);
  const double held = sim->pairs().bendy[0];
  double rest_y2 = 0.0, rest_y = 0.0;
  for (int k = 0; k < 8; ++k)
    if (k != 4 && k != 5) {
      const double kk = kn * elements[k].area / (kPi * R * R);
      rest_y2 += kk * elements[k].y * elements[k].y;
      rest_y += kk * elements[k].y;
    }
  EXPECT_NEAR(sim->torque(0).y(), held * rest_y2, 1e-9 * held * rest_y2);
  EXPECT_NEAR(sim->force(0).x(), held * rest_y, 1e-9 * std::abs(held * rest_y));
  EXPECT_LT(sim->force(0).x(), 0.0);  // the lower half pushes: the joint is in net compression

  // Bent back to −θ: the broken elements are in compression and carry it.
  sim->set_spin(0, 3 * kOmega * Eigen::Vector3d::UnitY());  // to about −θ_N/2
  sim->set_spin(1, -3 * kOmega * Eigen::Vector3d::UnitY());
  sim->run(steps / 2);
  const double back = sim->pairs().bendy[0];
  ASSERT_LT(back, 0.0);
  EXPECT_EQ(count_state(*sim, JointElement::BrokenTension), 2);  // σ_b not reached on the other side
  EXPECT_NEAR(sim->torque(0).y(), back * sum_y2, 1e-9 * std::abs(back * sum_y2));
  EXPECT_LT(std::abs(sim->force(0).x()), 1e-9 * std::abs(back * sum_y2) / R);
}

// Twisting by spins ∓ω about the centre line: element k shears by θ_t·r_k, so the twisting
// moment is θ_t·Σ k_s,k r_k², and the outer ring (all N_α of it) breaks in shear in the
// step where (k_s/k_n)·E_c·θ_t·r_outer/L0 = c.
TEST(FlatJoint, TwistingMomentIsTheElementsShearAndTheOuterRingBreaksInShear) {
  const double R = kR, kn = joint_kn();
  const auto elements = disc_elements(2, 4, R);
  double sum_r2 = 0.0;
  for (const auto& e : elements) sum_r2 += kRatio * kn * e.area / (kPi * R * R) * (e.x * e.x + e.y * e.y);
  const int steps = 500;
  const double theta_n = 2 * kOmega * kDt * (steps - 1);
  const double r_outer = std::hypot(elements[4].x, elements[4].y);
  const double cohesion = kRatio * kEc * theta_n * r_outer / kL0 * (1 - 1e-6);
  auto sim = joined_pair(joint_law({.cohesion = cohesion}), Motion::Prescribed, kDt, kOmega * Eigen::Vector3d::UnitX());
  sim->run(steps / 2);
  const double theta = sim->pairs().twist[0];
  EXPECT_NEAR(sim->torque(0).x(), theta * sum_r2, 1e-9 * theta * sum_r2);
  EXPECT_LT(std::abs(sim->torque(0).y()) + std::abs(sim->torque(0).z()), 1e-9 * theta * sum_r2);
  sim->run(steps / 2 - 1);
  EXPECT_EQ(count_state(*sim, JointElement::Bonded), 8);
  sim->run(1);
  EXPECT_EQ(count_state(*sim, JointElement::BrokenShear), 4);
  for (int k = 4; k < 8; ++k) EXPECT_EQ(element_state(*sim, k), std::uint8_t(JointElement::BrokenShear));
}

// Compression raises the elements' shear strength by tan φ_b: c − σ tan φ_b with σ < 0.
// Squeezed to σ = −c and twisted, the joint with tan φ_b = 1 breaks at twice the twist.
TEST(FlatJoint, CompressionRaisesTheShearStrengthByTanPhi) {
  const double cohesion = 20e6, squeeze = cohesion * kL0 / kEc;  // E_c·squeeze/L0 = c
  auto twist_at_break = [&](double tan_phi) {
    auto sim = joined_pair(joint_law({.cohesion = cohesion, .tan_phi = tan_phi}), Motion::Prescribed, kDt);
    sim->set_velocity(1, Eigen::Vector3d(-squeeze / (100 * kDt), 0, 0));
    sim->run(100);  // moved 100 times: d = L0 − squeeze from the next step on
    sim->set_velocity(1, Eigen::Vector3d::Zero());
    sim->set_spin(0, -200 * kOmega * Eigen::Vector3d::UnitX());
    sim->set_spin(1, 200 * kOmega * Eigen::Vector3d::UnitX());
    for (int k = 0; k < 200000 && count_state(*sim, JointElement::BrokenShear) == 0; ++k) sim->run(1);
    EXPECT_EQ(count_state(*sim, JointElement::BrokenShear), 4);
    return sim->pairs().twist[0];
  };
  const double plain = twist_at_break(0.0), mc = twist_at_break(1.0);
  const double r_outer = std::hypot(disc_elements(2, 4, kR)[4].x, disc_elements(2, 4, kR)[4].y);
  EXPECT_NEAR(plain / (cohesion * kL0 / (kRatio * kEc * r_outer)), 1.0, 2e-3);
  EXPECT_NEAR(mc / plain, 2.0, 4e-3);
}

// Broken in tension, then pushed back: the broken elements carry compression,
// F_n = E_c π R²/L0·(d − L0), as stiff as before; slid sideways, the shear force rises
// and stays at μ·|F_n| (every element slipping), and the slip's energy is booked.
TEST(FlatJoint, BrokenElementsCarryCompressionAndSlipAtMuTimesTheNormalForce) {
  auto sim = joined_pair(joint_law({.sigma_b = 1e6}), Motion::Prescribed, kDt);
  const double open = 2 * 1e6 * kL0 / kEc;  // twice the opening at σ_b
  sim->set_velocity(1, Eigen::Vector3d(open / (100 * kDt), 0, 0));
  sim->run(100);
  ASSERT_EQ(count_state(*sim, JointElement::BrokenTension), 8);
  sim->set_velocity(1, Eigen::Vector3d(-2 * open / (100 * kDt), 0, 0));
  sim->run(100);  // now compressed by about `open`
  sim->set_velocity(1, Eigen::Vector3d::Zero());
  sim->run(1);
  const double d = sim->position(1).x() - sim->position(0).x();
  ASSERT_LT(d, kL0);
  EXPECT_NEAR(sim->force(0).x(), joint_kn() * (d - kL0), 1e-9 * joint_kn() * (kL0 - d));
  // Sideways: u_t grows by 1e-9 m a step, the limit μ|F_n| ≈ 6 N is reached in ~200 steps.
  sim->set_velocity(1, Eigen::Vector3d(0, 0.1, 0));
  sim->run(2000);
  const Eigen::Vector3d n = (sim->position(1) - sim->velocity(1) * kDt - sim->position(0)).normalized();
  // The last force used the positions one step back; |F_t| = μ|F_n| holds at those.
  const Eigen::Vector3d f = sim->force(0);
  const double fn = f.dot(n), ft = (f - fn * n).norm();
  EXPECT_LT(fn, 0.0);
  EXPECT_NEAR(ft, kMu * -fn, 1e-6 * kMu * -fn);
  EXPECT_EQ(damage(*sim, "joint elements slipping"), 8u);
  EXPECT_GT(sim->energy().friction_dissipated, 0.0);
}

// A joint installed unbonded across a surface gap g (bonded fraction 0) carries nothing
// until the gap closes, then compression k_n·(d − r_i − r_j) with the joint's k_n =
// E_c π R²/L0, L0 = 2r + g: pushed from d = L0 to 2r, zero force; beyond, the closed form.
TEST(FlatJoint, AGappedJointTouchesOnceItsGapCloses) {
  const double gap = 0.02 * kR;
  auto sim = joined_pair(joint_law({.bonded_fraction = 0.0}), Motion::Prescribed, kDt, Eigen::Vector3d::Zero(), gap);
  EXPECT_EQ(sim->bond_counts().intact, 0u);
  ASSERT_EQ(sim->pairs().size(), 1u);
  EXPECT_EQ(sim->pairs().bonded[0], kHeld);
  EXPECT_EQ(damage(*sim, "joint elements installed unbonded"), 8u);
  const double step = gap / 200;
  sim->set_velocity(1, Eigen::Vector3d(-step / kDt, 0, 0));
  sim->run(150);  // 3/4 of the gap closed
  EXPECT_EQ(sim->force(0).norm(), 0.0);
  sim->run(150);  // 1/2 of the gap past contact
  const double d = sim->position(1).x() - sim->position(0).x() + step;  // the last force's positions
  const double kn = joint_kn(1.0, kL0 + gap);
  EXPECT_NEAR(sim->force(0).x(), kn * (d - kL0), 1e-6 * kn * (kL0 - d));
  EXPECT_LT(sim->force(0).x(), 0.0);
}

// Free spheres, undamped, one spinning obliquely: the joint swings in bending, twist
// and shear at once. Central differences keep the total energy (kinetic + the elements'
// ½k u² + ½k s²) to 1e-3 at 0.5·Δt_crit while the elements hold a large share of it.
TEST(FlatJoint, UndampedJointOscillatingInBendingAndTwistConservesEnergy) {
  std::vector<SphereSpec> s{make_sphere({0, 0, 0}, kR), make_sphere({kL0, 0, 0}, kR)};
  s[1].spin = Eigen::Vector3d(30.0, 100.0, -50.0);
  Simulation pair(s, joint_law({.lambda = 1.0, .radial = 2, .around = 4}));  // Δt = 0.5·Δt_crit
  ASSERT_EQ(pair.bond_pairs_within(1.01), 1u);
  pair.run(1);
  const double e0 = pair.energy().total();
  double drift = 0.0, elastic_share = 0.0;
  for (int k = 0; k < 20000; ++k) {
    pair.run(1);
    const auto& e = pair.energy();
    drift = std::max(drift, std::abs(e.total() - e0) / e0);
    elastic_share = std::max(elastic_share, e.elastic / e.total());
  }
  EXPECT_LT(drift, 1e-3);
  EXPECT_GT(elastic_share, 0.2);
  EXPECT_EQ(count_state(pair, JointElement::Bonded), 8);
  std::printf("flat joint pair: max |ΔE|/E0 = %.2e, elastic share up to %.2f\n", drift, elastic_share);
}

// A fraction φ_B of the joints is installed bonded, drawn per pair from its spheres'
// indices (so the same on every run and thread count): 0.5 of ~2,000 joints bonds
// about half, and the rest are held unbonded joints.
TEST(FlatJoint, BondedFractionOfTheJointsIsInstalledBonded) {
  const Packing packing = cube_packing(700, 0.5e-3, 5);
  Simulation sim(make_spheres(packing, kRockDensity), joint_law({.bonded_fraction = 0.5}));
  const std::size_t bonded = sim.bond_pairs_within(1.05);
  std::size_t held = 0;
  for (std::uint8_t b : sim.pairs().bonded) held += b == kHeld;
  const double share = double(bonded) / double(bonded + held);
  EXPECT_GT(bonded + held, 1500u);
  EXPECT_NEAR(share, 0.5, 0.05);
}

TEST(FlatJoint, BadElementCountsAreRefusedNamingTheField) {
  for (auto [radial, around, field] : {std::tuple{0.0, 4.0, "elements_radial"}, std::tuple{4.0, 4.0, "elements_radial"},
                                       std::tuple{1.0, 2.0, "elements_around"}, std::tuple{1.0, 9.0, "elements_around"},
                                       std::tuple{1.5, 4.0, "elements_radial"}}) {
    try {
      make_contact_law("flat-joint", {{"youngs_modulus_Pa", kEc},
                                      {"stiffness_ratio", kRatio},
                                      {"tensile_strength_Pa", 1e6},
                                      {"shear_strength_Pa", 1e6},
                                      {"joint_elements_radial", radial},
                                      {"joint_elements_around", around},
                                      {"friction", kMu}});
      FAIL() << radial << " × " << around;
    } catch (const tbmdem::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
}

}  // namespace flat_joint_test

// The moment-carrying (parallel) bond between two spheres against closed forms:
// bending and twisting stiffness, breakage at the strength of the cross-section's
// extreme fibre, the rotational oscillation's period and energy, the critical time
// step with rotational springs, and equality with the paper's bond without rotation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tbmdem/models/preset_files.hpp"
#include "tbmdem/models/validation.hpp"
#include "tbmdem/scenes/material.hpp"
#include "test_scenes.hpp"

namespace parallel_bond_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using namespace tbmdem::dem::test;

namespace {
constexpr double kR = 1e-3, kEc = 50e9, kRatio = 0.4;
constexpr double kL0 = 2 * kR;  // the spheres touch when bonded

ContactLawPtr parallel_law(double lambda, double sigma_b = kUnbreakable, double tau_b = kUnbreakable,
                           double friction_coefficient = 0.0, double ratio = kRatio, double moment_factor = 1.0) {
  return make_contact_law("parallel-bond", {{"youngs_modulus_Pa", kEc},
                                            {"stiffness_ratio", ratio},
                                            {"tensile_strength_Pa", sigma_b},
                                            {"shear_strength_Pa", tau_b},
                                            {"bond_friction_coefficient", friction_coefficient},
                                            {"bond_radius_factor", lambda},
                                            {"bond_moment_factor", moment_factor},
                                            {"friction", 0.5}});
}

/// Two touching spheres on the x axis, bonded; spins ±ω·axis (sphere 1 +, sphere 0 −).
std::unique_ptr<Simulation> spinning_pair(const ContactLawPtr& law, const Eigen::Vector3d& spin, Motion motion,
                                          double dt) {
  std::vector<SphereSpec> s{make_sphere({0, 0, 0}, kR, kRockDensity, motion, Eigen::Vector3d::Zero(), -spin),
                            make_sphere({kL0, 0, 0}, kR, kRockDensity, motion, Eigen::Vector3d::Zero(), spin)};
  SimulationOptions o;
  o.time_step = dt;
  auto sim = std::make_unique<Simulation>(s, law, o);
  EXPECT_EQ(sim->bond_pairs_within(1.01), 1u);
  return sim;
}

struct BondSection {
  double radius, area, inertia, kn, kt, bending, twisting;
};
/// R = λ r, A = π R², I = π R⁴/4, k_n = E_c A/L0, k_b = E_c I/L0, k_tw = (k_t/k_n) E_c 2I/L0.
BondSection section(double lambda, double ratio = kRatio) {
  BondSection b;
  b.radius = lambda * kR;
  b.area = kPi * b.radius * b.radius;
  b.inertia = 0.25 * kPi * std::pow(b.radius, 4);
  b.kn = kEc * b.area / kL0;
  b.kt = ratio * b.kn;
  b.bending = kEc * b.inertia / kL0;
  b.twisting = ratio * kEc * 2.0 * b.inertia / kL0;
  return b;
}

constexpr double kDt = 1e-8;    // s, far below Δt_crit of these pairs (~1e-7 s)
constexpr double kOmega = 0.5;  // rad/s: 2ω·Δt = 1e-8 rad of relative rotation per step

/// Spins ±ω about axis `axis` (0 = x, the centre line: twist; 1 = y: bending) for N
/// steps: the moment on sphere 0 is stiffness·θ about that axis, −that on sphere 1,
/// nothing about the others, no force, and the stored energy ½·stiffness·θ².
void expect_pure_moment(double lambda, int axis, double stiffness) {
  auto sim = spinning_pair(parallel_law(lambda), kOmega * Eigen::Vector3d::Unit(axis), Motion::Prescribed, kDt);
  const int steps = 1000;
  sim->run(steps);
  const double theta = 2 * kOmega * kDt * (steps - 1);
  const double moment = stiffness * theta;
  EXPECT_NEAR(sim->torque(0)[axis], moment, 1e-12 * moment);
  EXPECT_NEAR(sim->torque(1)[axis], -moment, 1e-12 * moment);
  EXPECT_LT(sim->torque(0).norm() - std::abs(sim->torque(0)[axis]), 1e-12 * moment);
  EXPECT_LT(sim->force(0).norm(), 1e-9 * moment / kR);
  EXPECT_NEAR(sim->energy().elastic, 0.5 * moment * theta, 1e-10 * moment * theta);
}
}  // namespace

// Prescribed spheres spinning at −ω and +ω about y: their surfaces at the bond
// move together (a_i ω_i + a_j ω_j = 0), so the bond sees pure bending, the relative
// rotation θ = 2ω·Δt·(N − 1) after N steps (the first step of a new bond adds
// nothing). The moment on sphere 0 is M = E_c·I/L0·θ about y, −M on sphere 1, and no
// force; λ = 1.3 puts I = π(λr)⁴/4 to the test.
TEST(ParallelBond, BendingMomentIsEcTimesIOverL0TimesTheRelativeRotation) {
  expect_pure_moment(1.3, 1, section(1.3).bending);
}

// Spins about the centre line (x): pure twist θ_t = 2ω·Δt·(N − 1), M_t = (k_t/k_n)·E_c·J/L0·θ_t.
TEST(ParallelBond, TwistingMomentIsKtOverKnTimesEcTimesJOverL0TimesTheTwist) {
  expect_pure_moment(0.8, 0, section(0.8).twisting);
}

// Breakage from bending alone: the extreme fibre's stress |M|·R/I = E_c·θ·R/L0 reaches
// σ_b. With σ_b set 1e-6 below the stress after N steps the bond breaks at step N
// (in tension) and not before; 1e-6 above, it holds. Twisting alone against τ_b:
// |M_t|·R/J = (k_t/k_n)·E_c·θ·R/L0, breaking in shear.
TEST(ParallelBond, BreaksExactlyWhenTheExtremeFibreReachesTheStrength) {
  const double lambda = 1.2, R = lambda * kR;
  const int steps = 800;
  const double theta = 2 * kOmega * kDt * (steps - 1);
  const double sigma = kEc * theta * R / kL0, tau = kRatio * kEc * theta * R / kL0;
  for (double margin : {-1e-6, 1e-6}) {
    SCOPED_TRACE(margin);
    auto bend = spinning_pair(parallel_law(lambda, sigma * (1 + margin)), kOmega * Eigen::Vector3d::UnitY(),
                              Motion::Prescribed, kDt);
    bend->run(steps - 1);
    EXPECT_EQ(bend->bond_counts().broken(), 0u);
    bend->run(1);
    if (margin < 0) {
      ASSERT_EQ(bend->bond_counts().broken_tension, 1u);
      EXPECT_EQ(bend->broken_bonds().at(0).step, std::uint64_t(steps - 1));
    } else {
      EXPECT_EQ(bend->bond_counts().intact, 1u);
    }
    auto twist = spinning_pair(parallel_law(lambda, kUnbreakable, tau * (1 + margin)),
                               kOmega * Eigen::Vector3d::UnitX(), Motion::Prescribed, kDt);
    twist->run(steps - 1);
    EXPECT_EQ(twist->bond_counts().broken(), 0u);
    twist->run(1);
    EXPECT_EQ(twist->bond_counts().broken_shear, margin < 0 ? 1u : 0u);
  }
  // β = 0.25 counts a quarter of the moment's stress: the bond bent to θ holds, it
  // breaks at 4θ (to a step); β = 0 never breaks from bending.
  for (double beta : {0.25, 0.0}) {
    auto bend = spinning_pair(parallel_law(lambda, sigma, kUnbreakable, 0.0, kRatio, beta),
                              kOmega * Eigen::Vector3d::UnitY(), Motion::Prescribed, kDt);
    bend->run(5 * steps);
    if (beta > 0.0) {
      ASSERT_EQ(bend->bond_counts().broken_tension, 1u);
      const double at = 2 * kOmega * kDt * double(bend->broken_bonds().at(0).step);
      EXPECT_NEAR(at / theta, 4.0, 2.0 / steps);
    } else {
      EXPECT_EQ(bend->bond_counts().intact, 1u);
    }
  }
  // Bending and tension add on the same fibre: stretched so that F_n/A = σ_b/2, the
  // bond breaks at half the bending stress (within a step's rotation).
  const double stretch = 0.5 * sigma * kL0 / kEc;  // F_n/A = E_c·stretch/L0
  std::vector<SphereSpec> s{make_sphere({0, 0, 0}, kR, kRockDensity, Motion::Prescribed),
                            make_sphere({kL0, 0, 0}, kR, kRockDensity, Motion::Prescribed)};
  SimulationOptions o;
  o.time_step = kDt;
  Simulation sim(s, parallel_law(lambda, sigma), o);
  ASSERT_EQ(sim.bond_pairs_within(1.01), 1u);
  sim.set_velocity(1, Eigen::Vector3d(stretch / (100 * kDt), 0, 0));
  sim.run(100);
  sim.set_velocity(1, Eigen::Vector3d::Zero());
  sim.set_spin(0, -kOmega * Eigen::Vector3d::UnitY());
  sim.set_spin(1, kOmega * Eigen::Vector3d::UnitY());
  sim.run(steps);
  ASSERT_EQ(sim.bond_counts().broken_tension, 1u);
  const double bent = 2 * kOmega * kDt * double(sim.broken_bonds().at(0).step - 99);
  EXPECT_NEAR(bent / theta, 0.5, 2.0 / steps);
}

// Compression raises the shear strength by tan φ_b·σ_c as in the mohr-coulomb bond:
// squeezed to F_n/A = −τ_b, a bond with tan φ_b = 1 holds a twist twice as large.
TEST(ParallelBond, CompressionRaisesTheShearStrengthByTanPhi) {
  const double lambda = 1.0, R = kR, tau_b = 20e6;
  const double squeeze = tau_b * kL0 / kEc;  // compressive stress τ_b
  auto twist_at_break = [&](double friction_coefficient) {
    std::vector<SphereSpec> s{make_sphere({0, 0, 0}, kR, kRockDensity, Motion::Prescribed),
                              make_sphere({kL0, 0, 0}, kR, kRockDensity, Motion::Prescribed)};
    SimulationOptions o;
    o.time_step = kDt;
    Simulation sim(s, parallel_law(lambda, kUnbreakable, tau_b, friction_coefficient), o);
    EXPECT_EQ(sim.bond_pairs_within(1.01), 1u);
    sim.set_velocity(1, Eigen::Vector3d(-squeeze / (100 * kDt), 0, 0));
    sim.run(100);
    sim.set_velocity(1, Eigen::Vector3d::Zero());
    sim.set_spin(0, -200 * kOmega * Eigen::Vector3d::UnitX());
    sim.set_spin(1, 200 * kOmega * Eigen::Vector3d::UnitX());
    for (int k = 0; k < 100000 && sim.bond_counts().broken() == 0; ++k) sim.run(1);
    EXPECT_EQ(sim.bond_counts().broken_shear, 1u);
    return 400 * kOmega * kDt * double(sim.broken_bonds().at(0).step - 99);  // spun from step 100 (0-based) on
  };
  const double plain = twist_at_break(0.0), mc = twist_at_break(1.0);
  const double expected_plain = tau_b * kL0 / (kRatio * kEc * R);
  EXPECT_NEAR(plain / expected_plain, 1.0, 2e-3);
  EXPECT_NEAR(mc / plain, 2.0, 4e-3);
}

// Free spheres spinning at ∓ω about y swing against the bending spring: each obeys
// I·θ̈_j = −k_b·θ, so θ = θ_j − θ_i oscillates with period 2π·√(I/(2k_b)). Undamped,
// central differences conserve the energy (kinetic with spins + ½k_bθ²) to O(Δt²):
// the spin's period matches to 0.5 %, and a second pair started with an oblique
// spin of one sphere only — bending, twisting, shear and translation all coupled —
// keeps its total energy to 1e-3 at 0.5·Δt_crit while the springs hold much of it
// at times (the half-step kinetic term of the modified energy, energy.hpp, makes
// the share look larger than the exact one), and its angular momentum to round-off.
TEST(ParallelBond, RotationalOscillationHasTheClosedFormPeriodAndConservesEnergy) {
  const double lambda = 1.5;
  const BondSection b = section(lambda);
  const double inertia = sphere_inertia(kR);
  const double period = 2 * kPi * std::sqrt(inertia / (2 * b.bending));
  auto sim = spinning_pair(parallel_law(lambda), 10.0 * Eigen::Vector3d::UnitY(), Motion::Free, period / 400);
  std::vector<double> crossings;
  double last = sim->spin(1).y();
  for (int k = 0; k < 2000; ++k) {
    sim->run(1);
    const double w = sim->spin(1).y();
    if (last > 0.0 && w <= 0.0) crossings.push_back(sim->time() - sim->time_step() * (-w) / (last - w));
    last = w;
  }
  ASSERT_GE(crossings.size(), 4u);
  const double measured = (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  EXPECT_NEAR(measured / period, 1.0, 0.005);

  std::vector<SphereSpec> s{make_sphere({0, 0, 0}, kR), make_sphere({kL0, 0, 0}, kR)};
  s[1].spin = Eigen::Vector3d(3.0, 10.0, -5.0);
  Simulation free_pair(s, parallel_law(lambda));  // Δt = 0.5·Δt_crit
  ASSERT_EQ(free_pair.bond_pairs_within(1.01), 1u);
  // Angular momentum Σ I ω(n+½) + m x(n+1) × v(n+½) is conserved exactly (to
  // round-off) when the moments act as +M on i and −M on j.
  auto angular_momentum = [&] {
    Eigen::Vector3d L = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < 2; ++k)
      L += sphere_inertia(kR) * free_pair.spin(k) +
           free_pair.mass(k) * free_pair.position(k).cross(free_pair.velocity(k));
    return L;
  };
  free_pair.run(1);
  const double e0 = free_pair.energy().total();
  const Eigen::Vector3d L0 = angular_momentum();
  double drift = 0.0, elastic_share = 0.0, l_drift = 0.0;
  for (int k = 0; k < 20000; ++k) {
    free_pair.run(1);
    const auto& e = free_pair.energy();
    drift = std::max(drift, std::abs(e.total() - e0) / e0);
    elastic_share = std::max(elastic_share, e.elastic / e.total());
    l_drift = std::max(l_drift, (angular_momentum() - L0).norm() / L0.norm());
  }
  EXPECT_LT(drift, 1e-3);
  EXPECT_LT(l_drift, 1e-10);
  EXPECT_GT(elastic_share, 0.2);
  EXPECT_EQ(free_pair.bond_counts().intact, 1u);
  std::printf(
      "parallel bond pair: period %.6g s (closed form %.6g s), max |ΔE|/E0 = %.2e, |ΔL|/L0 = %.2e, "
      "elastic share up to %.2f\n",
      measured, period, drift, l_drift, elastic_share);
}

// The critical time step counts the rotational springs. Two equal spheres bonded with
// λ = 2, k_t/k_n = 0.1: per pair the modes are normal 2k_n/m, tangential with spins
// k_t(2/m + 2r²/I), bending 2k_b/I (for equal spheres it does not couple to the
// tangential mode) and twisting 2k_tw/I; bending is the largest, 5·k_n/m, so
// Δt_crit = 2/√(2k_b/I). The paper's bond at λ = 1 would allow a larger step.
TEST(ParallelBond, CriticalTimeStepCountsBendingAndTwisting) {
  const double lambda = 2.0, ratio = 0.1;
  const BondSection b = section(lambda, ratio);
  const double m = sphere_mass(kR), inertia = sphere_inertia(kR);
  const double w2 = std::max(
      {2 * b.kn / m, b.kt * (2 / m + 2 * kR * kR / inertia), 2 * b.bending / inertia, 2 * b.twisting / inertia});
  ASSERT_DOUBLE_EQ(w2, 2 * b.bending / inertia);
  std::vector<SphereSpec> s{make_sphere({0, 0, 0}, kR), make_sphere({kL0, 0, 0}, kR)};
  Simulation sim(s, parallel_law(lambda, kUnbreakable, kUnbreakable, 0.0, ratio));
  ASSERT_EQ(sim.bond_pairs_within(1.01), 1u);
  EXPECT_NEAR(sim.critical_time_step(), 2 / std::sqrt(w2), 1e-12 * sim.critical_time_step());
}

// With λ = 1 and no relative spin the parallel bond is the paper's bond bit for
// bit: forces, break flags and stored energy of a stretched, sheared pair agree
// over 50 steps, and it returns no moment. Unbonded, it carries no moment either.
TEST(ParallelBond, WithoutRotationItIsThePaperBond) {
  const auto paper = make_elastic_brittle_law({kEc, kRatio, 30e6, 60e6}, {kEc, kRatio, 0.5}, {0.0});
  const auto moment = parallel_law(1.0, 30e6, 60e6);
  PairInput in{1, 0, 0, kL0 * (1 + 1e-5), kL0, kR, 0.01, -0.02, 0.003, sphere_mass(kR) / 2, 0.0, 0.0, 0.0};
  double ut_a[3] = {1e-9, -2e-9, 0}, ut_b[3] = {1e-9, -2e-9, 0}, rot_a[4] = {}, rot_b[4] = {};
  for (int k = 0; k < 50; ++k) {
    const PairResponse a = paper->respond(in, true, kL0, ut_a, rot_a, kDt);
    const PairResponse b = moment->respond(in, true, kL0, ut_b, rot_b, kDt);
    ASSERT_EQ(a.fx, b.fx);
    ASSERT_EQ(a.fy, b.fy);
    ASSERT_EQ(a.fz, b.fz);
    ASSERT_EQ(a.broke, b.broke);
    ASSERT_EQ(a.elastic_energy, b.elastic_energy);
    ASSERT_EQ(b.mx, 0.0);
  }
  EXPECT_EQ(paper->stiffness(kR, kL0, true).bending, 0.0);
  EXPECT_GT(moment->stiffness(kR, kL0, true).bending, 0.0);
  EXPECT_EQ(moment->stiffness(kR, kL0, false).bending, 0.0);  // an unbonded contact carries no moment
}

TEST(ParallelBond, BadRadiusOrMomentFactorIsRefusedNamingTheField) {
  for (double lambda : {0.0, -1.0, 2.5}) {
    try {
      parallel_law(lambda);
      FAIL() << lambda;
    } catch (const tbmdem::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("radius_factor"), std::string::npos) << e.what();
    }
  }
  for (double beta : {-0.1, 1.5}) {
    try {
      parallel_law(1.0, kUnbreakable, kUnbreakable, 0.0, kRatio, beta);
      FAIL() << beta;
    } catch (const tbmdem::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("moment_factor"), std::string::npos) << e.what();
    }
  }
}

// A material file selects the law and its optional keys; the keys of the moment
// bond are refused with another law, naming the key and the value.
TEST(ParallelBond, MaterialFileKeysSelectTheRadiusAndMomentFactors) {
  const std::string base = R"(name = "pb"
bond_youngs_modulus_GPa = 50
stiffness_ratio = 0.4
bond_tensile_strength_MPa = 30
bond_shear_strength_MPa = 60
friction = 0.5
density_kg_m3 = 2650
damping_ratio = 0.05
local_damping = 0.7
radius_mm = 1
radius_spread = 0.1
porosity = 0.4
bond_range = 1.05
bond_radius_factor = 1.5
bond_moment_factor = 0.5
)";
  const auto law = make_contact_law(tbmdem::models::parse_dem_material(base + "law = \"parallel-bond\"\n", "pb.toml"));
  EXPECT_TRUE(law->carries_moments());
  EXPECT_NEAR(law->stiffness(kR, kL0, true).bending, section(1.5).bending, 1e-12 * section(1.5).bending);
  try {
    make_contact_law(tbmdem::models::parse_dem_material(base + "law = \"elastic-brittle\"\n", "eb.toml"));
    FAIL();
  } catch (const tbmdem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bond_radius_factor = 1.5"), std::string::npos) << e.what();
  }
}

// An undamped block of ~300 spheres bonded up to 1.4·(r_i + r_j) (bonds longer than
// the spheres' contact, where the tangential and bending modes couple) with random
// velocities and spins, at the automatic Δt = 0.5·Δt_crit: the modified energy
// stays within 1e-3 over 10,000 steps — the estimate bounds the rotational modes too.
TEST(ParallelBond, UndampedBlockWithLongBondsConservesEnergyAtTheAutomaticTimeStep) {
  std::vector<SphereSpec> spheres = make_spheres(cube_packing(300, kR), kRockDensity);
  randomize_motion(spheres, 0.05);
  Simulation sim(spheres, parallel_law(1.0));
  ASSERT_GT(sim.bond_pairs_within(1.4), 4 * spheres.size());  // coordination above 8
  sim.run(1);
  const double e0 = sim.energy().total();
  double drift = 0.0;
  for (int chunk = 0; chunk < 100; ++chunk) {
    sim.run(100);
    drift = std::max(drift, std::abs(sim.energy().total() - e0) / e0);
  }
  EXPECT_LT(drift, 1e-3);
  std::printf("long-bond block: %zu spheres, Δt %.3g s, max |ΔE|/E0 = %.2e\n", sim.size(), sim.time_step(), drift);
}

}  // namespace parallel_bond_test

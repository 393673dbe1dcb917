// The virtual triaxial cell against closed forms: the Mohr–Coulomb envelope through two
// peaks; the servo holding σ3 on the lateral walls; the elastic stage at constant σ3
// (Δσ1 = E Δε1, the same E as the unconfined prism); confinement strengthening the
// rock; the same result on any thread count; bad options refused by name.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>

#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/models/validation.hpp"
#include "tbmdem/scenes/triaxial_compression.hpp"

using namespace tbmdem::dem;

namespace {
constexpr double kSigma3 = 10e6;

// An elastic-brittle granite of the shipped kind (E_c 60 GPa, σ_b 30 MPa, τ_b 60 MPa).
LabMaterial granite() {
  LabMaterial m;
  m.law = make_elastic_brittle_law({60e9, 0.3, 30e6, 60e6}, {60e9, 0.3, 0.5}, {0.05});
  m.assembly.radii = {2.7e-3, 0.1};
  m.local_damping = 0.7;
  return m;
}

TriaxialTestResult triaxial(double sigma3, int threads = 2) {
  TriaxialTestOptions o;
  o.shape.particles_across = 7.0;
  o.strain_rate = 1.0;
  o.confining_stress = sigma3;
  tbb::task_arena arena(threads);
  return run_triaxial_test(granite(), o, &arena);
}

const TriaxialTestResult& confined() {
  static const TriaxialTestResult r = triaxial(kSigma3);
  return r;
}
const TriaxialTestResult& unconfined() {
  static const TriaxialTestResult r = triaxial(0.0);
  return r;
}
}  // namespace

// σ1 = UCS + N σ3 with N = (1 + sin φ)/(1 − sin φ), UCS = 2c cos φ/(1 − sin φ): the
// envelope through two such peaks gives φ and c back.
TEST(MohrCoulomb, EnvelopeThroughTwoPeaksIsTheClosedForm) {
  const double phi = 50.0 * kPi / 180.0, c = 20e6;
  const double n = (1.0 + std::sin(phi)) / (1.0 - std::sin(phi));
  const double ucs = 2.0 * c * std::cos(phi) / (1.0 - std::sin(phi));
  const MohrCoulombEnvelope e = mohr_coulomb_through(ucs, ucs + n * kSigma3, kSigma3);
  EXPECT_NEAR(e.friction_angle, phi, 1e-12);
  EXPECT_NEAR(e.cohesion / c, 1.0, 1e-12);
  EXPECT_NEAR(e.passive_ratio, n, 1e-12);
  // φ = 0 (σ1 = UCS + σ3) and an unconfined "confined" test make no envelope.
  EXPECT_THROW(mohr_coulomb_through(ucs, ucs + kSigma3, kSigma3), tbmdem::SimulationError);
  EXPECT_THROW(mohr_coulomb_through(ucs, ucs + n * kSigma3, 0.0), tbmdem::SimulationError);
}

// Consolidation takes steps; from then to the peak every sample's lateral stress is σ3
// within 1 %, and the peak is at a confined failure (bonds broken, strain past elastic).
TEST(TriaxialTest, TheCellHoldsTheConfiningStressToThePeak) {
  const TriaxialTestResult& r = confined();
  EXPECT_GT(r.consolidation_steps, 0u);
  ASSERT_GT(r.curve.size(), 20u);
  std::size_t peak = 0;
  for (std::size_t k = 0; k < r.curve.size(); ++k)
    if (r.curve[k].axial_stress - r.curve[k].lateral_stress > r.curve[peak].axial_stress - r.curve[peak].lateral_stress)
      peak = k;
  for (std::size_t k = 0; k <= peak; ++k) EXPECT_NEAR(r.curve[k].lateral_stress / kSigma3, 1.0, 0.01) << "sample " << k;
  EXPECT_NEAR(r.lateral_stress_at_peak / kSigma3, 1.0, 0.01);
  EXPECT_GT(r.broken_tension + r.broken_shear, 0u);
  // The unconfined cell's walls only follow the prism: they hold (almost) nothing.
  for (const auto& p : unconfined().curve) EXPECT_LT(std::abs(p.lateral_stress), 0.01 * unconfined().peak_axial_stress);
}

// Linear elastic at constant σ3: Δσ1 = E Δε1 whatever σ3 is, so before damage the
// confined and the unconfined prism rise with one modulus.
TEST(TriaxialTest, ElasticStageRisesWithTheUnconfinedModulus) {
  EXPECT_GT(unconfined().deviatoric_modulus, 1e9);
  EXPECT_NEAR(confined().deviatoric_modulus / unconfined().deviatoric_modulus, 1.0, 0.10);
}

// Friction makes confinement pay more than itself: σ1 − UCS > σ3 (φ > 0), and for bonded
// spheres with μ 0.5 the envelope lies between a frictionless and a steep rock.
TEST(TriaxialTest, ConfinementStrengthensTheRock) {
  const double ucs = unconfined().peak_axial_stress, sigma1 = confined().peak_axial_stress;
  EXPECT_GT(sigma1 - ucs, kSigma3);
  const MohrCoulombEnvelope e = mohr_coulomb_through(ucs, sigma1, confined().lateral_stress_at_peak);
  EXPECT_GT(e.friction_angle * 180.0 / kPi, 20.0);
  EXPECT_LT(e.friction_angle * 180.0 / kPi, 70.0);
  EXPECT_GT(e.cohesion, 0.05 * ucs);
}

TEST(TriaxialTest, OneAndTwoThreadsGiveTheSameTest) {
  const TriaxialTestResult one = triaxial(kSigma3, 1);
  EXPECT_EQ(one.steps, confined().steps);
  EXPECT_EQ(one.peak_axial_stress, confined().peak_axial_stress);
  EXPECT_EQ(one.broken_tension, confined().broken_tension);
  EXPECT_EQ(one.curve.back().volumetric_strain, confined().curve.back().volumetric_strain);
}

TEST(TriaxialTest, BadOptionsAreRefusedByName) {
  TriaxialTestOptions o;
  o.confining_stress = -1e6;
  try {
    o.validate();
    FAIL() << "a negative confining stress was accepted";
  } catch (const tbmdem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("confining stress (Pa) = -1e+06 is not allowed"), std::string::npos)
        << e.what();
  }
  o = {};
  o.servo_gain = 1.0;
  EXPECT_THROW(o.validate(), tbmdem::InputError);
}

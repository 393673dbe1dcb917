// The virtual laboratory against what dimensional analysis demands of it
//: E ∝ E_c, UCS and BTS ∝ σ_b at fixed ratios, ν falling with k_t/k_n,
// the same E from the UCS and the Brazilian set-ups, too-small specimens refused.
// Same seed in every comparison (common random numbers): the packings are equal.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cstdio>

#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/models/validation.hpp"
#include "tbmdem/scenes/brazilian_disc.hpp"
#include "tbmdem/scenes/uniaxial_compression.hpp"

using namespace tbmdem::dem;

namespace {
constexpr double kEc = 60e9, kSigma = 30e6, kTau = 60e6, kFriction = 0.5, kDamping = 0.05;
constexpr double kUnbreakable = 1e15;

LabMaterial material(double ec, double ratio, double sigma, double tau, double radius = 2.7e-3) {
  LabMaterial m;
  m.law = make_elastic_brittle_law({ec, ratio, sigma, tau}, {ec, ratio, kFriction}, {kDamping});
  m.assembly.radii = {radius, 0.1};
  m.local_damping = 0.7;
  return m;
}

UniaxialTestResult ucs(const LabMaterial& m, double across, double max_strain = 0.05) {
  UniaxialTestOptions o;
  o.shape.particles_across = across;
  o.loading.strain_rate = 1.0;
  o.loading.max_strain = max_strain;
  tbb::task_arena arena(2);
  return run_uniaxial_compression_test(m, o, &arena);
}

BrazilianTestResult brazilian(const LabMaterial& m, double across, double max_strain = 0.05) {
  BrazilianTestOptions o;
  o.shape.particles_across = across;
  o.loading.strain_rate = 1.0;
  o.loading.max_strain = max_strain;
  tbb::task_arena arena(2);
  return run_brazilian_test(m, o, &arena);
}
}  // namespace

// Forces are linear in E_c at fixed strain, strengths do not depend on it, so the
// curve's rising part scales with E_c and the tangent at 50 % of the peak doubles.
TEST(LabScaling, YoungsModulusDoublesWithBondModulus) {
  const auto a = ucs(material(kEc, 0.3, kSigma, kTau), 8);
  const auto b = ucs(material(2 * kEc, 0.3, kSigma, kTau), 8);
  std::printf("E(E_c) = %.3f GPa, E(2 E_c) = %.3f GPa, ratio %.4f\n", a.youngs_modulus / 1e9, b.youngs_modulus / 1e9,
              b.youngs_modulus / a.youngs_modulus);
  EXPECT_NEAR(b.youngs_modulus / a.youngs_modulus, 2.0, 0.04);  // within 2 %
  EXPECT_NEAR(b.ucs / a.ucs, 1.0, 0.05);                        // strength set by σ_b, τ_b
}

// Doubling σ_b and τ_b (fixed τ_b/σ_b, fixed E_c) doubles the strain at which bonds
// fail and, with it, every stress of the failure process: UCS and BTS double.
TEST(LabScaling, StrengthsDoubleWithBondStrengthsAtFixedRatios) {
  const auto ua = ucs(material(kEc, 0.3, kSigma, kTau), 8);
  const auto ub = ucs(material(kEc, 0.3, 2 * kSigma, 2 * kTau), 8);
  const auto ba = brazilian(material(kEc, 0.3, kSigma, kTau), 10);
  const auto bb = brazilian(material(kEc, 0.3, 2 * kSigma, 2 * kTau), 10);
  std::printf("UCS %.2f -> %.2f MPa (x%.4f), BTS %.3f -> %.3f MPa (x%.4f)\n", ua.ucs / 1e6, ub.ucs / 1e6,
              ub.ucs / ua.ucs, ba.bts / 1e6, bb.bts / 1e6, bb.bts / ba.bts);
  EXPECT_NEAR(ub.ucs / ua.ucs, 2.0, 0.1);  // 5 %
  EXPECT_NEAR(bb.bts / ba.bts, 2.0, 0.1);
  EXPECT_NEAR(ub.youngs_modulus / ua.youngs_modulus, 1.0, 0.03);
}

// A stiffer shear spring resists the sideways motion that lets the specimen bulge:
// ν falls as k_t/k_n rises (elastic specimen, small strain).
TEST(LabScaling, PoissonRatioFallsAsStiffnessRatioRises) {
  double last = 1.0;
  for (double ratio : {0.05, 0.2, 0.5, 1.0}) {
    const auto r = ucs(material(kEc, ratio, kUnbreakable, kUnbreakable), 8, 4e-4);
    std::printf("k_t/k_n = %.2f: nu = %.4f, E = %.2f GPa\n", ratio, r.poisson_ratio, r.youngs_modulus / 1e9);
    EXPECT_LT(r.poisson_ratio, last - 0.01) << "k_t/k_n = " << ratio;
    last = r.poisson_ratio;
  }
}

// One elastic material, two set-ups: the UCS cylinder (mid-height gauges) and the
// Brazilian disc (central gauge fitted to the closed-form diametral field, with
// the UCS's ν) measure the same Young's modulus within 5 %.
TEST(LabScaling, ElasticSpecimenGivesTheSameModulusInUcsAndBrazilianSetUps) {
  const LabMaterial m = material(kEc, 0.3, kUnbreakable, kUnbreakable);
  const auto u = ucs(m, 14, 5e-4);
  const auto b = brazilian(m, 14, 5e-4);
  const double e_bz = brazilian_youngs_modulus(b, u.poisson_ratio);
  std::printf("E_ucs = %.3f GPa (nu %.4f), E_brazilian = %.3f GPa, ratio %.4f\n", u.youngs_modulus / 1e9,
              u.poisson_ratio, e_bz / 1e9, e_bz / u.youngs_modulus);
  EXPECT_NEAR(e_bz / u.youngs_modulus, 1.0, 0.05);
}

// One set of micro-parameters at every radius a graded cutting block uses: k_n = E_c·A/L0
// and strengths σ_b·A with A = π r_min² make the law resolution-independent, so a specimen
// of the same size in particle diameters gives the same E, UCS and BTS at the fine radius
// (1 mm), the paper's (2.7 mm) and the coarse (4 mm): E and BTS within 3 %, UCS within 6 %
// (measured +3.0 % and +4.2 %, not monotonic in r: the generator's packings at two scales
// are not exact copies, and the UCS of an 8-across specimen moves by a few per cent from
// one packing to the next; inertia, ∝ r² against the elastic forces at a fixed strain
// rate, would grow with r).
TEST(LabScaling, OneMaterialGivesTheSamePropertiesAtEveryRadius) {
  const auto u27 = ucs(material(kEc, 0.3, kSigma, kTau, 2.7e-3), 8);
  const auto b27 = brazilian(material(kEc, 0.3, kSigma, kTau, 2.7e-3), 10);
  for (const double radius : {1.0e-3, 4.0e-3}) {
    const auto u = ucs(material(kEc, 0.3, kSigma, kTau, radius), 8);
    const auto b = brazilian(material(kEc, 0.3, kSigma, kTau, radius), 10);
    std::printf("r %.1f mm: UCS %.2f MPa (2.7 mm: %.2f), E %.3f GPa (%.3f), BTS %.3f MPa (%.3f)\n", radius * 1e3,
                u.ucs / 1e6, u27.ucs / 1e6, u.youngs_modulus / 1e9, u27.youngs_modulus / 1e9, b.bts / 1e6,
                b27.bts / 1e6);
    EXPECT_NEAR(u.ucs / u27.ucs, 1.0, 0.06) << radius;
    EXPECT_NEAR(u.youngs_modulus / u27.youngs_modulus, 1.0, 0.03) << radius;
    EXPECT_NEAR(b.bts / b27.bts, 1.0, 0.03) << radius;
  }
}

// A specimen a handful of spheres across means nothing: refused with a sentence.
TEST(LabScaling, TooSmallSpecimensAreRefused) {
  UniaxialTestOptions o;
  o.shape.particles_across = 4;
  try {
    run_uniaxial_compression_test(material(kEc, 0.3, kSigma, kTau), o);
    FAIL() << "a 4-particle specimen was accepted";
  } catch (const tbmdem::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("particles across"), std::string::npos) << what;
    EXPECT_NE(what.find("4"), std::string::npos) << what;
    EXPECT_NE(what.find("[6, 200]"), std::string::npos) << what;
  }
}

// Quasi-static: halving the strain rate moves the UCS peak by less than 2 %.
// One specimen's peak is a chaotic quantity (which bond chain fails first): at 8
// spheres across, one packing's peak moves by up to ±3 % between any two rates
// (1, 0.5, 0.25, 0.125 /s give 65.2, 65.9, 63.7, 64.9 MPa), with no trend, while
// packings differ by 20 %. The rate effect is therefore measured on the mean of
// three packings, the way the lab properties are reported, for the shipped granite
// (data/materials/granite-initial.toml: 60.35 against 60.02 MPa, -0.55 %).
TEST(LabScaling, HalvingTheStrainRateMovesTheUcsPeakLessThanTwoPercent) {
  LabMaterial m = material(76.5e9, 0.19, 33e6, 66e6);
  m.law = make_elastic_brittle_law({76.5e9, 0.19, 33e6, 66e6}, {76.5e9, 0.19, 0.879}, {kDamping});
  tbb::task_arena arena(2);
  auto mean_ucs = [&](double strain_rate) {
    double sum = 0;
    for (std::uint64_t seed : {1, 2, 3}) {
      UniaxialTestOptions o;
      o.shape.particles_across = 8;
      o.seed = seed;
      o.loading.strain_rate = strain_rate;
      sum += run_uniaxial_compression_test(m, o, &arena).ucs;
    }
    return sum / 3;
  };
  const double fast = mean_ucs(0.5);
  const double slow = mean_ucs(0.25);
  std::printf("mean UCS of 3 packings at 0.5/s %.3f MPa, at 0.25/s %.3f MPa (%.2f %%)\n", fast / 1e6, slow / 1e6,
              100 * (slow / fast - 1));
  EXPECT_NEAR(slow / fast, 1.0, 0.02);
}

// A valid Brazilian test splits the disc from its centre: the first central break
// comes before the peak and what breaks at the jaws before it is local crushing
// (the check is reported by every run; here it must hold for the shipped granite).
// The stricter "very first bond breaks in the centre" does not hold for the paper's
// plain law: a few bonds under the jaws go first (tests/lab/lab_scaling_test.cpp's record).
TEST(LabScaling, BrazilianDiscOfTheShippedGraniteSplitsFromTheCentre) {
  LabMaterial m = material(76.5e9, 0.19, 33e6, 66e6);  // data/materials/granite-initial.toml
  const auto r = brazilian(m, 10);
  std::printf("jaw breaks before the first central one: %zu of %zu bonds; first central break at %.2f of the peak\n",
              r.jaw_breaks_before_centre, r.bonds, r.centre_crack_load_fraction);
  EXPECT_TRUE(r.splits_from_centre);
  EXPECT_LT(r.centre_crack_load_fraction, 0.95);
  EXPECT_LE(r.jaw_breaks_before_centre, r.bonds / 100);
}

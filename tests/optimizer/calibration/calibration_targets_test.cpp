// Targets, residuals and the held-out statistics against hand-computed values;
// bad targets refused with one sentence before any simulation.
#include "tbmdem/calibration/calibration_targets.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tbmdem/calibration/calibration.hpp"
#include "tbmdem/models/validation.hpp"

using namespace tbmdem::calibration;
using tbmdem::InputError;

namespace {
tbmdem::models::Rock granite() {
  tbmdem::models::Rock r;
  r.name = "granite";
  r.ucs = 147.3e6;
  r.bts = 10.2e6;
  r.youngs_modulus = 40e9;
  r.poisson_ratio = 0.24;
  r.density = 2650;
  r.friction_coefficient = 0.879;
  return r;
}

tbmdem::dem::LabProperties properties(double ucs_MPa, double bts_MPa, double e_GPa, double nu) {
  tbmdem::dem::LabProperties p;
  p.ucs = ucs_MPa * 1e6;
  p.bts = bts_MPa * 1e6;
  p.youngs_modulus = e_GPa * 1e9;
  p.poisson_ratio = nu;
  return p;
}
}  // namespace

TEST(CalibrationTargets, RelativeResidualsAreWeighted) {
  CalibrationTargets t = targets_from_rock(granite());
  t.weights = {0.5, 1.0, 2.0, 1.0};
  const auto r = t.residuals(properties(73.65, 10.2, 44.0, 0.18));
  EXPECT_NEAR(r[0], 0.5 * (0.5 - 1.0), 1e-12);
  EXPECT_NEAR(r[1], 0.0, 1e-12);
  EXPECT_NEAR(r[2], 2.0 * 0.1, 1e-12);
  EXPECT_NEAR(r[3], -0.25, 1e-12);
}

TEST(CalibrationTargets, ToleranceIsRelativeForStrengthsAndAbsoluteForPoisson) {
  CalibrationTargets t = targets_from_rock(granite());
  t.relative_tolerance = 0.05;
  t.poisson_tolerance = 0.02;
  EXPECT_TRUE(t.within_tolerance(properties(147.3 * 1.04, 10.2 * 0.96, 41.0, 0.255)));
  EXPECT_FALSE(t.within_tolerance(properties(147.3 * 1.06, 10.2, 40.0, 0.24)));
  EXPECT_FALSE(t.within_tolerance(properties(147.3, 10.2, 40.0, 0.265)));
  t.weights[0] = 0.0;  // a dropped property does not count
  EXPECT_TRUE(t.within_tolerance(properties(50.0, 10.2, 40.0, 0.24)));
}

TEST(CalibrationTargets, BadTargetsAreRefused) {
  auto rock = granite();
  rock.poisson_ratio = 0.5;
  EXPECT_THROW(targets_from_rock(rock), InputError);
  rock = granite();
  rock.bts = 200e6;
  EXPECT_THROW(targets_from_rock(rock), InputError);
  CalibrationTargets t = targets_from_rock(granite());
  t.target.bts = t.target.ucs * 1.1;
  try {
    t.validate();
    FAIL() << "BTS > UCS accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("target bts_MPa = 162.03", 0), 0u) << e.what();
  }
  t = targets_from_rock(granite());
  t.weights = {0, 0, 0, 0};
  EXPECT_THROW(t.validate(), InputError);
  t.weights = {1, -1, 1, 1};
  EXPECT_THROW(t.validate(), InputError);
}

TEST(HeldOutStatistics, MeanSampleSpreadAndErrorOfTheMean) {
  const CalibrationTargets t = targets_from_rock(granite());
  const auto h = held_out_statistics(
      t, {2, 3, 4}, {properties(140, 10, 38, 0.22), properties(150, 11, 40, 0.24), properties(160, 9, 42, 0.26)});
  EXPECT_NEAR(h.mean[0], 150.0, 1e-9);
  EXPECT_NEAR(h.spread[0], 10.0, 1e-9);  // sample standard deviation of 140, 150, 160
  EXPECT_NEAR(h.spread[1], 1.0, 1e-9);
  EXPECT_NEAR(h.min[2], 38.0, 1e-9);
  EXPECT_NEAR(h.max[3], 0.26, 1e-12);
  EXPECT_NEAR(h.relative_error[0], 150.0 / 147.3 - 1.0, 1e-12);
  EXPECT_NEAR(h.relative_error[3], 0.0, 1e-12);
}

TEST(CalibrationOptions, AHeldOutSeedMustDifferFromTheCalibrationSeed) {
  CalibrationOptions o;
  o.lab.seed = 3;
  o.held_out_seeds = {2, 3};
  EXPECT_THROW(o.validate(), InputError);
  o.held_out_seeds = {4};
  EXPECT_NO_THROW(o.validate());
  o.lab.particles_across = 4;
  EXPECT_THROW(o.validate(), InputError);
}

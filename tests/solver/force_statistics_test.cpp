// The pass statistics of the linear cutting test: mean, spread, peaks and
// the batch-means standard error of the mean, against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tbmdem/scenes/linear_cutting.hpp"

namespace tbmdem::dem::force_statistics_test {  // each suite in its own namespace: the suites are compiled in batches
namespace {

// Four batches of three samples whose batch means are 1, 3, 1, 3 kN (inside each
// batch the values differ, so sd/√n and the batch error differ): mean 2, batch means'
// sample variance 4/3, standard error √(4/3 / 4) = 1/√3.
TEST(ForceStatistics, BatchMeansStandardErrorMatchesTheHandValue) {
  const std::vector<double> v = {0.0, 1.0, 2.0, 2.0, 3.0, 4.0, 1.0, 1.0, 1.0, 3.0, 3.0, 3.0};
  const ForceStatistics s = force_statistics(v, 3);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_EQ(s.batches, 4u);
  EXPECT_NEAR(s.standard_error, 1.0 / std::sqrt(3.0), 1e-15);
  EXPECT_DOUBLE_EQ(s.maximum, 4.0);
  EXPECT_DOUBLE_EQ(s.percentile95, 4.0);  // nearest rank ⌈0.95·12⌉ = 12
  // Sample standard deviation of the twelve values: Σ(x − 2)² = 16, /11.
  EXPECT_NEAR(s.standard_deviation, std::sqrt(16.0 / 11.0), 1e-15);
}

// A trailing partial batch counts in the mean but not in the error; a constant
// signal has no error; fewer than two whole batches give no error (batches < 2).
TEST(ForceStatistics, PartialBatchesAndTooFewBatches) {
  const ForceStatistics partial = force_statistics({1.0, 1.0, 3.0, 3.0, 10.0}, 2);
  EXPECT_DOUBLE_EQ(partial.mean, 18.0 / 5.0);
  EXPECT_EQ(partial.batches, 2u);
  EXPECT_NEAR(partial.standard_error, 1.0, 1e-15);  // batch means 1, 3: sd √2, /√2

  const ForceStatistics constant = force_statistics(std::vector<double>(100, 7.0), 10);
  EXPECT_EQ(constant.batches, 10u);
  EXPECT_EQ(constant.standard_error, 0.0);

  const ForceStatistics short_part = force_statistics({1.0, 2.0, 3.0}, 2);
  EXPECT_EQ(short_part.batches, 0u);
  EXPECT_EQ(short_part.standard_error, 0.0);
  EXPECT_EQ(force_statistics({}, 5).mean, 0.0);
  EXPECT_EQ(force_statistics({4.0, 5.0}, 0).batches, 2u);  // batch of 0 samples taken as 1
}

}  // namespace
}  // namespace tbmdem::dem::force_statistics_test

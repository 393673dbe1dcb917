// Common random numbers make the objective a function: the same point gives bitwise
// the same properties on 1 or 2 threads and alone or in a parallel batch; a
// repeated point comes from the cache without a simulation.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>

#include "lab_material.hpp"
#include "tbmdem/calibration/lab_objective.hpp"

using namespace tbmdem;
using namespace tbmdem::calibration;

namespace {
void expect_bitwise_equal(const dem::LabProperties& a, const dem::LabProperties& b) {
  EXPECT_EQ(a.ucs, b.ucs);
  EXPECT_EQ(a.bts, b.bts);
  EXPECT_EQ(a.youngs_modulus, b.youngs_modulus);
  EXPECT_EQ(a.poisson_ratio, b.poisson_ratio);
}
}  // namespace

TEST(LabObjective, DeterministicAcrossThreadsAndBatchesAndCached) {
  const MicroParameters parameters(test::small_granite_like(), default_unknowns("elastic-brittle", false, false));
  dem::LabPropertiesOptions lab;
  lab.particles_across = 6;
  std::vector<double> x = parameters.log_values(), y = x;
  y[1] += 0.1;  // another k_t/k_n
  tbb::task_arena one(1), two(2);
  LabObjective serial(parameters, lab, one), parallel(parameters, lab, two);
  const auto a = serial.evaluate(x);
  const auto batch = parallel.evaluate(std::vector<std::vector<double>>{y, x, y});  // y twice: simulated once
  EXPECT_EQ(parallel.simulations(), 2u);
  expect_bitwise_equal(a, batch[1]);
  expect_bitwise_equal(batch[0], batch[2]);
  EXPECT_NE(batch[0].poisson_ratio, batch[1].poisson_ratio);
  const auto again = parallel.evaluate(x);
  EXPECT_EQ(parallel.simulations(), 2u);
  EXPECT_GE(parallel.cache_hits(), 1u);
  expect_bitwise_equal(a, again);
}

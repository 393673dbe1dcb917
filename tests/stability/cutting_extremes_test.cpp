// The linear cutting test at the ends of its inputs, on small coarse
// scenes (seconds each, Release only): the deepest penetration allowed, a spacing
// equal to the tip width, a spacing wider than the default block, a bed without
// bonds, and the bitwise determinism of a cut on 1 and 2 threads and resumed from a
// checkpoint. (Spheres ten times smaller: tiny_scene_test.cpp.)
#include <gtest/gtest.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "common/small_cutting_scene.hpp"
#include "tbmdem/models/validation.hpp"
#include "tbmdem/scenes/cutting_speed.hpp"
#include "tbmdem/scenes/linear_cutting.hpp"

using namespace tbmdem::dem;

namespace {

using tbmdem::test::small_cutter;

LabMaterial rock(bool bonded = true) { return tbmdem::test::small_scene_rock(bonded); }

LinearCuttingOptions scene(double spacing, double penetration) {
  LinearCuttingOptions o;
  o.spacing = spacing;
  o.penetration = penetration;
  o.speed = 10.0;
  o.margins.steady_length = 0.03;
  o.margins.side = 0.02;
  o.margins.below = 0.03;
  return o;
}

LinearCuttingResult cut(const LabMaterial& m, const LinearCuttingOptions& o, int threads = 2) {
  tbb::task_arena arena(threads);
  return run_linear_cutting_test(m, small_cutter(), o, &arena);
}

bool finite_and_positive(const PassResult& p) {
  return std::isfinite(p.normal.mean) && std::isfinite(p.rolling.mean) && std::isfinite(p.side.mean) &&
         std::isfinite(p.specific_energy) && p.normal.mean > 0.0 && p.rolling.mean > 0.0 && p.steady_samples > 10;
}

std::string refusal(const LinearCuttingOptions& o) {
  try {
    o.validate(small_cutter());
  } catch (const tbmdem::InputError& e) {
    return e.what();
  }
  return {};
}

void print(const char* what, const LinearCuttingResult& r) {
  std::printf(
      "%s: %zu spheres, block %.0f x %.0f x %.0f mm; pass 1 F_N %.3f F_R %.3f kN; pass 2 F_N %.3f F_R %.3f kN\n", what,
      r.particles, r.block_length * 1e3, r.block_width * 1e3, r.block_depth * 1e3, r.pass1.normal.mean / 1e3,
      r.pass1.rolling.mean / 1e3, r.pass2.normal.mean / 1e3, r.pass2.rolling.mean / 1e3);
}

}  // namespace

// p = R/10 (the deepest allowed): forces finite and positive, F_R < F_N, and more
// normal force than the 4 mm cut of the same scene needs (measured 20.8 against
// 13.3 kN, tests/lab: the rise with p); a hair deeper is refused with a sentence.
TEST(CuttingExtremes, PenetrationOfATenthOfTheCutterRadius) {
  const double R = 0.5 * small_cutter().diameter;
  LinearCuttingOptions deep = scene(0.03, 0.1 * R);
  deep.second_pass = false;
  deep.margins.steady_length = 0.02;
  const auto d = cut(rock(), deep);
  print("p = R/10", d);
  EXPECT_TRUE(finite_and_positive(d.pass1));
  EXPECT_LT(d.pass1.rolling.mean, d.pass1.normal.mean);
  EXPECT_GT(d.pass1.normal.mean, 10e3);
  deep.penetration = 0.1 * R * 1.01;
  const std::string m = refusal(deep);
  EXPECT_NE(m.find("penetration (m) = "), std::string::npos) << m;
  EXPECT_NE(m.find("it must be in"), std::string::npos) << m;
}

// S = T: the second groove overlaps the first's crushed zone. Both passes give finite,
// positive forces, and the relieved pass needs no more normal force than the
// unrelieved one (paper Fig. 17: F_N at small S/p lies below the unrelieved value).
// Narrower than the tip is refused.
TEST(CuttingExtremes, SpacingEqualToTheTipWidth) {
  const double T = small_cutter().tip_width;
  const auto r = cut(rock(), scene(T, 0.004));
  print("S = T", r);
  EXPECT_TRUE(finite_and_positive(r.pass1));
  EXPECT_TRUE(finite_and_positive(r.pass2));
  EXPECT_LT(r.pass2.normal.mean, r.pass1.normal.mean);
  const std::string m = refusal(scene(0.99 * T, 0.004));
  EXPECT_NE(m.find("spacing (m) = "), std::string::npos) << m;
}

// A spacing wider than the default block: the scene-sized block grows to hold both
// grooves with their side margins (the second pass is then unrelieved: it reads no less
// than the first; on this fast scene, 10 m/s, it reads more — pass 2 / pass 1 F_N over
// packings 1-4: 1.59, 1.19, 1.65, 1.44; 1.11, 1.05, 1.77, 1.49 without sleeping; 1.3, 2.0,
// 1.9, 1.9 with the block before loose grains were left out and debris cleared between
// passes — a cause not yet found); the paper's fixed block refuses it with a sentence,
// and a spacing above the cutter's diameter is refused.
TEST(CuttingExtremes, SpacingWiderThanTheBlockGrowsTheBlockOrIsRefused) {
  const double S = 0.09;  // wider than the 70 mm a 30 mm spacing gets
  LinearCuttingOptions o = scene(S, 0.003);
  o.margins.steady_length = 0.02;
  const auto r = cut(rock(), o);
  print("S = 90 mm", r);
  EXPECT_GT(r.block_width, S + 2.0 * o.margins.side);
  EXPECT_NEAR(r.second_cut_y - r.first_cut_y, S, 1e-12);
  EXPECT_GE(r.block_width - r.second_cut_y, o.margins.side);
  EXPECT_GE(r.first_cut_y, o.margins.side);
  EXPECT_TRUE(finite_and_positive(r.pass1));
  EXPECT_TRUE(finite_and_positive(r.pass2));
  EXPECT_GT(r.pass2.normal.mean, 0.9 * r.pass1.normal.mean);  // not relieved
  LinearCuttingOptions paper = o;
  paper.paper_block = true;
  paper.paper.width = 0.05;  // a narrow fixed block: S + T = 0.055 m does not fit
  paper.spacing = 0.045;
  const std::string m = refusal(paper);
  EXPECT_NE(m.find("does not fit the 0.05 m wide paper block"), std::string::npos) << m;
  paper.paper_block = false;
  paper.spacing = 0.11;  // above 2R = 0.1 m
  EXPECT_NE(refusal(paper).find("spacing (m) = 0.11"), std::string::npos) << refusal(paper);
}

// Sand: the same spheres without bonds. No bond exists or breaks, the forces are
// finite and positive and far below the bonded rock's.
TEST(CuttingExtremes, MaterialWithoutBonds) {
  LinearCuttingOptions o = scene(0.03, 0.004);
  o.second_pass = false;
  const auto sand = cut(rock(false), o);
  print("sand", sand);
  EXPECT_EQ(sand.bonds, 0u);
  EXPECT_EQ(sand.pass1.broken_bonds_tension + sand.pass1.broken_bonds_shear, 0u);
  EXPECT_TRUE(finite_and_positive(sand.pass1));
  EXPECT_LT(sand.pass1.rolling.mean, sand.pass1.normal.mean);
}

// A cut on 1 thread, on 2 threads, and on 2 threads killed at a checkpoint and
// resumed, ends in the same bits (engine state hash, force means, history).
TEST(CuttingExtremes, OneThreadTwoThreadsAndResumedCutsGiveTheSameBits) {
  LinearCuttingOptions o = scene(0.03, 0.003);
  o.margins.steady_length = 0.01;
  o.margins.below = 0.02;
  const auto one = cut(rock(), o, 1);
  const auto two = cut(rock(), o, 2);
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("tbmdem_stability_" + std::to_string(::getpid()) + ".ckpt");
  LinearCuttingOptions killed = o;
  killed.checkpoint.file = file;
  killed.checkpoint.every_seconds = 1e9;
  killed.checkpoint.stop_after_step = one.steps / 2;
  const auto first = cut(rock(), killed, 2);
  ASSERT_TRUE(first.interrupted);
  killed.checkpoint.stop_after_step = 0;
  killed.checkpoint.resume = true;
  const auto resumed = cut(rock(), killed, 2);
  std::filesystem::remove(file);
  ASSERT_TRUE(resumed.resumed);
  std::printf("%zu steps; state hash %016llx (1 thread), %016llx (2), %016llx (resumed)\n", one.steps,
              (unsigned long long)one.state_hash, (unsigned long long)two.state_hash,
              (unsigned long long)resumed.state_hash);
  for (const auto* r : {&two, &resumed}) {
    EXPECT_EQ(r->state_hash, one.state_hash);
    EXPECT_EQ(r->steps, one.steps);
    EXPECT_EQ(r->pass1.normal.mean, one.pass1.normal.mean);
    EXPECT_EQ(r->pass2.rolling.mean, one.pass2.rolling.mean);
    ASSERT_EQ(r->history.size(), one.history.size());
    for (std::size_t k = 0; k < one.history.size(); ++k) ASSERT_EQ(r->history[k].normal, one.history[k].normal) << k;
  }
}

// A cutter 100 times slower than the default against the default's packing-seed
// scatter (3 seeds): the means must agree within twice the seeds' standard deviation.
// The default is the presets' quasi-static speed, 0.27 v* (0.627 m/s for this rock,
// cutting_speed.hpp); the scene's own 10 m/s (4.3 v*) is not quasi-static and fails
// this check (docs/studies/2026-12-12-cut-shortcuts/README.md). 100 times the steps: a benchmark, not a test —
// run by tests/benchmarks/slow_cutter.sh (TBMDEM_SLOW_FACTOR=10 for a quicker look,
// TBMDEM_SLOW_BASE_M_S for another default speed, TBMDEM_SLOW_SEEDS=1,2,3 for the
// slow cut's mean over those packings instead of seed 1 alone, TBMDEM_SLOW_CHECKPOINT_DIR
// for cuts that checkpoint there every 5 minutes and resume when started again: the 100×
// cut is hours per packing, hours; a finished cut keeps its last checkpoint,
// so a later start, e.g. for the three slow packings' mean, makes at most 5 minutes of it again;
// TBMDEM_SLOW_THREADS, 2 by default, for one packing per core in separate runs — same bits).
TEST(CuttingExtremes, DISABLED_SlowCutterAgreesWithTheDefaultWithinTheSeedScatter) {
  const char* env = std::getenv("TBMDEM_SLOW_FACTOR");
  const double factor = env ? std::atof(env) : 100.0;
  const char* base = std::getenv("TBMDEM_SLOW_BASE_M_S");
  using tbmdem::test::kSmallSceneBondModulus, tbmdem::test::kSmallSceneBondStrength;
  const double v_star = kSmallSceneBondStrength / std::sqrt(rock().assembly.density * kSmallSceneBondModulus);
  LinearCuttingOptions o = scene(0.03, 0.004);
  o.speed = base && *base ? std::atof(base) : kQuasiStaticSpeedNumber * v_star;
  o.second_pass = false;
  o.margins.steady_length = 0.02;
  const char* checkpoints = std::getenv("TBMDEM_SLOW_CHECKPOINT_DIR");
  const char* threads_env = std::getenv("TBMDEM_SLOW_THREADS");
  const int threads = threads_env && *threads_env ? std::atoi(threads_env) : 2;
  ASSERT_GE(threads, 1) << "TBMDEM_SLOW_THREADS = " << threads_env;
  const auto cut_seed = [&](std::uint64_t seed) {  // the cut of o at this seed, checkpointed when asked
    o.seed = seed;
    if (checkpoints && *checkpoints) {
      char name[80];
      std::snprintf(name, sizeof name, "cut-%.6g-m-s-seed-%llu.checkpoint", o.speed, (unsigned long long)seed);
      o.checkpoint.file = std::filesystem::path(checkpoints) / name;
      o.checkpoint.resume = true;
    }
    return cut(rock(), o, threads);  // its last checkpoint stays: started again, the cut resumes from it
  };
  double sum_n = 0.0, sum_r = 0.0, sq_n = 0.0, sq_r = 0.0, wall = 0.0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto r = cut_seed(seed);
    std::printf("%.3g m/s, seed %llu: F_N %.3f kN, F_R %.3f kN, %zu steps, %.1f s\n", o.speed, (unsigned long long)seed,
                r.pass1.normal.mean / 1e3, r.pass1.rolling.mean / 1e3, r.steps, r.wall_seconds);
    sum_n += r.pass1.normal.mean, sum_r += r.pass1.rolling.mean, wall += r.wall_seconds / 3.0;
    sq_n += r.pass1.normal.mean * r.pass1.normal.mean, sq_r += r.pass1.rolling.mean * r.pass1.rolling.mean;
  }
  const double mean_n = sum_n / 3.0, mean_r = sum_r / 3.0;
  const double sd_n = std::sqrt((sq_n - 3.0 * mean_n * mean_n) / 2.0),
               sd_r = std::sqrt((sq_r - 3.0 * mean_r * mean_r) / 2.0);
  std::vector<std::uint64_t> slow_seeds;
  {
    const char* list = std::getenv("TBMDEM_SLOW_SEEDS");
    std::stringstream in(list && *list ? list : "1");
    for (std::string item; std::getline(in, item, ',');) slow_seeds.push_back(std::stoull(item));
  }
  o.speed /= factor;
  double slow_n = 0.0, slow_r = 0.0;
  for (std::uint64_t seed : slow_seeds) {
    const auto slow = cut_seed(seed);
    std::printf("%.3g m/s (x1/%g), seed %llu: F_N %.3f kN, F_R %.3f kN, %zu steps, %.1f s\n", o.speed, factor,
                (unsigned long long)seed, slow.pass1.normal.mean / 1e3, slow.pass1.rolling.mean / 1e3, slow.steps,
                slow.wall_seconds);
    EXPECT_TRUE(finite_and_positive(slow.pass1));
    slow_n += slow.pass1.normal.mean / double(slow_seeds.size());
    slow_r += slow.pass1.rolling.mean / double(slow_seeds.size());
  }
  std::printf(
      "default 3 seeds: F_N %.3f ± %.3f kN, F_R %.3f ± %.3f kN, %.1f s each; slow, mean of %zu seed(s): "
      "F_N %.3f kN, F_R %.3f kN\n",
      mean_n / 1e3, sd_n / 1e3, mean_r / 1e3, sd_r / 1e3, wall, slow_seeds.size(), slow_n / 1e3, slow_r / 1e3);
  EXPECT_LT(std::abs(slow_n - mean_n), 2.0 * sd_n);
  EXPECT_LT(std::abs(slow_r - mean_r), 2.0 * sd_r);
}

// The evaluation cache and the batch layer on tiny DEM cuts (a 100 mm disc in a
// block of a few hundred 3 mm spheres, seconds each): a cached result comes back
// bitwise without simulating, and a batch's results do not depend on how its cuts
// shared the threads.
#include "tbmdem/design/evaluation_cache.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/tbm_program.hpp"
#include "tbmdem/design/evaluation_batch.hpp"
#include "tbmdem/models/preset_files.hpp"
#include "tbmdem/models/units.hpp"

using namespace tbmdem::design;
namespace fs = std::filesystem;

namespace {

DesignInputs tiny_scene() {
  DesignInputs in;
  in.cutter.name = "test disc";
  in.cutter.diameter = 0.100;
  in.cutter.tip_width = 0.010;
  in.cutter.tip_fillet_radius = 0.002;
  in.cutter.flank_half_angle = tbmdem::models::units::from_deg(20.0);
  in.cutter.rated_load = 100e3;
  in.cutter.max_rim_speed = 165.0 / 60.0;
  in.material = tbmdem::models::load_dem_material(fs::path(TBMDEM_SOURCE_DIR) / "data/materials/granite-initial.toml");
  in.scene.radius = 3e-3;
  in.scene.speed = 10.0;
  in.scene.steady_length = 0.03;
  in.scene.side_margin = 0.02;
  in.scene.below_margin = 0.03;
  return in;
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("tbmdem_cache_" + std::to_string(::getpid()));
  TempDir() { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
};

void expect_same(const Evaluation& a, const Evaluation& b) {
  EXPECT_EQ(a.normal, b.normal);
  EXPECT_EQ(a.rolling, b.rolling);
  EXPECT_EQ(a.side, b.side);
  EXPECT_EQ(a.specific_energy, b.specific_energy);
  EXPECT_EQ(a.normal_peak, b.normal_peak);
  EXPECT_EQ(a.unrelieved_normal, b.unrelieved_normal);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.key, b.key);
}

}  // namespace

TEST(EvaluationCache, ARerunReturnsTheSameResultWithoutSimulating) {
  TempDir dir;
  const DesignCase at{0.03, 0.004};
  const DesignCase cases[] = {at, at};  // a repeated case is simulated once
  Evaluation first;
  {
    const Objective dem(tiny_scene(), Fidelity::dem("coarse"));
    const EvaluationCache cache(dir.path);
    const auto r = evaluate_cases(dem, cases, &cache, local_runner(2));
    EXPECT_EQ(dem.simulations(), 1u);
    expect_same(r[0], r[1]);
    EXPECT_FALSE(r[0].from_cache);
    EXPECT_GT(r[0].normal, 0.0);
    EXPECT_GT(r[0].specific_energy, 0.0);
    first = r[0];
    EXPECT_TRUE(fs::exists(cache.entry_file(first.key)));
    EXPECT_TRUE(fs::exists(cache.history_file(first.key)));
  }
  // A new run (new objective, new cache object on the same folder) reads it back.
  const Objective dem(tiny_scene(), Fidelity::dem("coarse"));
  const EvaluationCache cache(dir.path);
  const auto again = evaluate_cases(dem, cases, &cache, local_runner(2));
  EXPECT_EQ(dem.simulations(), 0u);
  expect_same(again[0], first);
  EXPECT_TRUE(again[0].from_cache);
  // Any scene option is part of the key: another packing seed is another entry.
  DesignInputs other = tiny_scene();
  other.scene.seed = 2;
  EXPECT_NE(Objective(other, Fidelity::dem("coarse")).canonical(at).key, first.key);
  // Every micro-parameter of the rock is part of it too: the bond strength or the friction alone.
  DesignInputs weaker = tiny_scene();
  weaker.material.bond_tensile_strength *= 0.9;
  EXPECT_NE(Objective(weaker, Fidelity::dem("coarse")).canonical(at).key, first.key);
  DesignInputs smoother = tiny_scene();
  smoother.material.friction *= 0.9;
  EXPECT_NE(Objective(smoother, Fidelity::dem("coarse")).canonical(at).key, first.key);
  // The force history is read only while it matches the checksum its entry holds.
  {
    const auto history = cache.history(first.key);
    ASSERT_TRUE(history.has_value());
    EXPECT_EQ(*history, tbmdem::test::slurp(cache.history_file(first.key)));
    std::string damaged = *history;
    damaged[damaged.size() / 2] = damaged[damaged.size() / 2] == '1' ? '2' : '1';
    std::ofstream(cache.history_file(first.key), std::ios::trunc | std::ios::binary) << damaged;
    EXPECT_FALSE(cache.history(first.key).has_value()) << "a damaged history was read";
  }
  // A damaged entry (one digit of its result changed) is simulated again, not used.
  {
    const fs::path entry = cache.entry_file(first.key);
    std::string text = tbmdem::test::slurp(entry);
    const std::size_t at_normal = text.find("\"normal_N\": ") + 12;
    text[at_normal] = text[at_normal] == '1' ? '2' : '1';
    std::ofstream(entry, std::ios::trunc) << text;
    const Objective fresh(tiny_scene(), Fidelity::dem("coarse"));
    const auto redone = evaluate_cases(fresh, cases, &cache, local_runner(2));
    EXPECT_EQ(fresh.simulations(), 1u) << "a damaged entry was used";
    expect_same(redone[0], first);
  }
  // No temporary files left beside the entries (atomic writes renamed them).
  for (const auto& f : fs::directory_iterator(dir.path)) {
    const std::string name = f.path().filename().string();
    EXPECT_TRUE(name.ends_with(".json") || name.ends_with(".forces.csv")) << name;
  }
}

// Two cuts side by side on one thread each give bitwise the results each gives
// alone on two threads (the engine is deterministic across thread counts).
TEST(EvaluationBatch, ResultsDoNotDependOnHowTheBatchSharesTheThreads) {
  const Objective dem(tiny_scene(), Fidelity::dem("coarse"));
  const DesignCase cases[] = {{0.03, 0.004}, {0.036, 0.003}};
  const auto together = evaluate_cases(dem, cases, nullptr, local_runner(2));  // 2 at a time, 1 thread each
  ASSERT_EQ(batch_shape(2, 2).threads_per_case, 1);
  const DesignCase one[] = {cases[1]};
  const auto alone = evaluate_cases(dem, one, nullptr, local_runner(2));  // 1 case, 2 threads
  expect_same(alone[0], together[1]);
  EXPECT_NE(together[0].normal, together[1].normal);  // two different cuts
  EXPECT_EQ(dem.simulations(), 3u);
}

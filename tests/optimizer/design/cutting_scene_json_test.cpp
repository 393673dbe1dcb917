// The scene JSON that the evaluation cache and the fidelity study key on: every setting
// that decides a cut's result is in it, in a fixed order, and a change to any of them
// changes the text (and so the key), so a changed preset or default is never a stale hit.
#include "tbmdem/design/cutting_scene_json.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

using tbmdem::dem::LinearCuttingOptions;
using tbmdem::design::cutting_scene_json;

TEST(CuttingSceneJson, NamesEverySettingInAFixedOrder) {
  const auto j = cutting_scene_json(LinearCuttingOptions{});
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  const std::vector<std::string> expected = {"scene_revision",
                                             "speed_m_s",
                                             "paper_block",
                                             "steady_length_m",
                                             "exit_margin_m",
                                             "side_margin_m",
                                             "below_margin_m",
                                             "paper_block_m",
                                             "cutter_youngs_modulus_Pa",
                                             "cutter_friction",
                                             "gravity",
                                             "local_damping",
                                             "sleeping",
                                             "second_pass",
                                             "sample_every",
                                             "seed",
                                             "safety_factor"};
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(j["speed_m_s"], LinearCuttingOptions{}.speed);
  EXPECT_EQ(j["paper_block_m"].size(), 3u);
  EXPECT_EQ(j["scene_revision"], tbmdem::dem::kCuttingSceneRevision);
}

TEST(CuttingSceneJson, EveryResultDecidingSettingChangesTheText) {
  const std::string base = cutting_scene_json(LinearCuttingOptions{}).dump();
  const std::vector<std::pair<const char*, std::function<void(LinearCuttingOptions&)>>> changes = {
      {"speed", [](auto& o) { o.speed *= 0.5; }},
      {"paper block", [](auto& o) { o.paper_block = !o.paper_block; }},
      {"steady length", [](auto& o) { o.margins.steady_length *= 0.5; }},
      {"exit margin", [](auto& o) { o.margins.exit = 0.01; }},
      {"side margin", [](auto& o) { o.margins.side = 0.05; }},
      {"below margin", [](auto& o) { o.margins.below = 0.05; }},
      {"paper block size", [](auto& o) { o.paper.depth = 0.06; }},
      {"cutter modulus", [](auto& o) { o.cutter_youngs_modulus = 200e9; }},
      {"cutter friction", [](auto& o) { o.cutter_friction = 0.1; }},
      {"gravity", [](auto& o) { o.gravity = !o.gravity; }},
      {"damping", [](auto& o) { o.local_damping = 0.5; }},
      {"sleeping", [](auto& o) { o.sleeping = !o.sleeping; }},
      {"second pass", [](auto& o) { o.second_pass = !o.second_pass; }},
      {"sample every", [](auto& o) { o.sample_every = 10; }},
      {"seed", [](auto& o) { o.seed = 2; }},
      {"safety factor", [](auto& o) { o.safety_factor = 0.8; }},
      {"graded block", [](auto& o) { o.graded.enabled = true; }},
      {"free disc", [](auto& o) { o.spin = tbmdem::dem::DiscSpin::Free; }},
  };
  for (const auto& [name, change] : changes) {
    LinearCuttingOptions o;
    change(o);
    EXPECT_NE(cutting_scene_json(o).dump(), base) << name;
  }
}

// Every setting of a graded block is part of its identity too.
TEST(CuttingSceneJson, EveryGradedBlockSettingChangesTheText) {
  LinearCuttingOptions graded;
  graded.graded.enabled = true;
  const std::string base = cutting_scene_json(graded).dump();
  const std::vector<std::pair<const char*, std::function<void(LinearCuttingOptions&)>>> changes = {
      {"fine radius", [](auto& o) { o.graded.fine_radius = 1e-3; }},
      {"diameters per p", [](auto& o) { o.graded.penetration_diameters = 2.0; }},
      {"coarse radius", [](auto& o) { o.graded.coarse_radius = 4e-3; }},
      {"band depth", [](auto& o) { o.graded.band_depth = 0.02; }},
      {"band side", [](auto& o) { o.graded.band_side = 0.01; }},
      {"gradient", [](auto& o) { o.graded.gradient = 0.1; }},
  };
  for (const auto& [name, change] : changes) {
    LinearCuttingOptions o = graded;
    change(o);
    EXPECT_NE(cutting_scene_json(o).dump(), base) << name;
  }
}

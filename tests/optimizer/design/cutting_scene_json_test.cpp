// The scene JSON that the evaluation cache and the fidelity study key on: every setting
// that decides a cut's result is in it, in a fixed order, and a change to any of them
// changes the text (and so the key), so a changed preset or default is never a stale hit.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "tbmdem/design/cutting_scene_json.hpp"

using tbmdem::dem::LinearCuttingOptions;
using tbmdem::design::cutting_scene_json;

TEST(CuttingSceneJson, NamesEverySettingInAFixedOrder) {
  const auto j = cutting_scene_json(LinearCuttingOptions{});
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  const std::vector<std::string> expected = {"speed_m_s", "paper_block", "steady_length_m", "exit_margin_m",
                                             "side_margin_m", "below_margin_m", "paper_block_m",
                                             "cutter_youngs_modulus_Pa", "cutter_friction", "gravity",
                                             "local_damping", "sleeping", "second_pass", "sample_every", "seed",
                                             "safety_factor"};
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(j["speed_m_s"], LinearCuttingOptions{}.speed);
  EXPECT_EQ(j["paper_block_m"].size(), 3u);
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
  };
  for (const auto& [name, change] : changes) {
    LinearCuttingOptions o;
    change(o);
    EXPECT_NE(cutting_scene_json(o).dump(), base) << name;
  }
}

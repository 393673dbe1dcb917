// The scene-sized block of the linear cutting test: its default margins.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "tbmdem/models/preset_files.hpp"
#include "tbmdem/scenes/linear_cutting.hpp"

namespace tbmdem::dem::block_margins_test {  // each suite in its own namespace: the suites are compiled in batches
namespace {

// The defaults the edge-effect check justified (docs/studies/2026-12-12-cut-shortcuts/README.md): rock below the
// cut max(5p, 45 mm), beside each outer groove max(S, 40 mm), an exit of half a chord;
// the same block whether the cut takes the relieved pass or not (half margins for the
// unrelieved pass alone read it about a fifth low: docs/studies/2026-12-12-fidelity/README.md "The presets").
TEST(BlockMargins, DefaultsFollowThePaperCaseEdgeEffectCheck) {
  const auto cutter =
      models::load_disc_cutter(std::filesystem::path(TBMDEM_SOURCE_DIR) / "data/cutters/ccs_17in_432mm.toml");
  LinearCuttingOptions o;
  o.spacing = 0.08;
  for (const double p : {0.004, 0.006, 0.012}) {
    o.penetration = p;
    const BlockMargins m = effective_margins(o, cutter);
    EXPECT_DOUBLE_EQ(m.below, std::max(5.0 * p, 0.045)) << p;
    EXPECT_DOUBLE_EQ(m.side, 0.08) << p;
    const double R = 0.5 * cutter.diameter;
    EXPECT_NEAR(m.exit, 0.5 * std::sqrt(2.0 * R * p - p * p), 1e-12) << p;  // half the contact chord
    LinearCuttingOptions unrelieved = o;
    unrelieved.second_pass = false;
    const BlockMargins u = effective_margins(unrelieved, cutter);
    EXPECT_EQ(u.side, m.side) << p;
    EXPECT_EQ(u.below, m.below) << p;
    EXPECT_EQ(u.exit, m.exit) << p;
  }
  o.margins.below = 0.03;  // an explicit margin is kept
  EXPECT_EQ(effective_margins(o, cutter).below, 0.03);
}

}  // namespace
// Where a pass starts: the disc's rim, at the height of the tallest sphere cap h above
// the top face, reaches √(2R(p + h) − (p + h)²) ahead of the lowest point; the pass
// starts that far before x = 0 plus two sphere radii, so it begins in the air, and ends
// two radii past the block. The cutting band spans both grooves and p beyond them, 3 p deep.
TEST(BlockMargins, PassesStartWithTheRimClearOfTheTallestCap) {
  const auto cutter =
      models::load_disc_cutter(std::filesystem::path(TBMDEM_SOURCE_DIR) / "data/cutters/ccs_17in_432mm.toml");
  LinearCuttingOptions o;
  o.spacing = 0.08;
  o.penetration = 0.006;
  CuttingBlock block;
  block.geometry = cutting_block_geometry(o, cutter);
  block.surface_radius = 2.7e-3;
  block.highest_cap = 2.9e-3;
  const PassTravel t = cutting_pass_travel(cutter, o, block);
  const double R = 0.5 * cutter.diameter, h = o.penetration + block.highest_cap;
  EXPECT_NEAR(t.start, -std::sqrt(2.0 * R * h - h * h) - 2.0 * 2.7e-3, 1e-12);
  EXPECT_NEAR(t.end, block.geometry.length + 2.0 * 2.7e-3, 1e-12);
  const CuttingBlockGeometry& g = block.geometry;
  EXPECT_NEAR(g.band_y_low, g.first_cut_y - g.groove_half_width - o.penetration, 1e-12);
  EXPECT_NEAR(g.band_y_high, g.second_cut_y + g.groove_half_width + o.penetration, 1e-12);
  EXPECT_NEAR(g.band_depth, 3.0 * o.penetration, 1e-12);
  EXPECT_TRUE(g.in_band(Eigen::Vector3d(0.05, 0.5 * (g.first_cut_y + g.second_cut_y), -0.01)));
  EXPECT_FALSE(g.in_band(Eigen::Vector3d(0.05, g.band_y_low - 1e-3, -0.001)));
  EXPECT_FALSE(g.in_band(Eigen::Vector3d(0.05, g.first_cut_y, -0.02)));
}

}  // namespace tbmdem::dem::block_margins_test

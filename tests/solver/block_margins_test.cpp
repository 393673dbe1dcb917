// The scene-sized block of the linear cutting test (issue 5): its default margins.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "tbmdem/dem/linear_cutting_test.hpp"
#include "tbmdem/models/preset_files.hpp"

namespace tbmdem::dem::block_margins_test {  // each suite in its own namespace: the suites are compiled in batches
namespace {

// The defaults the edge-effect check justified (docs/cut-shortcuts.md): rock below the
// cut max(5p, 45 mm), beside each outer groove max(S, 40 mm), an exit of half a chord;
// the same block whether the cut takes the relieved pass or not (half margins for the
// unrelieved pass alone read it about a fifth low: docs/fidelity.md "The presets").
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
}  // namespace tbmdem::dem::block_margins_test

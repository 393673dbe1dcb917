// The scene-sized block of the linear cutting test (issue 5): its default margins.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "tbmdem/dem/linear_cutting_test.hpp"
#include "tbmdem/models/preset_files.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem::block_margins_test {  // each suite in its own namespace: the suites are compiled in batches
namespace {

// The defaults the edge-effect check justified (docs/cut-shortcuts.md): rock below the
// cut max(5p, 45 mm), beside each outer groove max(S, 40 mm), an exit of half a chord.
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
  }
  o.margins.below = 0.03;  // an explicit margin is kept
  EXPECT_EQ(effective_margins(o, cutter).below, 0.03);
}

// A preset's single-pass margin scale (`paper`: 0.5, docs/fidelity.md "The presets")
// scales the two defaults of an unrelieved-only cut and nothing else: at the paper case
// S 80, p 6 the half-margin block of the fidelity table's run 12, side 40 and below
// 22.5 mm; a margin given in metres is kept; the exit (half a chord) stays; a cut with the
// relieved pass keeps the full defaults, which the table did not measure.
TEST(BlockMargins, SinglePassScaleScalesTheSideAndBelowDefaultsOfAnUnrelievedCutOnly) {
  const auto cutter =
      models::load_disc_cutter(std::filesystem::path(TBMDEM_SOURCE_DIR) / "data/cutters/ccs_17in_432mm.toml");
  LinearCuttingOptions o;
  o.spacing = 0.08;
  o.penetration = 0.006;
  o.margins.single_pass_scale = 0.5;
  ASSERT_TRUE(o.second_pass);
  const BlockMargins full = effective_margins(o, cutter);  // both passes: the scale is not taken
  EXPECT_DOUBLE_EQ(full.side, 0.08);
  EXPECT_DOUBLE_EQ(full.below, 0.045);
  o.second_pass = false;
  const BlockMargins half = effective_margins(o, cutter);
  EXPECT_DOUBLE_EQ(half.side, 0.04);
  EXPECT_DOUBLE_EQ(half.below, 0.0225);
  EXPECT_DOUBLE_EQ(half.exit, full.exit);
  EXPECT_DOUBLE_EQ(half.steady_length, full.steady_length);
  o.spacing = 0.02;  // below the 40 mm floor: half of the floor
  EXPECT_DOUBLE_EQ(effective_margins(o, cutter).side, 0.02);
  o.margins.side = 0.06;
  o.margins.below = 0.05;
  EXPECT_EQ(effective_margins(o, cutter).side, 0.06);
  EXPECT_EQ(effective_margins(o, cutter).below, 0.05);
}

TEST(BlockMargins, SinglePassScaleOutsideATenthToTenIsRefusedByName) {
  BlockMargins m;
  m.single_pass_scale = 0.05;
  try {
    m.validate();
    FAIL() << "a scale of 0.05 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scale of the default side and below margins of a single-pass cut"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0.05"), std::string::npos) << e.what();
  }
  m.single_pass_scale = 10.0;
  EXPECT_NO_THROW(m.validate());
}

}  // namespace
}  // namespace tbmdem::dem::block_margins_test

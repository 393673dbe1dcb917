// The fidelity table's arithmetic against hand-computed values: errors against the
// reference, the seeds' relative scatter, the "within scatter" label, the Pareto
// front of CPU time against error, and its refusals.
#include "tbmdem/studies/fidelity_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tbmdem/models/validation.hpp"

namespace fidelity_table_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;

namespace {
// The wall times run the other way round from the CPU times (a run beside other jobs):
// the front must follow the CPU times.
FidelityRun run(const std::string& knob, const std::string& setting, double cpu, std::vector<double> values) {
  FidelityRun r;
  r.knob = knob;
  r.setting = setting;
  r.cpu_seconds = cpu;
  r.wall_seconds = 100.0 - cpu;
  r.values = std::move(values);
  return r;
}
}  // namespace

TEST(FidelityTable, ErrorsScatterAndParetoFrontMatchHandComputedValues) {
  FidelityTable t({"F", "G"}, {"kN", "kN"});
  t.add(run("reference", "4 mm", 10.0, {10.0, 20.0}));
  t.add(run("seed", "2", 10.0, {11.0, 20.0}));
  t.add(run("seed", "3", 10.0, {9.0, 20.0}));
  t.add(run("radius", "5 mm", 5.0, {10.5, 21.0}));        // +5 %, +5 %: cheaper, within F's scatter
  t.add(run("radius", "3 mm", 40.0, {13.0, 20.0}));       // +30 %: dearer and worse → beaten by the reference
  t.add(run("speed", "10 m/s, fast", 2.0, {7.0, 14.0}));  // −30 %: the cheapest (a comma in a setting)
  t.finish();
  EXPECT_EQ(t.seeds(), 3u);
  // mean F = 10, sample SD = 1 → 10 %; G has no scatter.
  EXPECT_NEAR(t.seed_mean()[0], 10.0, 1e-12);
  EXPECT_NEAR(t.seed_scatter()[0], 0.1, 1e-12);
  EXPECT_NEAR(t.seed_scatter()[1], 0.0, 1e-12);
  const auto& r = t.runs();
  EXPECT_NEAR(r[3].errors[0], 0.05, 1e-12);
  EXPECT_NEAR(r[3].errors[1], 0.05, 1e-12);
  EXPECT_TRUE(r[3].within_scatter[0]);   // 5 % ≤ 2 × 10 %
  EXPECT_FALSE(r[3].within_scatter[1]);  // G's seeds did not move at all
  EXPECT_NEAR(r[4].errors[0], 0.3, 1e-12);
  EXPECT_FALSE(r[4].within_scatter[0]);  // 30 % > 20 %
  EXPECT_NEAR(r[5].max_error, 0.3, 1e-12);
  EXPECT_EQ(r[0].max_error, 0.0);
  // Front by CPU time: speed (2 s, 30 %), radius 5 mm (5 s, 5 %), reference (10 s, 0).
  EXPECT_EQ(t.pareto_front(), (std::vector<std::size_t>{5, 3, 0}));
  EXPECT_NE(t.csv().find("radius,5 mm,1,0,0,95,5,10.5,21,0.05,0.05,1,0,0.05,1,"), std::string::npos) << t.csv();
  EXPECT_NE(t.csv().find("\nspeed,10 m/s; fast,1,"), std::string::npos) << t.csv();  // one field, still
  EXPECT_NE(t.markdown("t").find("+5.0 % (in scatter)"), std::string::npos) << t.markdown("t");
  EXPECT_NE(t.gnuplot_script("d", "p.svg", "t").find("Pareto front"), std::string::npos);
}

// The plot's data: three blocks (settings, the front, the other packings) that gnuplot
// selects by index. A study of seeds only has no settings and no front: those blocks
// hold one missing point each, or gnuplot would merge them away and plot the packings
// as block 0 (it once drew nothing and left an empty svg).
TEST(FidelityTable, PlotDataKeepsThreeBlocksWhenAStudyVariesNoKnob) {
  FidelityTable t({"F", "G"}, {"kN", "kN"});
  t.add(run("reference", "4 mm", 10.0, {10.0, 20.0}));
  t.add(run("seed", "2", 11.0, {11.0, 20.0}));
  t.add(run("seed", "3", 12.0, {8.0, 22.0}));
  t.finish();
  const std::string data = t.gnuplot_data();
  std::vector<std::string> blocks;
  for (std::size_t from = 0;;) {
    const std::size_t at = data.find("\n\n\n", from);
    blocks.push_back(data.substr(from, at == std::string::npos ? std::string::npos : at + 1 - from));
    if (at == std::string::npos) break;
    from = at + 3;
  }
  ASSERT_EQ(blocks.size(), 3u) << data;
  EXPECT_EQ(blocks[0], "# settings: cpu_s max_error_percent pareto label\n? ? 0 \"\"\n");
  EXPECT_EQ(blocks[1], "# Pareto front, by CPU time\n? ?\n");
  EXPECT_EQ(blocks[2], "# packings at the reference (seeds)\n11 10\n12 20\n");  // max |error|: F +10 %, F −20 %
  EXPECT_NE(t.gnuplot_script("d", "p.svg", "t").find("set datafile missing '?'"), std::string::npos);
  EXPECT_NE(t.gnuplot_script("d", "p.svg", "t").find("index 2 using 1:2"), std::string::npos);
}

TEST(FidelityTable, EachKnobAllowsItsCheapestSettingInScatterOnEveryMetricThatSavesTime) {
  FidelityTable t({"F", "G"}, {"kN", "kN"});
  t.add(run("reference", "4 mm", 10.0, {10.0, 20.0}));
  t.add(run("seed", "2", 12.0, {11.0, 22.0}));
  t.add(run("seed", "3", 11.0, {9.0, 18.0}));          // scatter 10 % on both: the bound is ±20 %; saving: ≤ 9 s
  t.add(run("speed", "2 m/s", 6.0, {11.0, 21.0}));     // in scatter, cheaper
  t.add(run("speed", "4 m/s", 3.0, {11.9, 23.9}));     // in scatter (+19 %, +19.5 %), the cheapest → allowed
  t.add(run("speed", "3 m/s", 5.0, {10.0, 20.0}));     // exact and cheaper, but dearer than 4 m/s
  t.add(run("speed", "8 m/s", 1.5, {15.0, 20.0}));     // cheaper still but F +50 %: not allowed
  t.add(run("steady", "60 mm", 5.0, {10.0, 25.0}));    // G +25 %: beyond the bound on one metric
  t.add(run("steady", "240 mm", 20.0, {10.0, 20.0}));  // exact, but dearer than the reference
  t.add(run("damping", "0.5", 9.0, {10.1, 19.0}));     // in scatter, saves exactly 10 %
  t.add(run("damping", "0.85", 8.0, {10.1, 15.0}));    // cheaper, but G −25 %
  t.add(run("sleeping", "off", 9.5, {10.0, 20.0}));    // the reference's work: 9.5 s saves nothing
  t.finish();
  ASSERT_TRUE(t.bounded());
  const auto& a = t.allowances();
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a[0].knob, "speed");
  ASSERT_TRUE(a[0].run.has_value());
  EXPECT_EQ(*a[0].run, 4u);
  EXPECT_EQ(a[1].knob, "steady");
  EXPECT_FALSE(a[1].run.has_value());  // neither cheaper-and-within: the reference's
  EXPECT_EQ(a[2].knob, "damping");
  ASSERT_TRUE(a[2].run.has_value());
  EXPECT_EQ(*a[2].run, 9u);
  EXPECT_EQ(a[3].knob, "sleeping");
  EXPECT_FALSE(a[3].run.has_value());
  const std::string md = t.markdown("t");
  EXPECT_NE(md.find("- speed: 4 m/s (run 5, CPU 3.0 s, 30.0 % of the reference's)"), std::string::npos) << md;
  EXPECT_NE(md.find("- steady: nothing cheaper is in scatter: the reference's setting"), std::string::npos) << md;
  EXPECT_NE(md.find("- damping: 0.5 (run 10, CPU 9.0 s, 90.0 % of the reference's)"), std::string::npos) << md;
  EXPECT_NE(md.find("- sleeping: nothing cheaper"), std::string::npos) << md;
}

TEST(FidelityTable, OnePackingGivesNoBoundAndAllowsNothing) {
  FidelityTable t({"F"}, {"kN"});
  t.add(run("reference", "4 mm", 10.0, {10.0}));
  t.add(run("speed", "4 m/s", 3.0, {10.0}));  // exact and cheaper: still no bound to be within
  FidelityRun noted = run("radius", "5 mm", 5.0, {10.0});
  noted.note = "radius 5 mm: granite-initial re-sized";
  t.add(noted);
  t.finish();
  EXPECT_FALSE(t.bounded());
  ASSERT_EQ(t.allowances().size(), 2u);
  for (const auto& a : t.allowances()) EXPECT_FALSE(a.run.has_value()) << a.knob;
  const std::string md = t.markdown("t");
  EXPECT_NE(md.find("No bound: one packing gives no seed scatter"), std::string::npos) << md;
  EXPECT_EQ(md.find("- speed:"), std::string::npos) << md;
  EXPECT_NE(md.find("Notes:\n\n- radius 5 mm: granite-initial re-sized"), std::string::npos) << md;
  EXPECT_EQ(md.find("nan"), std::string::npos) << md;
}

TEST(FidelityTable, RefusesRunsWithoutAReferenceOrWithTheWrongNumberOfValues) {
  FidelityTable t({"F"}, {"kN"});
  EXPECT_THROW(t.add(run("seed", "2", 1.0, {1.0, 2.0})), tbmdem::InputError);
  t.add(run("seed", "2", 1.0, {1.0}));
  try {
    t.finish();
    FAIL() << "a table without a reference was finished";
  } catch (const tbmdem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no reference run"), std::string::npos) << e.what();
  }
}

}  // namespace fidelity_table_test

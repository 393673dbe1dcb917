// tbm study as a user runs it: the smallest lab study end to end (files, JSON, the
// plot, the seed scatter), and the refusals of both studies.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/tbm_program.hpp"

using namespace tbmdem::test;

TEST(StudyCommand, SmallestLabStudyWritesItsTableAndPlot) {
  const fs::path dir = fs::temp_directory_path() / ("tbmdem_study_" + std::to_string(::getpid()));
  const auto r = tbm("study lab --particles-across 6 --strain-rate 2 --resolutions '' --strain-rates 4 --seeds 3 "
                     "--threads 2 --json --out '" + dir.string() + "'");
  // gnuplot may warn on stderr about fonts; only the exit code and stdout matter here.
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  expect_finite_numbers(j["seed_mean"]);
  ASSERT_EQ(j["runs"].size(), 4u);  // reference, 2 seeds, 1 strain rate
  EXPECT_EQ(j["runs"][0]["knob"], "reference");
  EXPECT_EQ(j["runs"][0]["max_error"], 0.0);
  EXPECT_EQ(j["seeds"], 3);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_GT(j["seed_scatter"][k].get<double>(), 0.0) << k;  // packings differ
  for (const auto& run : j["runs"]) {
    EXPECT_GT(run["values"][0].get<double>(), 0.0);  // UCS
    EXPECT_GT(run["values"][0].get<double>(), run["values"][1].get<double>());  // UCS > BTS
  }
  for (const char* f : {"lab.csv", "lab.json", "lab.md", "lab.gp", "lab.dat"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
  if (std::system("command -v gnuplot > /dev/null") == 0) {
    EXPECT_TRUE(fs::exists(dir / "lab.svg"));
  }
  fs::remove_all(dir);
}

TEST(StudyCommand, BadInputIsRefusedWithASentence) {
  expect_refused(tbm("study"), "tbm study: tbm study needs the study as its first word");
  expect_refused(tbm("study fidelity --case 80"), "tbm study: --case = 80 is not allowed");
  expect_refused(tbm("study fidelity --knobs radius,colour"), "tbm study: --knobs = radius,colour is not allowed");
  expect_refused(tbm("study fidelity --safety-factors 1.5"), "tbm study: study safety factor = 1.5 is not allowed");
  expect_refused(tbm("study lab --resolutions 3"), "tbm study: study particles across = 3 is not allowed");
}

// tbm study as a user runs it: the smallest lab study end to end (files, JSON, the
// plot, the seed scatter), the reference margins of the smallest cutting study, and the
// refusals of both studies.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>

#include "common/tbm_program.hpp"

using namespace tbmdem::test;

TEST(StudyCommand, SmallestLabStudyWritesItsTableAndPlot) {
  const fs::path dir = fs::temp_directory_path() / ("tbmdem_study_" + std::to_string(::getpid()));
  const auto r =
      tbm("study lab --particles-across 6 --strain-rate 2 --resolutions '' --strain-rates 4 --seeds 3 "
          "--threads 2 --json --out '" +
          dir.string() + "'");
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
    EXPECT_GT(run["values"][0].get<double>(), 0.0);                             // UCS
    EXPECT_GT(run["values"][0].get<double>(), run["values"][1].get<double>());  // UCS > BTS
  }
  // The one knob's allowance: its setting when it is in scatter on all four metrics and
  // costs at most 90 % of the cheapest reference-and-seed run, null otherwise.
  ASSERT_EQ(j["cheapest_in_scatter"].size(), 1u);
  const auto& allowed = j["cheapest_in_scatter"][0];
  const auto& rate = j["runs"][3];
  EXPECT_EQ(allowed["knob"], rate["knob"]);
  double scatter_cpu = 1e300;
  for (std::size_t k = 0; k < 3; ++k) scatter_cpu = std::min(scatter_cpu, j["runs"][k]["cpu_seconds"].get<double>());
  bool within = rate["cpu_seconds"].get<double>() <= (1.0 - j["min_saving"].get<double>()) * scatter_cpu;
  for (const auto& w : rate["within_scatter"]) within = within && w.get<bool>();
  if (within) {
    EXPECT_EQ(allowed["run"], 4);  // 1-based, as --runs counts
    EXPECT_EQ(allowed["setting"], rate["setting"]);
  } else {
    EXPECT_TRUE(allowed["run"].is_null()) << allowed;
    EXPECT_TRUE(allowed["setting"].is_null()) << allowed;
  }
  for (const char* f : {"lab.csv", "lab.json", "lab.md", "lab.gp", "lab.dat"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
  // A run's key holds the settings the flags resolve to (a later default under the same
  // flags is another key), besides the flags themselves.
  std::ifstream run_file(dir / "runs" / "lab-0.json");
  const std::string key = nlohmann::json::parse(run_file)["key"].get<std::string>();
  EXPECT_NE(key.find("\n--strain-rate\n2\n"), std::string::npos) << key;
  EXPECT_NE(key.find("\nsettings {\"particles_across\":6.0,\"strain_rate\":2.0,\"seed\":1,\"resolutions\":[],"
                     "\"strain_rates\":[4.0],\"seeds\":3}\n"),
            std::string::npos)
      << key;
  const std::string table = slurp(dir / "lab.md");
  EXPECT_NE(table.find("What the table allows, knob by knob"), std::string::npos) << table;
  EXPECT_NE(table.find("- " + rate["knob"].get<std::string>() + ": "), std::string::npos) << table;
  if (std::system("command -v gnuplot > /dev/null") == 0) {
    EXPECT_TRUE(fs::exists(dir / "lab.svg"));
  }
  fs::remove_all(dir);
}

// A study of packings only (no knob varied) still draws its plot: the other packings'
// errors against CPU time (it once left an empty svg, gnuplot having no point to draw).
// A study of the reference alone has nothing to draw and says so, leaving no svg (a failed
// drawing is removed likewise).
TEST(StudyCommand, StudyOfSeedsOnlyDrawsThePackingsOrNoPlotAtAll) {
  if (std::system("command -v gnuplot > /dev/null") != 0) GTEST_SKIP() << "gnuplot is not installed";
  const fs::path dir = fs::temp_directory_path() / ("tbmdem_study_seeds_" + std::to_string(::getpid()));
  const auto r =
      tbm("study lab --particles-across 6 --strain-rate 2 --resolutions '' --strain-rates '' --seeds 3 "
          "--threads 2 --out '" +
          dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(dir / "lab.svg")) << r.err;
  const std::string svg = slurp(dir / "lab.svg");
  // Markers drawn in a series: in its group, up to the next one.
  const auto markers = [&](const std::string& series) {
    const auto from = svg.find("<title>" + series + "</title>");
    if (from == std::string::npos) return std::size_t(0);
    const auto to = svg.find("<g id=\"gnuplot_plot_", from);
    std::size_t n = 0;
    for (auto at = svg.find("<use xlink:href='#gpPt", from); at < to; at = svg.find("<use xlink:href='#gpPt", at + 1))
      ++n;
    return n;
  };
  for (const char* series : {"other packings (seeds)", "settings", "Pareto front"})  // each series, drawn or empty
    ASSERT_NE(svg.find("<title>" + std::string(series) + "</title>"), std::string::npos) << series << "\n" << svg;
  // The two other packings and the key's sample (gnuplot draws no sample for an empty series).
  EXPECT_EQ(markers("other packings (seeds)"), 3u) << svg;
  EXPECT_EQ(markers("settings"), 0u) << svg;
  EXPECT_EQ(markers("Pareto front"), 0u) << svg;

  // One packing, no knob: nothing to draw. No svg, a sentence, and the tables as usual.
  const fs::path one = dir / "one";
  const auto single =
      tbm("study lab --particles-across 6 --strain-rate 2 --resolutions '' --strain-rates '' "
          "--seeds 1 --threads 2 --out '" +
          one.string() + "'");
  ASSERT_EQ(single.exit_code, 0) << single.err;
  EXPECT_TRUE(fs::exists(one / "lab.md"));
  EXPECT_FALSE(fs::exists(one / "lab.svg"));
  EXPECT_NE(single.err.find("no plot: no run besides the reference has a nonzero error"), std::string::npos)
      << single.err;
  fs::remove_all(dir);
}

// A study keeps each finished run in DIR/runs; started again with --resume it reads
// them instead of running them, runs again what is missing or was made with other
// inputs, and gives the same table.
TEST(StudyCommand, ResumedStudyReadsItsFinishedRunsAndRunsTheRest) {
  const fs::path dir = fs::temp_directory_path() / ("tbmdem_study_resume_" + std::to_string(::getpid()));
  const std::string study =
      "study lab --particles-across 6 --strain-rate 2 --resolutions '' --strain-rates 4 --seeds 3 "
      "--json --out '" +
      dir.string() + "'";
  const auto first = tbm(study + " --threads 2");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(fs::exists(dir / "runs" / ("lab-" + std::to_string(k) + ".json"))) << k;
  auto count = [](const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  // What a run measured (its wall and CPU times aside, which a run made again changes).
  const auto runs_of = [](const std::string& out) {
    nlohmann::json runs = nlohmann::json::parse(out)["runs"];
    for (auto& run : runs)
      run.erase("wall_seconds"), run.erase("cpu_seconds"), run.erase("pareto");  // the front weighs CPU times
    return runs;
  };

  const auto all_read = tbm(study + " --threads 1 --resume");  // another thread count: the same results
  ASSERT_EQ(all_read.exit_code, 0) << all_read.err;
  EXPECT_EQ(count(all_read.err, "done before"), 4u) << all_read.err;
  EXPECT_EQ(runs_of(all_read.out), runs_of(first.out));
  {  // runs read from their files carry their times as they were measured
    const auto a = nlohmann::json::parse(all_read.out)["runs"], b = nlohmann::json::parse(first.out)["runs"];
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k]["wall_seconds"], b[k]["wall_seconds"]) << k;
      EXPECT_EQ(a[k]["cpu_seconds"], b[k]["cpu_seconds"]) << k;
      EXPECT_GT(a[k]["cpu_seconds"].get<double>(), 0.0) << k;
    }
  }

  {  // run 2 without its CPU time (an older program's file), run 3 made with other inputs,
     // run 4 missing: all three run again
    auto edit = [&](const char* name, const std::function<void(nlohmann::json&)>& change) {
      std::ifstream in(dir / "runs" / name);
      nlohmann::json j = nlohmann::json::parse(in);
      change(j);
      std::ofstream(dir / "runs" / name) << j.dump();
    };
    edit("lab-1.json", [](nlohmann::json& j) { j["run"].erase("cpu_seconds"); });
    edit("lab-2.json", [](nlohmann::json& j) { j["key"] = "another study"; });
    fs::remove(dir / "runs" / "lab-3.json");
  }
  const auto some_read = tbm(study + " --threads 2 --resume");
  ASSERT_EQ(some_read.exit_code, 0) << some_read.err;
  EXPECT_EQ(count(some_read.err, "done before"), 1u) << some_read.err;
  EXPECT_EQ(count(some_read.err, "made with other inputs"), 2u) << some_read.err;
  EXPECT_EQ(runs_of(some_read.out), runs_of(first.out));

  // The same study made in two shares (--runs), as on two machines or on two days
  // into one folder: the first share makes its runs and says what is left, writing no
  // table; a run file of other inputs where a run is missing is not taken for it; the
  // second share makes the rest, reads the first's, and gives the same table.
  const fs::path shares = dir / "shares";
  const std::string shared =
      "study lab --particles-across 6 --strain-rate 2 --resolutions '' --strain-rates 4 "
      "--seeds 3 --json --out '" +
      shares.string() + "'";
  const auto share1 = tbm(shared + " --threads 1 --runs 1,3");
  ASSERT_EQ(share1.exit_code, 0) << share1.err;
  EXPECT_NE(share1.err.find("2 of 4 runs are in"), std::string::npos) << share1.err;
  EXPECT_NE(share1.err.find("still to make: --runs 2,4;"), std::string::npos) << share1.err;
  const auto progress = nlohmann::json::parse(share1.out);
  EXPECT_EQ(progress["complete"], false);
  EXPECT_EQ(progress["runs_missing"], nlohmann::json::array({2, 4}));
  EXPECT_TRUE(fs::exists(shares / "runs" / "lab-0.json"));
  EXPECT_TRUE(fs::exists(shares / "runs" / "lab-2.json"));
  EXPECT_FALSE(fs::exists(shares / "runs" / "lab-1.json"));
  EXPECT_FALSE(fs::exists(shares / "lab.json"));  // no table from a part of the study
  {  // run 2's file from another study (another key) is no run 2 of this one
    std::ifstream in(shares / "runs" / "lab-0.json");
    nlohmann::json j = nlohmann::json::parse(in);
    j["key"] = "another study";
    j["index"] = 1;
    std::ofstream(shares / "runs" / "lab-1.json") << j.dump();
  }
  const auto none = tbm(shared + " --runs none");  // makes nothing: says what is missing
  ASSERT_EQ(none.exit_code, 0) << none.err;
  EXPECT_EQ(count(none.err, "done before"), 0u) << none.err;
  EXPECT_NE(none.err.find("still to make: --runs 2,4 (the files of runs 2 were made with other inputs"),
            std::string::npos)
      << none.err;
  EXPECT_EQ(nlohmann::json::parse(none.out)["runs_other_inputs"], nlohmann::json::array({2}));
  const auto share2 = tbm(shared + " --threads 2 --runs 2-4 --resume");  // run 3 is there: read, not made again
  ASSERT_EQ(share2.exit_code, 0) << share2.err;
  EXPECT_EQ(count(share2.err, "done before"), 1u) << share2.err;
  EXPECT_EQ(count(share2.err, "made with other inputs"), 1u) << share2.err;
  EXPECT_EQ(runs_of(share2.out), runs_of(first.out));
  EXPECT_TRUE(fs::exists(shares / "lab.json"));
  fs::remove(shares / "lab.json");
  const auto assembled = tbm(shared + " --runs none");  // every run there: the table, nothing made
  ASSERT_EQ(assembled.exit_code, 0) << assembled.err;
  EXPECT_EQ(runs_of(assembled.out), runs_of(first.out));
  EXPECT_TRUE(fs::exists(shares / "lab.json"));
  fs::remove_all(dir);
}

// The study says which margins its reference cut with, in the JSON and in the table's
// title: a margin given in millimetres as given, one not given as the block's default, for
// the unrelieved pass alone too (no preset halves it: the half margins the
// paper-case table allowed read both passes about a fifth low, docs/studies/2026-12-12-fidelity/README.md "The
// presets"; that `paper` leaves the margins to the defaults, and that a single-pass block is
// the two-pass one, are CuttingPresets' and BlockMargins' unit tests). The smallest cuts that
// show it, at `coarse`'s 5 m/s (at `paper`'s quasi-static speed they take 15 s): 4 mm spheres,
// a 100 mm disc, S 30, p 2, steady 10 mm, one packing; side 20 mm and 22.5 mm below (1.3 s),
// then the default 45 mm below (2.5 s).
TEST(StudyCommand, StudyReportsTheMarginsItsReferenceCutWithGivenOrDefault) {
  const fs::path dir = fs::temp_directory_path() / ("tbmdem_study_margins_" + std::to_string(::getpid()));
  const std::string study =
      "study fidelity --preset coarse --material granite-coarse --calibrated granite-coarse "
      "--case 30,2 --disc-diameter-mm 100 --single-pass --knobs '' --seeds 1 "
      "--reference-steady-mm 10 --reference-side-margin-mm 20 --threads 2 --json";
  const auto given = tbm(study + " --reference-depth-margin-mm 22.5 --out '" + (dir / "given").string() + "'");
  ASSERT_EQ(given.exit_code, 0) << given.err;
  const auto j = nlohmann::json::parse(given.out);
  EXPECT_EQ(j["pass"], 1);
  EXPECT_NEAR(j["reference_steady_mm"].get<double>(), 10.0, 1e-9);  // to the rounding of mm -> m -> mm
  EXPECT_NEAR(j["reference_side_margin_mm"].get<double>(), 20.0, 1e-9);
  EXPECT_NEAR(j["reference_below_margin_mm"].get<double>(), 22.5, 1e-9);
  ASSERT_EQ(j["runs"].size(), 1u);
  EXPECT_GT(j["runs"][0]["values"][0].get<double>(), 0.0);  // F_N of a real cut
  expect_finite_numbers(j["runs"][0]["values"]);
  const std::string table = slurp(dir / "given" / "fidelity.md");
  EXPECT_NE(table.find("reference preset coarse (4 mm spheres, "), std::string::npos) << table;
  EXPECT_NE(table.find("steady 10 mm, side 20 / below 22.5 mm), unrelieved pass"), std::string::npos) << table;

  const auto deeper = tbm(study);  // the rock below not given: the default max(5p, 45 mm) = 45 mm, not halved
  ASSERT_EQ(deeper.exit_code, 0) << deeper.err;
  const auto d = nlohmann::json::parse(deeper.out);
  EXPECT_NEAR(d["reference_side_margin_mm"].get<double>(), 20.0, 1e-9);
  EXPECT_NEAR(d["reference_below_margin_mm"].get<double>(), 45.0, 1e-9);
  // A deeper block: more spheres than the given one's.
  EXPECT_GT(d["runs"][0]["particles"].get<int>(), j["runs"][0]["particles"].get<int>());
  fs::remove_all(dir);
}

TEST(StudyCommand, BadInputIsRefusedWithASentence) {
  expect_refused(tbm("study lab --resume"), "tbm study: --resume was given without --out");
  expect_refused(tbm("study lab --runs 2"), "tbm study: --runs = 2 was given without --out");
  const fs::path never = fs::temp_directory_path() / ("tbmdem_study_never_made_" + std::to_string(::getpid()));
  const std::string four = "study lab --resolutions '' --strain-rates 4 --out '" + never.string() + "' --runs ";
  const std::string allowed = " is not allowed: it must be none or run numbers from 1 to 4 (this study has 4 runs)";
  for (const char* runs : {"5", "0", "3-2", "x", "1-", "''", ","})
    expect_refused(tbm(four + runs),
                   "tbm study: --runs = " + std::string(runs == std::string("''") ? "" : runs) + allowed);
  EXPECT_FALSE(fs::exists(never));  // refused before anything ran
  expect_refused(tbm("study"), "tbm study: tbm study needs the study as its first word");
  expect_refused(tbm("study fidelity --case 80"), "tbm study: --case = 80 is not allowed");
  expect_refused(tbm("study fidelity --knobs radius,colour"), "tbm study: --knobs = radius,colour is not allowed");
  expect_refused(tbm("study fidelity --safety-factors 1.5"), "tbm study: study safety factor = 1.5 is not allowed");
  expect_refused(tbm("study lab --resolutions 3"), "tbm study: study particles across = 3 is not allowed");
}

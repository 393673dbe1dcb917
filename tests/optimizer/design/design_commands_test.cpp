// tbm sweep, optimize and report as a user runs them (CFM only: fractions of a
// second): the paper's grid, the optimum within the limits, the report folder whose
// HTML references only files that exist, and refusals of bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>

#include "common/tbm_program.hpp"

using namespace tbmdem::test;

namespace {

struct StudyDir {
  fs::path path = fs::temp_directory_path() / ("tbmdem_study_" + std::to_string(::getpid()));
  StudyDir() { fs::remove_all(path); }
  ~StudyDir() { fs::remove_all(path); }
};

}  // namespace

TEST(SweepCommand, ThePaperGridHasTenSpacingsAndFivePenetrations) {
  const auto j = parse_json(tbm("sweep --json"));
  expect_finite_numbers(j);
  ASSERT_EQ(j.at("points").size(), 50u);
  EXPECT_EQ(j.at("spacings_mm").size(), 10u);
  EXPECT_EQ(j.at("spacings_mm").front().get<double>(), 30.0);
  EXPECT_EQ(j.at("spacings_mm").back().get<double>(), 200.0);
  EXPECT_EQ(j.at("penetrations_mm"), nlohmann::json::parse("[4.0, 6.0, 8.0, 10.0, 12.0]"));
  // SE = F_R/(p S) (eq. 1) in kWh/m³: kN/(mm·mm) = 1e9 J/m³.
  for (const auto& p : j.at("points")) {
    const auto& c = p.at("cfm");
    const double se = c.at("rolling_kN").get<double>() * 1e3 /
                      (p.at("spacing_mm").get<double>() * 1e-3 * p.at("penetration_mm").get<double>() * 1e-3) / 3.6e6;
    EXPECT_NEAR(c.at("specific_energy_kWh_m3").get<double>(), se, 1e-9 * se);
  }
  const auto grid = parse_json(tbm("sweep --json --spacing-count 3 --penetrations-mm 5,7"));
  EXPECT_EQ(grid.at("points").size(), 6u);
  EXPECT_EQ(grid.at("spacings_mm")[1].get<double>(), 115.0);
}

TEST(OptimizeCommand, TheOptimumMeetsEveryLimitAndIsSized) {
  const auto j = parse_json(tbm("optimize --json"));
  expect_finite_numbers(j);
  const auto& o = j.at("optimum");
  EXPECT_TRUE(o.at("feasible").get<bool>());
  EXPECT_LE(o.at("normal_kN").get<double>(), 250.0 * (1 + 1e-9));
  for (const auto& [k, v] : o.at("sizing").at("limits").items()) EXPECT_TRUE(v.at("satisfied").get<bool>()) << k;
  EXPECT_GT(o.at("sizing").at("cutters").get<int>(), 10);
  EXPECT_NEAR(o.at("spacing_to_penetration").get<double>(),
              o.at("spacing_mm").get<double>() / o.at("penetration_mm").get<double>(), 1e-9);
  EXPECT_GT(j.at("global").at("evaluations").get<int>(), 100);
}

TEST(ReportCommand, TheReportFolderHoldsThePlotsAndLinksOnlyToFilesThatExist) {
  StudyDir dir;
  const std::string out = " --out '" + dir.path.string() + "'";
  ASSERT_EQ(tbm("sweep" + out).exit_code, 0);
  ASSERT_EQ(tbm("optimize" + out).exit_code, 0);
  const auto r = tbm("report --in '" + dir.path.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"report.html", "report.md", "results.json", "sweep.json", "sweep.csv", "optimum.json"})
    EXPECT_TRUE(fs::exists(dir.path / f)) << f;
  const std::string html = slurp(dir.path / "report.html");
  const std::regex link(R"((?:src|href)=\"([^\"]+)\")");
  std::set<std::string> targets;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), link); it != std::sregex_iterator(); ++it)
    targets.insert((*it)[1]);
  EXPECT_GE(targets.size(), 7u);  // layout, Figs. 17, 18, 20, 21, 22 and one per penetration
  for (const auto& t : targets) {
    EXPECT_EQ(t.find("://"), std::string::npos) << t;  // nothing outside the folder
    EXPECT_FALSE(fs::path(t).is_absolute()) << t;
    EXPECT_TRUE(fs::exists(dir.path / t)) << t;
    if (t.ends_with(".svg")) {
      EXPECT_NE(slurp(dir.path / t).find("<svg"), std::string::npos) << t;
    }
  }
  EXPECT_TRUE(targets.count("plots/cutterhead_layout.svg"));
  EXPECT_TRUE(targets.count("plots/se_vs_ratio.svg"));
  // Markdown references the same files.
  const std::string md = slurp(dir.path / "report.md");
  for (const auto& t : targets) EXPECT_NE(md.find("(" + t + ")"), std::string::npos) << t;
  const auto results = nlohmann::json::parse(slurp(dir.path / "results.json"));
  expect_finite_numbers(results);
  EXPECT_EQ(results.at("report").at("plots").size(), targets.size());
}

// A DEM design (4 coarse cuts of 6 mm spheres, about 15 s): the report reads its own
// design.json through the checks every study file passes, with the force history at the
// optimum; that history damaged, the report is refused before it writes anything.
TEST(ReportCommand, DemDesignReportPassesItsChecksAndRefusesADamagedForceHistory) {
  StudyDir dir;
  const auto design =
      tbm("design --fidelity dem-coarse --radius-mm 6 --speed-m-s 10 --steady-mm 20 --local-evals 0 "
          "--threads 2 --out '" +
          dir.path.string() + "'");
  ASSERT_EQ(design.exit_code, 0) << design.err;
  const auto results = nlohmann::json::parse(slurp(dir.path / "results.json"));
  bool has_history = false;
  for (const auto& p : results.at("report").at("plots"))
    has_history |= p.at("file").get<std::string>() == "plots/force_history.svg";
  EXPECT_TRUE(has_history) << results.at("report").at("plots").dump();
  const auto optimum = nlohmann::json::parse(slurp(dir.path / "optimum.json"));
  const fs::path history = dir.path / optimum.at("optimum_force_history").get<std::string>();
  std::string csv = slurp(history);
  csv[csv.size() / 2] = csv[csv.size() / 2] == '1' ? '2' : '1';
  std::ofstream(history, std::ios::trunc | std::ios::binary) << csv;
  const std::string html = slurp(dir.path / "report.html");
  const auto refused = tbm("report --in '" + dir.path.string() + "'");
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("does not match the checksum its cache entry holds"), std::string::npos) << refused.err;
  EXPECT_EQ(slurp(dir.path / "report.html"), html) << "a refused report rewrote report.html";
}

TEST(DesignCommands, BadInputIsRefusedWithOneSentence) {
  expect_refused(tbm("sweep --spacings-mm 30,abc"), "tbm sweep: --spacings-mm = 30,abc is not allowed");
  expect_refused(tbm("sweep --spacings-mm 60,40"), "tbm sweep: sweep spacing 40 mm is not allowed");
  expect_refused(tbm("sweep --fidelity fem"), "tbm sweep: --fidelity = fem is not allowed");
  expect_refused(tbm("optimize --goal fastest"), "tbm optimize: --goal = fastest is not allowed");
  expect_refused(tbm("optimize --spacing-min-mm 500"), "tbm optimize: spacing bound");
  expect_refused(tbm("optimize --fidelity dem-coarse"), "tbm optimize: --fidelity = dem-coarse is not allowed");
  expect_refused(tbm("report --in /nonexistent/folder"), "tbm report: --in = /nonexistent/folder is not allowed");
  expect_refused(tbm("design --fidelity cfm --dem-sweep"), "tbm design: --dem-sweep is not allowed");
  // Infeasible: a rock so strong that F_N exceeds the 250 kN rating everywhere.
  expect_refused(tbm("optimize --ucs-MPa 400"),
                 "tbm optimize: no spacing in [30, 200] mm and penetration in [4, 12] mm");
}

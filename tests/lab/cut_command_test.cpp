// End to end: `tbm cut` as a user runs it, on a small disc (a cutter file of the
// test's own) and the coarse preset, so that a whole two-pass cut takes seconds.
#include <gtest/gtest.h>

#include "common/tbm_program.hpp"

using namespace tbmdem::test;

namespace {

/// A folder with a 100 mm disc cutter file; removed by the destructor.
struct SmallCutScene {
  fs::path dir = fs::temp_directory_path() / ("tbmdem_cut_cmd_" + std::to_string(::getpid()));
  SmallCutScene() {
    fs::create_directories(dir);
    std::ofstream(dir / "small-disc.toml") << "name = \"100 mm test disc\"\nsource = \"test\"\n"
                                              "diameter_mm = 100\ntip_width_mm = 10\ntip_fillet_radius_mm = 2\n"
                                              "flank_half_angle_deg = 20\nrated_load_kN = 100\n"
                                              "max_rim_speed_m_min = 165\n";
  }
  ~SmallCutScene() { fs::remove_all(dir); }
  std::string args(const std::string& out) const {
    return "cut --cutter " + (dir / "small-disc.toml").string() +
           " --preset coarse --spacing-mm 30 --penetration-mm 4 --speed-m-s 10 --steady-mm 30"
           " --side-margin-mm 20 --depth-margin-mm 30 --threads 2 --json --out " +
           (dir / out).string();
  }
};

}  // namespace

// The JSON keys the cut promises, both passes, the CSM forces beside them, the files.
TEST(CutCommand, ReportsBothPassesTheCsmForcesAndWritesItsFiles) {
  const SmallCutScene scene;
  const ProgramRun run = tbm(scene.args("run"));
  const nlohmann::json j = parse_json_allowing_warnings(run);
  expect_finite_numbers(j);
  for (const char* key :
       {"normal_kN", "rolling_kN", "side_kN", "normal_peak_kN", "rolling_peak_kN", "specific_energy_kWh_m3", "pass1",
        "broken_bonds", "particles", "steps", "wall_seconds", "cpu_seconds", "cfm", "state_hash", "resumed"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"normal_kN", "rolling_kN", "side_kN", "normal_peak_kN", "specific_energy_kWh_m3"})
    EXPECT_TRUE(j["pass1"].contains(key)) << key;
  EXPECT_GT(j["normal_kN"].get<double>(), j["rolling_kN"].get<double>());
  EXPECT_GT(j["rolling_kN"].get<double>(), 0.0);
  EXPECT_GT(j["cfm"]["normal_kN"].get<double>(), 0.0);
  EXPECT_FALSE(j["resumed"].get<bool>());
  // The first pass's debris is swept away before the second, none before the first.
  EXPECT_GT(j["debris_cleared_before"].get<int>(), 0);
  EXPECT_EQ(j["pass1"]["debris_cleared_before"].get<int>(), 0);
  EXPECT_EQ(j["reported_pass"], 2);
  // The cutting speed number v/v*, v* = σ_b/√(ρ E_c) of granite-paper (the default
  // material): 10 m/s is far from quasi-static, and stderr says so.
  const double v_star = 34.216298258532035e6 / std::sqrt(2650.0 * 78.29243846211217e9);
  EXPECT_NEAR(j["strength_wave_speed_m_s"].get<double>(), v_star, 1e-9);
  EXPECT_NEAR(j["cutting_speed_number"].get<double>(), 10.0 / v_star, 1e-9);
  EXPECT_FALSE(j["quasi_static"].get<bool>());
  EXPECT_NE(run.err.find("warning: the cutter speed 10 m/s is 4.21 v*"), std::string::npos) << run.err;
  // A base 30 mm under the cut (below max(5 p, 45 mm)) props it: stderr says so.
  EXPECT_NE(run.err.find("warning: the fixed base is 30 mm below the cut"), std::string::npos) << run.err;
  // Δt: the coarse preset's 0.5 Δt_crit without --time-step-safety.
  EXPECT_EQ(j["time_step_safety"].get<double>(), 0.5);
  const nlohmann::json summary = nlohmann::json::parse(slurp(scene.dir / "run" / "summary.json"));
  EXPECT_EQ(summary["state_hash"], j["state_hash"]);
  const std::string forces = slurp(scene.dir / "run" / "forces.csv");
  EXPECT_GT(std::count(forces.begin(), forces.end(), '\n'), 100);
  EXPECT_FALSE(fs::exists(scene.dir / "run" / "cut.checkpoint")) << "a finished cut leaves no checkpoint";
}

// --resume with no checkpoint yet starts from the beginning (and says so), with
// checkpoints written as it goes, to the same bits as a plain run.
TEST(CutCommand, ResumeWithoutCheckpointStartsFreshAndCheckpointsChangeNothing) {
  const SmallCutScene scene;
  const nlohmann::json plain = parse_json_allowing_warnings(tbm(scene.args("plain") + " --checkpoint-minutes 0"));
  const ProgramRun r = tbm(scene.args("resumed") + " --resume --checkpoint-minutes 0.002");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("no checkpoint"), std::string::npos) << r.err;
  const nlohmann::json resumed = nlohmann::json::parse(r.out);
  EXPECT_FALSE(resumed["resumed"].get<bool>());
  EXPECT_GT(resumed["checkpoints_written"].get<int>(), 0);
  EXPECT_EQ(resumed["state_hash"], plain["state_hash"]);
  EXPECT_EQ(resumed["normal_kN"], plain["normal_kN"]);
  EXPECT_EQ(resumed["pass1"]["rolling_kN"], plain["pass1"]["rolling_kN"]);
}

TEST(CutCommand, BadInputIsRefusedWithOneSentence) {
  expect_refused(tbm("cut --spacing-mm 80 --penetration-mm 6 --resume"), "tbm cut: --resume was given without --out");
  expect_refused(tbm("cut --spacing-mm 80 --penetration-mm 6 --checkpoint-minutes -1"),
                 "tbm cut: --checkpoint-minutes = -1 is not allowed");
  expect_refused(tbm("cut --spacing-mm 80 --penetration-mm 6 --preset huge"), "tbm cut:");
  expect_refused(tbm("cut --spacing-mm 80"), "tbm cut:");
  expect_refused(tbm("cut --spacing-mm 80 --penetration-mm 6 --indent --at-rest"),
                 "tbm cut: --indent presses the disc without a cut: it takes none of --at-rest");
  expect_refused(tbm("cut --spacing-mm 80 --penetration-mm 6 --indent-speed-m-s 0.1"),
                 "tbm cut: --indent-speed-m-s is the speed of an indentation: give --indent with it.");
  expect_refused(tbm("cut --spacing-mm 80 --penetration-mm 6 --indent --indent-speed-m-s 0"),
                 "tbm cut: --indent-speed-m-s = 0 is not allowed");
  expect_refused(tbm("cut --spacing-mm 80 --penetration-mm 6 --time-step-safety 1.2"),
                 "tbm cut: --time-step-safety = 1.2 is not allowed");
  expect_refused(tbm("cut --spacing-mm 80 --penetration-mm 6 --time-step-safety 0"),
                 "tbm cut: --time-step-safety = 0 is not allowed");
  expect_refused(tbm("cut --spacing-mm 80 --penetration-mm 6 --local-damping 1"),
                 "tbm cut: --local-damping = 1 is not allowed: it must be in [0, 1).");
  expect_refused(tbm("cut --spacing-mm 80 --penetration-mm 6 --fine-radius-mm 1"),
                 "tbm cut: --fine-radius-mm, --coarse-radius-mm, --band-depth-mm and --fine-diameters-per-p");
  expect_refused(tbm("cut --spacing-mm 80 --penetration-mm 6 --graded --fine-diameters-per-p 20"),
                 "tbm cut: --fine-diameters-per-p = 20 is not allowed: it must be in [0.5, 10].");
  expect_refused(tbm("cut --spacing-mm 80 --penetration-mm 6 --graded --fine-radius-mm -1"),
                 "tbm cut: --fine-radius-mm = -1 is not allowed");
  expect_refused(tbm("cut --spacing-mm 80 --penetration-mm 6 --at-rest --resume --out /nonexistent/x"),
                 "tbm cut: --at-rest runs no cut");
}

// The block left alone for the time of the cut (no cutter): it stands, exit 0, and says so;
// a single pass reports pass 1 and no second column.
TEST(CutCommand, AtRestBlockStandsAndASinglePassReportsItsPass) {
  const SmallCutScene scene;
  const auto r = parse_json_allowing_warnings(tbm(scene.args("rest") + " --at-rest --local-damping 0"));
  EXPECT_EQ(r["broken_bonds"], 0);
  EXPECT_EQ(r["ejected_particles"], 0);
  EXPECT_TRUE(r["stands"].get<bool>());
  EXPECT_GT(r["simulated_seconds"].get<double>(), 0.0);
  EXPECT_TRUE(fs::exists(scene.dir / "rest" / "at_rest.json"));
  const auto j = parse_json_allowing_warnings(tbm(scene.args("one") + " --single-pass --free-disc"));
  EXPECT_EQ(j["reported_pass"], 1);
  EXPECT_TRUE(j["free_disc"].get<bool>());
  EXPECT_DOUBLE_EQ(j["normal_kN"].get<double>(), j["pass1"]["normal_kN"].get<double>());
  EXPECT_GT(j["normal_kN"].get<double>(), 0.0);
}

// tbm calibrate as a user runs it: bad input refused with one sentence before any
// simulation; a tiny calibration's JSON keys; the written file loads.
#include <gtest/gtest.h>

#include <fstream>
#if __has_include(<toml++/toml.hpp>)
#include <toml++/toml.hpp>
#else
#include <toml++/toml.h>
#endif

#include "common/tbm_program.hpp"
#include "tbmdem/models/preset_files.hpp"

using namespace tbmdem::test;

namespace {
fs::path rock_file(const std::string& name, const std::string& body) {
  const fs::path p = fs::temp_directory_path() / ("tbmdem_cal_" + std::to_string(::getpid()) + "_" + name + ".toml");
  std::ofstream(p) << "name = \"" << name << "\"\n" << body;
  return p;
}
const std::string kGranite =
    "ucs_MPa = 147.3\nbts_MPa = 10.2\nyoungs_modulus_MPa = 40000\ndensity_kg_m3 = 2650\nfriction_coefficient = 0.879\n";
}  // namespace

TEST(CalibrateCommand, BadInputRefusedBeforeAnyWork) {
  const auto nu = rock_file("nu", kGranite + "poisson_ratio = 0.5\n");
  const auto bts = rock_file("bts",
                             "ucs_MPa = 9\nbts_MPa = 10.2\nyoungs_modulus_MPa = 40000\npoisson_ratio = 0.24\n"
                             "density_kg_m3 = 2650\nfriction_coefficient = 0.879\n");
  const auto missing = rock_file("missing", kGranite);
  expect_refused(tbm("calibrate --rock " + nu.string()), "tbm calibrate: " + nu.string() + ": poisson_ratio");
  expect_refused(tbm("calibrate --rock " + bts.string()), "tbm calibrate: " + bts.string() + ": bts_MPa");
  expect_refused(tbm("calibrate --rock " + missing.string()), "tbm calibrate: " + missing.string());
  expect_refused(tbm("calibrate --law parallel-noodle"), "tbm calibrate: law 'parallel-noodle' is not allowed");
  expect_refused(tbm("calibrate --preset huge"), "tbm calibrate: preset 'huge' is unknown");
  expect_refused(tbm("calibrate --weight-ucs -1"), "tbm calibrate: weight of ucs_MPa = -1 is not allowed");
  expect_refused(tbm("calibrate --law parallel-bond --bond-moment-factor 0.3"),
                 "tbm calibrate: --bond-moment-factor = 0.3 is not allowed");
  expect_refused(tbm("calibrate --fix nothing"), "tbm calibrate: --fix 'nothing' is not allowed");
  expect_refused(tbm("calibrate --out /no/such/dir/x.toml"), "tbm calibrate: --out '/no/such/dir/x.toml'");
  for (const auto& p : {nu, bts, missing}) fs::remove(p);
}

TEST(CalibrateCommand, TinyCalibrationWritesALoadableFileAndReports) {
  const fs::path out = fs::temp_directory_path() / ("tbmdem_cal_" + std::to_string(::getpid()) + "_out.toml");
  const ProgramRun r =
      tbm("calibrate --rock granite --preset coarse --law elastic-brittle --particles-across 6 "
          "--max-iterations 1 --held-out-seeds 1 --fix shear_to_tensile_ratio --threads 2 --json "
          "--out " +
          out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("iteration 0: cost"), std::string::npos) << r.err;  // progress on stderr
  const auto j = nlohmann::json::parse(r.out);
  expect_finite_numbers(j);
  for (const auto* block : {"target", "achieved", "relative_error"})
    for (const auto* key : {"ucs_MPa", "bts_MPa", "youngs_modulus_GPa", "poisson_ratio"})
      EXPECT_TRUE(j[block].contains(key)) << block << "." << key;
  for (const auto* key : {"law", "evaluations", "wall_seconds", "held_out", "ceres_full_report", "iterations"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["law"], "elastic-brittle");
  EXPECT_DOUBLE_EQ(j["target"]["ucs_MPa"].get<double>(), 147.3);
  EXPECT_NE(j["ceres_full_report"].get<std::string>().find("Solver Summary"), std::string::npos);
  EXPECT_EQ(j["held_out"]["seeds"].size(), 1u);
  EXPECT_TRUE(j["held_out"]["mean"].contains("poisson_ratio"));
  const auto m = tbmdem::models::load_dem_material(out);
  EXPECT_EQ(m.name, "granite-coarse");
  EXPECT_EQ(m.law, "elastic-brittle");
  EXPECT_DOUBLE_EQ(m.radius_mean, 4e-3);
  EXPECT_DOUBLE_EQ(m.bond_youngs_modulus / 1e9, j["micro_parameters"]["bond_youngs_modulus_GPa"].get<double>());
  EXPECT_NE(m.provenance.find("achieved_ucs_MPa"), std::string::npos);
  EXPECT_NE(m.provenance.find("held_out_mean_bts_MPa"), std::string::npos);
  // the shipped files it started from, named as on every machine (not this one's paths)
  const toml::table provenance = toml::parse(m.provenance);
  EXPECT_EQ(provenance["rock"].value<std::string>(), "data/rocks/granite.toml") << m.provenance;
  EXPECT_EQ(provenance["start"].value<std::string>(), "data/materials/granite-initial.toml") << m.provenance;
  EXPECT_EQ(j["rock"], "data/rocks/granite.toml");
  fs::remove(out);
}

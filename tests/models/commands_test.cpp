// End to end: `tbm cfm` and `tbm size` as a user runs them. JSON on stdout has the
// documented keys with finite values; bad input exits with 2 and one sentence on
// stderr, never a crash or a NaN.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/tbm_program.hpp"
#include "model_fixtures.hpp"
#include "tbmdem/models/csm_model.hpp"

using namespace tbmdem::models;
using namespace tbmdem::models::testing;
using namespace tbmdem::test;
namespace fs = std::filesystem;

namespace {

const std::string kCfm =
    "cfm --rock data/rocks/granite.toml --cutter data/cutters/ccs_17in_432mm.toml --spacing-mm 80 "
    "--penetration-mm 6";

}  // namespace

TEST(CfmCommand, JsonHasTheDocumentedKeysAndTheModelsNumbers) {
  const nlohmann::json j = parse_json(tbm(kCfm + " --json"));
  for (const char* key : {"normal_kN", "rolling_kN", "resultant_kN", "contact_angle_deg", "crushed_zone_pressure_MPa",
                          "specific_energy_kWh_m3"})
    EXPECT_TRUE(j.contains(key)) << key;
  expect_finite_numbers(j);
  // The hand calculation of csm_model_test: F_N = 215.07 kN, F_R = 25.524 kN, SE = 14.771 kWh/m³.
  EXPECT_NEAR(j["normal_kN"].get<double>(), 215.07, 0.01);
  EXPECT_NEAR(j["rolling_kN"].get<double>(), 25.524, 0.001);
  EXPECT_NEAR(j["resultant_kN"].get<double>(), 216.58, 0.01);
  EXPECT_NEAR(j["contact_angle_deg"].get<double>(), 13.5362, 1e-4);
  EXPECT_NEAR(j["crushed_zone_pressure_MPa"].get<double>(), 223.379, 1e-3);
  EXPECT_NEAR(j["specific_energy_kWh_m3"].get<double>(), 14.7711, 1e-4);
  EXPECT_EQ(j["beta_rule"], "half");
  EXPECT_EQ(j["psi"], 0.0);
}

TEST(CfmCommand, DefaultsAreTheShippedGraniteAndSeventeenInchCutter) {
  const nlohmann::json a = parse_json(tbm(kCfm + " --json"));
  const nlohmann::json b = parse_json(tbm("cfm --spacing-mm 80 --penetration-mm 6 --json"));
  EXPECT_EQ(a["normal_kN"], b["normal_kN"]);
  EXPECT_EQ(b["rock"]["name"], "granite");
}

TEST(CfmCommand, OverridesReplaceTheFilesValues) {
  // F ∝ ∛(σc²): σc 147.3 → 200 MPa multiplies F_N by (200/147.3)^(2/3).
  const nlohmann::json base = parse_json(tbm(kCfm + " --json"));
  const nlohmann::json strong = parse_json(tbm(kCfm + " --ucs-MPa 200 --json"));
  EXPECT_NEAR(strong["normal_kN"].get<double>() / base["normal_kN"].get<double>(), std::pow(200.0 / 147.3, 2.0 / 3.0),
              1e-9);
  EXPECT_EQ(strong["rock"]["ucs_MPa"], 200.0);
  const nlohmann::json wide = parse_json(tbm(kCfm + " --tip-width-mm 25 --disc-diameter-mm 483 --bts-MPa 12 --json"));
  EXPECT_EQ(wide["cutter"]["tip_width_mm"], 25.0);
  EXPECT_EQ(wide["cutter"]["diameter_mm"], 483.0);
  EXPECT_EQ(wide["rock"]["bts_MPa"], 12.0);
  expect_finite_numbers(wide);
}

TEST(CfmCommand, PsiAndBetaRuleReachTheModel) {
  const nlohmann::json j = parse_json(tbm(kCfm + " --psi 0.2 --beta-rule psi --json"));
  // csm_model_test: F_N = 179.446 kN, F_R = 19.345 kN.
  EXPECT_NEAR(j["normal_kN"].get<double>(), 179.446, 0.001);
  EXPECT_NEAR(j["rolling_kN"].get<double>(), 19.345, 0.001);
  EXPECT_EQ(j["beta_rule"], "psi");
}

TEST(CfmCommand, HumanOutputIsATableWithUnits) {
  const ProgramRun r = tbm(kCfm);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* text : {"normal force F_N", "rolling force F_R", "kN", "kWh/m³", "contact angle φ", "MPa"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text;
  EXPECT_NE(r.out.find("215.1"), std::string::npos) << r.out;
}

TEST(CfmCommand, BadInputIsRefusedWithOneSentence) {
  expect_refused(tbm("cfm --spacing-mm 80 --penetration-mm 0"),
                 "tbm cfm: --penetration-mm (penetration) = 0 is not allowed: it must be in [0.01, 54]");
  expect_refused(tbm("cfm --spacing-mm 10 --penetration-mm 6"),
                 "tbm cfm: --spacing-mm (spacing) = 10 is not allowed: it must be in [19, 432]");
  expect_refused(tbm("cfm --spacing-mm nan --penetration-mm 6"), "tbm cfm: --spacing-mm (spacing) = NaN");
  expect_refused(tbm("cfm --spacing-mm 80 --penetration-mm 6 --psi 0.5"),
                 "tbm cfm: --psi (pressure distribution constant) = 0.5 is not allowed: it must be in [-0.2, 0.2].");
  expect_refused(tbm("cfm --spacing-mm 80 --penetration-mm 6 --beta-rule third"),
                 "tbm cfm: --beta-rule = 'third' is not allowed");
  expect_refused(tbm("cfm --spacing-mm 80 --penetration-mm 6 --ucs-MPa -1"),
                 "tbm cfm: --ucs-MPa (uniaxial compressive strength) = -1 is not allowed: it must be in [1, 1000].");
  expect_refused(tbm("cfm --rock data/rocks/granite.toml --spacing-mm 80 --penetration-mm 6 --bts-MPa 90 --ucs-MPa 80"),
                 "tbm cfm: data/rocks/granite.toml with --ucs-MPa/--bts-MPa: bts_MPa (Brazilian tensile strength) = "
                 "90 is not allowed: it must be less than ucs_MPa = 80.");
  expect_refused(tbm("cfm --spacing-mm 80 --penetration-mm 6 --tip-width-mm 60"),
                 "tbm cfm: --tip-width-mm (tip width) = 60 is not allowed: it must be in [1, 50].");
  expect_refused(tbm("cfm --spacing-mm 80 --penetration-mm 6 --disc-diameter-mm 17"),
                 "tbm cfm: --disc-diameter-mm (disc diameter) = 17 is not allowed: it must be in [100, 700].");
  expect_refused(tbm("cfm --spacing-mm 80 --penetration-mm 6 --rock basalt"),
                 "tbm cfm: rock file 'basalt' was not found: looked for basalt");
  expect_refused(tbm("cfm --spacing-mm 80 --penetration-mm 6 --rock data/cutters/ccs_17in_432mm.toml"),
                 "tbm cfm: data/cutters/ccs_17in_432mm.toml: 'bearing_rolling_resistance' is not a key of a rock file");
  expect_refused(tbm("cfm --penetration-mm 6"), "tbm cfm: the option '--spacing-mm' is required but missing");
  expect_refused(tbm("cfm --spacing-mm eighty --penetration-mm 6"), "tbm cfm: the argument ('eighty')");
  expect_refused(tbm("cfm --spacing-mm 80 --penetration-mm 6 --json --colour red"), "tbm cfm: unrecognised option");
  expect_refused(tbm("cfm --spacing-mm 80 --penetration-mm 6 extra"), "tbm cfm: too many positional options");
}

TEST(CfmCommand, HelpExitsCleanly) {
  const ProgramRun r = tbm("cfm --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--spacing-mm"), std::string::npos);
  EXPECT_NE(r.out.find("--beta-rule"), std::string::npos);
}

TEST(SizeCommand, JsonHasTheDocumentedKeys) {
  const nlohmann::json j =
      parse_json(tbm("size --machine data/machines/gripper_8m.toml --cutter data/cutters/ccs_17in_432mm.toml "
                     "--rock data/rocks/granite.toml --spacing-mm 80 --penetration-mm 6 --json"));
  for (const char* key : {"cutters", "thrust_kN", "torque_kNm", "torque_eq4_kNm", "power_kW", "rpm",
                          "penetration_rate_m_h", "penetration_rate_eq6_m_h", "advance_rate_m_day", "binding_limit",
                          "feasible", "limits", "layout", "head_balance"})
    EXPECT_TRUE(j.contains(key)) << key;
  expect_finite_numbers(j);
  EXPECT_TRUE(j["feasible"].is_boolean());
  EXPECT_TRUE(j["binding_limit"].is_string());
  EXPECT_EQ(j["forces_source"], "csm");
  EXPECT_EQ(j["cutters"].get<int>(), 55);
  EXPECT_EQ(j["layout"].size(), 55u);
  // Forces from the CSM model: F_T = 55 · 215.07 · 1.2 = 14 194.8 kN.
  EXPECT_NEAR(j["normal_kN"].get<double>(), 215.07, 0.01);
  EXPECT_NEAR(j["thrust_kN"].get<double>(), 55 * j["normal_kN"].get<double>() * 1.2, 1e-6);
  EXPECT_EQ(j["binding_limit"], "rim_speed");
  EXPECT_TRUE(j["feasible"].get<bool>());
}

TEST(SizeCommand, GivenForcesMatchTheLibrary) {
  // tbm_sizing_test's hand calculation: F_N = 200, F_R = 25 kN on the 8 m machine.
  const nlohmann::json j =
      parse_json(tbm("size --machine gripper_8m --spacing-mm 80 --penetration-mm 6 --normal-kN 200 "
                     "--rolling-kN 25 --json"));
  EXPECT_EQ(j["forces_source"], "given");
  EXPECT_FALSE(j.contains("rock"));
  EXPECT_NEAR(j["thrust_kN"].get<double>(), 13200.0, 1e-9);
  EXPECT_NEAR(j["torque_kNm"].get<double>(), 3041.677, 1e-3);
  EXPECT_NEAR(j["torque_eq4_kNm"].get<double>(), 3300.0, 1e-9);
  EXPECT_NEAR(j["power_kW"].get<double>(), 2509.383, 1e-3);
  EXPECT_NEAR(j["rpm"].get<double>(), 6.56514, 1e-5);
  EXPECT_NEAR(j["penetration_rate_m_h"].get<double>(), 2.363451, 1e-6);
  EXPECT_NEAR(j["penetration_rate_eq6_m_h"].get<double>(), 3.850276, 1e-6);
  EXPECT_NEAR(j["advance_rate_m_day"].get<double>(), 22.68913, 1e-5);
  EXPECT_NEAR(j["limits"]["cutter_load"]["ratio"].get<double>(), 0.8, 1e-12);
  expect_finite_numbers(j);
}

TEST(SizeCommand, OverloadIsReportedNotRefused) {
  const nlohmann::json j =
      parse_json(tbm("size --spacing-mm 80 --penetration-mm 6 --normal-kN 300 --rolling-kN 30 --json"));
  EXPECT_FALSE(j["feasible"].get<bool>());
  EXPECT_EQ(j["binding_limit"], "cutter_load");
  EXPECT_FALSE(j["limits"]["cutter_load"]["satisfied"].get<bool>());
}

TEST(SizeCommand, HumanOutputIsATableWithUnits) {
  const ProgramRun r = tbm("size --machine gripper_6.2m --spacing-mm 80 --penetration-mm 6 --show-layout");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* text :
       {"thrust F_T (eq. 2)", "kN·m", "kW", "rpm", "m/h", "m/day", "binding limit", "gauge", "centre"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text;
}

TEST(SizeCommand, BadInputIsRefusedWithOneSentence) {
  expect_refused(tbm("size --spacing-mm 80 --penetration-mm 6 --normal-kN 200"),
                 "tbm size: --rolling-kN is missing, which is not allowed");
  expect_refused(tbm("size --spacing-mm 80 --penetration-mm 6 --normal-kN 200 --rolling-kN 20 --rock granite"),
                 "tbm size: --rock is not allowed with --normal-kN and --rolling-kN");
  expect_refused(
      tbm("size --spacing-mm 80 --penetration-mm 6 --normal-kN -200 --rolling-kN 20"),
      "tbm size: --normal-kN (normal force per cutter) = -200 is not allowed: it must be in [0.001, 10000].");
  expect_refused(tbm("size --spacing-mm 80 --penetration-mm 6 --normal-kN 200 --rolling-kN inf"),
                 "tbm size: --rolling-kN (rolling force per cutter) = infinity is not allowed");
  expect_refused(tbm("size --spacing-mm 500 --penetration-mm 6"),
                 "tbm size: --spacing-mm (spacing) = 500 is not allowed: it must be in [19, 432]");
  expect_refused(tbm("size --spacing-mm 80 --penetration-mm 6 --gauge-cutters 0"),
                 "tbm size: --gauge-cutters (gauge cutter count) = 0 is not allowed: it must be in [1, 30].");
  expect_refused(tbm("size --spacing-mm 80 --penetration-mm 6 --centre-cutters -4"),
                 "tbm size: --centre-cutters (centre cutter count) = -4 is not allowed: it must be in [0, 64].");
  expect_refused(tbm("size --spacing-mm 80 --penetration-mm 6 extra"), "tbm size: too many positional options");
  expect_refused(tbm("size --spacing-mm 3000 --penetration-mm 6 --disc-diameter-mm 700 --tip-width-mm 20 --machine "
                     "gripper_6.2m"),
                 "tbm size: --spacing-mm (spacing) = 3000 is not allowed: it must be in [20, 700]");
  expect_refused(tbm("size --spacing-mm 600 --penetration-mm 6 --disc-diameter-mm 700 --machine gripper_6.2m"),
                 "tbm size: spacing_mm (cutter spacing) = 600 is not allowed for a 6.2 m head");
  expect_refused(tbm("size --spacing-mm 80 --penetration-mm 6 --machine nosuch"),
                 "tbm size: machine file 'nosuch' was not found");
  expect_refused(tbm("size --spacing-mm 80 --penetration-mm 6 --max-gauge-tilt-deg 90"),
                 "tbm size: --max-gauge-tilt-deg (tilt of the outermost gauge cutter) = 90 is not allowed");
}

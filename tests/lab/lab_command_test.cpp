// End to end: `tbm lab` as a user runs it, on the shipped first-guess granite.
#include <gtest/gtest.h>

#include "common/tbm_program.hpp"

using namespace tbmdem::test;

TEST(LabCommand, AllReportsTheFourPropertiesAndWritesTheCurves) {
  const fs::path dir = fs::temp_directory_path() / ("tbmdem_lab_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const ProgramRun r =
      tbm("lab all --material granite-initial --particles-across 8 --strain-rate 1 --threads 2 --json"
          " --curve " +
          (dir / "curve.csv").string() + " --cracks " + (dir / "cracks.csv").string());
  const nlohmann::json j = parse_json(r);
  expect_finite_numbers(j);
  for (const char* key : {"ucs_MPa", "bts_MPa", "youngs_modulus_GPa", "poisson_ratio", "broken_bonds_tension",
                          "broken_bonds_shear", "particles", "wall_seconds", "ucs_to_bts"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GT(j["ucs_MPa"].get<double>(), j["bts_MPa"].get<double>());
  EXPECT_GT(j["poisson_ratio"].get<double>(), 0.0);
  EXPECT_LT(j["poisson_ratio"].get<double>(), 0.5);
  EXPECT_GT(j["broken_bonds_tension"].get<int>() + j["broken_bonds_shear"].get<int>(), 0);
  for (const char* file : {"curve-ucs.csv", "curve-brazilian.csv", "cracks-ucs.csv", "cracks-brazilian.csv"}) {
    const std::string text = slurp(dir / file);
    EXPECT_GT(std::count(text.begin(), text.end(), '\n'), 10) << file;
  }
  EXPECT_EQ(slurp(dir / "curve-ucs.csv").rfind("axial_strain,lateral_strain,axial_stress_MPa", 0), 0u);
  fs::remove_all(dir);
}

TEST(LabCommand, SingleTestPutsItsKeysOnTop) {
  const nlohmann::json j = parse_json(tbm("lab ucs --particles-across 6 --strain-rate 2 --json"));
  for (const char* key : {"ucs_MPa", "youngs_modulus_GPa", "poisson_ratio", "particles", "wall_seconds"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_FALSE(j.contains("bts_MPa"));
}

TEST(LabCommand, TriaxialReportsTheFrictionAngleOfBothPeaks) {
  const fs::path dir = fs::temp_directory_path() / ("tbmdem_triaxial_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const nlohmann::json j =
      parse_json(tbm("lab triaxial --material granite-initial --particles-across 6 --strain-rate 2"
                     " --confining-mpa 5 --threads 2 --json --curve " +
                     (dir / "curve.csv").string()));
  expect_finite_numbers(j);
  EXPECT_EQ(j["test"], "triaxial");
  EXPECT_EQ(j["confining_MPa"].get<double>(), 5.0);
  EXPECT_NEAR(j["lateral_stress_at_peak_MPa"].get<double>(), 5.0, 0.1);  // 2 %: a coarse prism, loaded fast
  EXPECT_GT(j["confined_peak_MPa"].get<double>(), j["unconfined_peak_MPa"].get<double>() + 5.0);
  EXPECT_GT(j["friction_angle_deg"].get<double>(), 0.0);
  EXPECT_LT(j["friction_angle_deg"].get<double>(), 90.0);
  for (const char* file : {"curve-unconfined.csv", "curve-confined.csv"}) {
    const std::string text = slurp(dir / file);
    EXPECT_EQ(text.rfind("axial_strain,volumetric_strain,axial_stress_MPa,lateral_stress_MPa", 0), 0u) << file;
    EXPECT_GT(std::count(text.begin(), text.end(), '\n'), 10) << file;
  }
  fs::remove_all(dir);
}

// The flat-joint granite reports its element damage: at the UCS peak some elements have
// broken in tension and in shear while most joints still hold bonded elements, and the
// disc splits (the test ends at its split); a law without elements reports none.
TEST(LabCommand, FlatJointGraniteReportsItsElementDamage) {
  const nlohmann::json j = parse_json(
      tbm("lab all --material granite-coarse-flat-joint --particles-across 6 --strain-rate 2 --threads 2 --json"));
  expect_finite_numbers(j);
  const auto& ucs = j["ucs"];
  ASSERT_TRUE(ucs.contains("damage_at_peak")) << ucs.dump();
  const auto& peak = ucs["damage_at_peak"];
  EXPECT_GT(peak["joint elements broken in tension"].get<int>(), 0);
  EXPECT_GT(peak["joint elements broken in shear"].get<int>(), 0);
  EXPECT_GT(peak["joints partly broken"].get<int>(), 0);
  EXPECT_GT(peak["joint elements bonded"].get<int>(), peak["joint elements broken in tension"].get<int>());
  EXPECT_GT(peak["joint elements installed unbonded"].get<int>(), 0);  // φ_B < 1
  EXPECT_TRUE(j["brazilian"].contains("damage_at_end"));
  EXPECT_TRUE(j["brazilian"]["splits_from_centre"].get<bool>());
  EXPECT_GT(j["ucs_to_bts"].get<double>(), 3.0);  // 6.6 at 6 across and 2 1/s (11.7–14.3 at 10 across, 0.5 1/s)
  const nlohmann::json plain = parse_json(tbm("lab ucs --particles-across 6 --strain-rate 2 --json"));
  EXPECT_FALSE(plain.contains("damage_at_peak"));
}

TEST(LabCommand, BadInputIsRefusedWithOneSentence) {
  expect_refused(tbm("lab shear"), "tbm lab: tbm lab needs the test as its first word");
  expect_refused(tbm("lab triaxial --confining-mpa 0"), "tbm lab: --confining-mpa = 0 is not allowed");
  expect_refused(tbm("lab ucs --confining-mpa 5"), "tbm lab: --confining-mpa is the triaxial test's confinement");
  expect_refused(tbm("lab ucs --particles-across 3"), "tbm lab: particles across the specimen = 3 is not allowed");
  expect_refused(tbm("lab ucs --material no-such-material"), "tbm lab: material file 'no-such-material' was not found");
  expect_refused(tbm("lab brazilian --strain-rate -1"), "tbm lab: strain rate (1/s) = -1 is not allowed");
}

// The cutting speed number v/v*: closed forms.
#include "tbmdem/scenes/cutting_speed.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "tbmdem/models/preset_files.hpp"
#include "tbmdem/scenes/cutting_presets.hpp"
#include "tbmdem/scenes/linear_cutting.hpp"
#include "test_scenes.hpp"

namespace tbmdem::dem::cutting_speed_test {  // each suite in its own namespace: the suites are compiled in batches
namespace {

// v* = σ_b/√(ρ E_c) of the shipped granite-initial: 33 MPa / √(2650 · 76.5 GPa).
TEST(CuttingSpeed, StrengthWaveSpeedOfGraniteInitialIsTheClosedForm) {
  const models::DemMaterial m =
      models::load_dem_material(std::filesystem::path(TBMDEM_SOURCE_DIR) / "data/materials/granite-initial.toml");
  const double expected = 33e6 / std::sqrt(2650.0 * 76.5e9);
  EXPECT_NEAR(bond_strength_wave_speed(m), expected, 1e-12 * expected);
  EXPECT_NEAR(expected, 2.317, 0.001);
  EXPECT_NEAR(cutting_speed_number(5.0, m), 5.0 / expected, 1e-12);
}

// The number is the cutter's travel in one sphere's contact period over the bond's
// breaking stretch, up to √(2/3), at any sphere radius: with the engine's bond
// stiffness k_n = E_c·πr²/(2r) and the stretch that reaches R_n = σ_b·πr² (the break
// of BondBreakage.TensionBreaksAtFirstStepWhereNormalForceReachesStrength).
TEST(CuttingSpeed, NumberIsTravelPerContactPeriodOverBreakingStretchAtAnyRadius) {
  models::DemMaterial m;
  m.bond_youngs_modulus = 60e9;
  m.bond_tensile_strength = 25e6;
  m.density = 2700.0;
  const double speed = 1.7;  // m/s
  for (const double r : {1e-3, 2.7e-3, 4e-3, 10e-3}) {
    const double area = kPi * r * r;
    const double kn = test::normal_stiffness(m.bond_youngs_modulus, r, 2.0 * r);
    const double mass = m.density * 4.0 / 3.0 * kPi * r * r * r;
    const double contact_period = std::sqrt(mass / kn);                   // s
    const double breaking_stretch = m.bond_tensile_strength * area / kn;  // m
    EXPECT_NEAR(speed * contact_period / breaking_stretch / cutting_speed_number(speed, m), std::sqrt(2.0 / 3.0), 1e-12)
        << "r = " << r;
  }
}

// `paper` and `fine` cut at the quasi-static bound of any material (v = 0.27 v*, so
// 0.626 m/s for granite-initial and faster for a stronger rock); `coarse` keeps its fixed
// 5 m/s, which is 2.16 v* for granite-initial and reported as not quasi-static.
TEST(CuttingSpeed, PaperAndFinePresetsCutAtTheQuasiStaticBoundOfEachMaterial) {
  models::DemMaterial m =
      models::load_dem_material(std::filesystem::path(TBMDEM_SOURCE_DIR) / "data/materials/granite-initial.toml");
  const double v_star = bond_strength_wave_speed(m);
  for (const char* name : {"paper", "fine"}) {
    const double v = preset_cutter_speed(cutting_preset(name), m);
    EXPECT_NEAR(v, kQuasiStaticSpeedNumber * v_star, 1e-12) << name;
    EXPECT_NEAR(v, 0.626, 0.001) << name;
    EXPECT_LE(cutting_speed_number(v, m), kQuasiStaticSpeedNumber * (1 + 1e-12)) << name;
  }
  EXPECT_EQ(preset_cutter_speed(cutting_preset("coarse"), m), 5.0);
  EXPECT_GT(cutting_speed_number(5.0, m), kQuasiStaticSpeedNumber);
  m.bond_tensile_strength *= 2.0;  // twice the strength: twice v*, twice the preset's speed
  EXPECT_NEAR(preset_cutter_speed(cutting_preset("paper"), m), 2.0 * kQuasiStaticSpeedNumber * v_star, 1e-12);
}

// tbm calibrate --preset P calibrates at this radius: `paper` is the paper's 2.7 mm even
// from a start material of another radius (a 4 mm start once gave a "paper" file at 4 mm).
TEST(CuttingPresets, CalibrationRadiusIsThePresetsOrThePapersTwoPointSevenMillimetres) {
  EXPECT_EQ(preset_calibration_radius(cutting_preset("coarse")), 4.0e-3);
  EXPECT_EQ(preset_calibration_radius(cutting_preset("paper")), 2.7e-3);
  EXPECT_EQ(preset_calibration_radius(cutting_preset("fine")), 2.0e-3);
}

// The presets' time steps (docs/studies/2026-12-12-cut-shortcuts/README.md, "The quasi-static paper case"): 0.8
// Δt_crit where the cut is quasi-static, 0.5 for the quick look; all below the 0.95 at
// which a bonded block is shown to stay bounded (TimeStepLimit tests).
TEST(CuttingSpeed, QuasiStaticPresetsStepAtEightTenthsOfTheCriticalStep) {
  EXPECT_EQ(cutting_preset("coarse").safety_factor, 0.5);
  EXPECT_EQ(cutting_preset("paper").safety_factor, 0.8);
  EXPECT_EQ(cutting_preset("fine").safety_factor, 0.8);
  for (const auto& p : cutting_presets()) {
    EXPECT_GT(p.safety_factor, 0.0) << p.name;
    EXPECT_LE(p.safety_factor, 0.95) << p.name;
  }
}

// The presets' blocks (docs/studies/2026-12-12-fidelity/README.md "The presets"): `paper` takes the 60 mm steady part
// the paper-case table allowed and the relieved-pass check confirmed, with the default
// margins (the half margins the table allowed read both passes about a fifth low); `fine`
// keeps the table's reference (120 mm) and `coarse` its quick-look 30 mm. apply_cutting_preset
// puts them into the cut's options and leaves the margins to their defaults.
TEST(CuttingPresets, PaperTakesTheTablesSixtyMillimetreSteadyPartWithTheDefaultMargins) {
  EXPECT_EQ(cutting_preset("paper").steady_length, 0.06);
  EXPECT_EQ(cutting_preset("fine").steady_length, 0.12);
  EXPECT_EQ(cutting_preset("coarse").steady_length, 0.03);
  const models::DemMaterial m =
      models::load_dem_material(std::filesystem::path(TBMDEM_SOURCE_DIR) / "data/materials/granite-initial.toml");
  for (const auto& p : cutting_presets()) {
    LinearCuttingOptions o;
    apply_cutting_preset(p, m, o);
    EXPECT_EQ(o.margins.steady_length, p.steady_length) << p.name;
    EXPECT_EQ(o.margins.side, 0.0) << p.name;  // the defaults
    EXPECT_EQ(o.margins.below, 0.0) << p.name;
    EXPECT_NO_THROW(o.margins.validate()) << p.name;
  }
}

// `--preset`'s help in tbm cut, design and study: every preset by name with its purpose,
// in the presets' order, joined "coarse (…), paper (…) or fine (…)".
TEST(CuttingPresets, HelpNamesEveryPresetWithItsPurposeInOrder) {
  const auto& presets = cutting_presets();
  ASSERT_EQ(presets.size(), 3u);
  for (const auto& p : presets) EXPECT_FALSE(p.purpose.empty()) << p.name;
  const std::string expected =
      "coarse (" + presets[0].purpose + "), paper (" + presets[1].purpose + ") or fine (" + presets[2].purpose + ")";
  EXPECT_EQ(cutting_presets_help(), expected);
}

}  // namespace
}  // namespace tbmdem::dem::cutting_speed_test

// TOML presets: the shipped files load with the numbers they document, and broken
// files are refused with one sentence naming the file and the key.
#include "tbmdem/models/preset_files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "model_fixtures.hpp"
#include "tbmdem/models/data_files.hpp"

using namespace tbmdem::models;
using namespace tbmdem::models::testing;
namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(TBMDEM_SOURCE_DIR) / "data";

/// A scratch file, removed when the test ends.
class TempFile {
 public:
  explicit TempFile(const std::string& text) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("tbmdem_" + std::string(info->name()) + "_" + std::to_string(::getpid()) +
                                         "_" + std::to_string(counter_++) + ".toml");
    std::ofstream(path_) << text;
  }
  ~TempFile() { fs::remove(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  static inline int counter_ = 0;
};

const char* kGraniteText = R"(name = "granite"
ucs_MPa = 147.3
bts_MPa = 10.2
youngs_modulus_MPa = 40000
poisson_ratio = 0.24
density_kg_m3 = 2650
friction_coefficient = 0.879
)";

}  // namespace

TEST(PresetFiles, ShippedGraniteIsThePapersTableOne) {
  const Rock r = load_rock(kData / "rocks" / "granite.toml");
  EXPECT_EQ(r.name, "granite");
  EXPECT_FALSE(r.source.empty());
  EXPECT_EQ(r.ucs, 147.3e6);
  EXPECT_EQ(r.bts, 10.2e6);
  EXPECT_EQ(r.youngs_modulus, 40000e6);
  EXPECT_EQ(r.poisson_ratio, 0.24);
  EXPECT_EQ(r.density, 2650.0);
  EXPECT_EQ(r.friction_coefficient, 0.879);
}

TEST(PresetFiles, ShippedCuttersLoad) {
  const DiscCutter c17 = load_disc_cutter(kData / "cutters" / "ccs_17in_432mm.toml");
  EXPECT_EQ(c17.diameter, 0.432);
  EXPECT_EQ(c17.tip_width, 0.019);
  EXPECT_EQ(c17.rated_load, 250e3);
  EXPECT_DOUBLE_EQ(c17.max_rim_speed, 2.75);
  EXPECT_GT(c17.tip_fillet_radius, 0.0);
  EXPECT_GT(c17.flank_half_angle, 0.0);
  const DiscCutter c19 = load_disc_cutter(kData / "cutters" / "ccs_19in_483mm.toml");
  EXPECT_EQ(c19.diameter, 0.483);
  EXPECT_GE(c19.tip_width, 0.019);
  EXPECT_LE(c19.tip_width, 0.020);
  EXPECT_EQ(c19.rated_load, 315e3);
}

TEST(PresetFiles, ShippedMachinesLoadAndFitTheirCutters) {
  for (const char* name : {"gripper_6.2m.toml", "gripper_8m.toml"}) {
    SCOPED_TRACE(name);
    const Machine m = load_machine(kData / "machines" / name);
    EXPECT_FALSE(m.name.empty());
    EXPECT_DOUBLE_EQ(m.friction_loss_factor, 1.2);
    // The drive is faster than the 17-inch gauge cutter allows: the rim speed is the
    // usual speed limit on hard-rock heads.
    EXPECT_GT(m.max_rotational_speed, 2.75 / (m.diameter / 2.0));
  }
  EXPECT_EQ(load_machine(kData / "machines" / "gripper_8m.toml").diameter, 8.0);
  EXPECT_EQ(load_machine(kData / "machines" / "gripper_6.2m.toml").diameter, 6.2);
}

TEST(PresetFiles, EveryShippedFileLoads) {
  std::size_t files = 0;
  for (const auto& [folder, load] : std::vector<std::pair<std::string, std::function<void(const fs::path&)>>>{
           {"rocks", [](const fs::path& p) { load_rock(p); }},
           {"cutters", [](const fs::path& p) { load_disc_cutter(p); }},
           {"machines", [](const fs::path& p) { load_machine(p); }}}) {
    for (const auto& entry : fs::directory_iterator(kData / folder)) {
      if (entry.path().extension() != ".toml") continue;
      SCOPED_TRACE(entry.path().string());
      EXPECT_NO_THROW(load(entry.path()));
      ++files;
    }
  }
  EXPECT_GE(files, 5u);
}

TEST(PresetFiles, TextMatchesTheFile) {
  const Rock r = parse_rock(kGraniteText, "inline");
  EXPECT_EQ(r.ucs, granite().ucs);
  EXPECT_EQ(r.youngs_modulus, granite().youngs_modulus);  // an integer is a number too
  EXPECT_TRUE(r.source.empty());                          // source is optional
}

TEST(PresetFiles, RefusesAnUnknownKeyAndSuggestsTheIntendedOne) {
  std::string text = kGraniteText;
  text.replace(text.find("ucs_MPa"), 7, "ucs_mpa");
  const TempFile file(text);
  EXPECT_EQ(input_error([&] { load_rock(file.path()); }),
            file.path().string() + ": 'ucs_mpa' is not a key of a rock file (did you mean 'ucs_MPa'?).");
}

TEST(PresetFiles, RefusesAnUnknownKeyWithNoNearNeighbour) {
  const std::string m = input_error([&] { parse_rock(std::string(kGraniteText) + "colour = \"grey\"\n", "r.toml"); });
  EXPECT_EQ(m,
            "r.toml: 'colour' is not a key of a rock file; its keys are name, source, ucs_MPa, bts_MPa, "
            "youngs_modulus_MPa, poisson_ratio, density_kg_m3, friction_coefficient.");
}

TEST(PresetFiles, RefusesAMissingKey) {
  std::string text = kGraniteText;
  text.erase(text.find("bts_MPa"), std::string("bts_MPa = 10.2\n").size());
  const TempFile file(text);
  EXPECT_EQ(input_error([&] { load_rock(file.path()); }),
            file.path().string() + ": the rock file lacks the required key 'bts_MPa' (Brazilian tensile strength).");
  EXPECT_EQ(input_error([&] { parse_machine("name = \"m\"\n", "m.toml"); }),
            "m.toml: the machine file lacks the required key 'diameter_m' (bored diameter).");
  EXPECT_EQ(input_error([&] { parse_rock("ucs_MPa = 1\n", "n.toml"); })
                .rfind("n.toml: the rock file lacks the "
                       "required key 'name'",
                       0),
            0u);
}

TEST(PresetFiles, RefusesAValueOfTheWrongType) {
  std::string text = kGraniteText;
  text.replace(text.find("147.3"), 5, "\"147.3\"");
  EXPECT_EQ(input_error([&] { parse_rock(text, "t.toml"); }),
            "t.toml: ucs_MPa (uniaxial compressive strength) is text, which is not allowed: it must be a number.");
  EXPECT_EQ(input_error([&] { parse_rock(std::string(kGraniteText).replace(0, 16, "name = 3"), "n.toml"); }),
            "n.toml: name (the rock's name) is a number, which is not allowed: it must be text in quotes.");
}

TEST(PresetFiles, RefusesAValueOutOfRangeNamingTheFile) {
  std::string text = kGraniteText;
  text.replace(text.find("0.24"), 4, "0.7");
  const TempFile file(text);
  EXPECT_EQ(input_error([&] { load_rock(file.path()); }),
            file.path().string() + ": poisson_ratio (Poisson's ratio) = 0.7 is not allowed: it must be in (0, 0.5).");
}

TEST(PresetFiles, RefusesABrokenCrossFieldRule) {
  std::string text = kGraniteText;
  text.replace(text.find("10.2"), 4, "14.73");
  text.replace(text.find("147.3"), 5, "10.2");
  EXPECT_EQ(input_error([&] { parse_rock(text, "swap.toml"); }),
            "swap.toml: bts_MPa (Brazilian tensile strength) = 14.73 is not allowed: it must be less than ucs_MPa = "
            "10.2.");
}

TEST(PresetFiles, RefusesTextThatIsNotToml) {
  const TempFile file("name = \"granite\"\nucs_MPa = = 3\n");
  const std::string m = input_error([&] { load_rock(file.path()); });
  EXPECT_EQ(m.rfind(file.path().string() + ": not valid TOML at line 2, column ", 0), 0u) << m;
  EXPECT_TRUE(one_sentence(m)) << m;
}

TEST(PresetFiles, RefusesAMissingFile) {
  EXPECT_EQ(input_error([&] { load_rock("/no/such/rock.toml"); }),
            "/no/such/rock.toml: there is no such file (a TOML file was expected).");
  EXPECT_EQ(input_error([&] { load_machine(kData); }),
            kData.string() + ": there is no such file (a TOML file was expected).");
}

TEST(PresetFiles, RefusesACutterFileGivenAsARock) {
  const std::string m = input_error([&] { load_rock(kData / "cutters" / "ccs_17in_432mm.toml"); });
  EXPECT_NE(m.find("'bearing_rolling_resistance' is not a key of a rock file"), std::string::npos) << m;
}

TEST(DataFiles, ResolvesPresetNamesAndPaths) {
  const fs::path granite = fs::weakly_canonical(kData / "rocks" / "granite.toml");
  EXPECT_EQ(fs::weakly_canonical(resolve_preset_file("granite", PresetKind::Rock)), granite);
  EXPECT_EQ(fs::weakly_canonical(resolve_preset_file("granite.toml", PresetKind::Rock)), granite);
  EXPECT_EQ(fs::weakly_canonical(resolve_preset_file("rocks/granite.toml", PresetKind::Rock)), granite);
  // "data/..." means the file in the data directory, whatever the working directory.
  const fs::path cwd = fs::current_path();
  fs::current_path(fs::temp_directory_path());
  EXPECT_EQ(fs::weakly_canonical(resolve_preset_file("data/rocks/granite.toml", PresetKind::Rock)), granite);
  fs::current_path(cwd);
  EXPECT_EQ(fs::weakly_canonical(resolve_preset_file("gripper_6.2m", PresetKind::Machine)),
            fs::weakly_canonical(kData / "machines" / "gripper_6.2m.toml"));
  EXPECT_EQ(fs::weakly_canonical(resolve_preset_file("ccs_19in_483mm", PresetKind::DiscCutter)),
            fs::weakly_canonical(kData / "cutters" / "ccs_19in_483mm.toml"));
}

TEST(DataFiles, ThePathAsGivenComesFirst) {
  const TempFile file(kGraniteText);
  EXPECT_EQ(resolve_preset_file(file.path().string(), PresetKind::Rock), file.path());
}

TEST(DataFiles, EnvironmentDirectoryComesBeforeTheSourceTree) {
  const fs::path dir = fs::temp_directory_path() / ("tbmdem_data_" + std::to_string(::getpid()));
  fs::create_directories(dir / "rocks");
  std::ofstream(dir / "rocks" / "granite.toml") << kGraniteText;
  ::setenv("TBMDEM_DATA_DIR", dir.c_str(), 1);
  EXPECT_EQ(fs::weakly_canonical(resolve_preset_file("granite", PresetKind::Rock)),
            fs::weakly_canonical(dir / "rocks" / "granite.toml"));
  ::unsetenv("TBMDEM_DATA_DIR");
  fs::remove_all(dir);
}

// What the program writes names a shipped file the same on every machine.
TEST(DataFiles, AFileInADataDirectoryIsNamedRelativeToIt) {
  EXPECT_EQ(data_relative_name(resolve_preset_file("granite", PresetKind::Rock)), "data/rocks/granite.toml");
  EXPECT_EQ(data_relative_name(fs::weakly_canonical(kData / "materials" / "granite-paper.toml")),
            "data/materials/granite-paper.toml");
  const TempFile outside(kGraniteText);  // not in a data directory: its path as given
  EXPECT_EQ(data_relative_name(outside.path()), outside.path().string());
  const fs::path dir = fs::temp_directory_path() / ("tbmdem_data_name_" + std::to_string(::getpid()));
  fs::create_directories(dir / "rocks");
  std::ofstream(dir / "rocks" / "basalt.toml") << kGraniteText;
  ::setenv("TBMDEM_DATA_DIR", dir.c_str(), 1);  // a data directory of the user's
  EXPECT_EQ(data_relative_name(dir / "rocks" / "basalt.toml"), "data/rocks/basalt.toml");
  ::unsetenv("TBMDEM_DATA_DIR");
  EXPECT_EQ(data_relative_name(dir / "rocks" / "basalt.toml"), (dir / "rocks" / "basalt.toml").string());
  fs::remove_all(dir);
}

TEST(DataFiles, ADataFileIsNamedTheSameThroughALinkARelativePathOrANestedDirectory) {
  const fs::path dir = fs::temp_directory_path() / ("tbmdem_data_link_" + std::to_string(::getpid()));
  fs::create_directories(dir / "real" / "rocks");
  std::ofstream(dir / "real" / "rocks" / "basalt.toml") << kGraniteText;
  fs::create_directory_symlink(dir / "real", dir / "link");
  ::setenv("TBMDEM_DATA_DIR", (dir / "link").c_str(), 1);  // the data directory reached through a link
  EXPECT_EQ(data_relative_name(dir / "link" / "rocks" / "basalt.toml"), "data/rocks/basalt.toml");
  EXPECT_EQ(data_relative_name(dir / "real" / "rocks" / "basalt.toml"), "data/rocks/basalt.toml");
  const fs::path cwd = fs::current_path();
  fs::current_path(dir / "real");
  EXPECT_EQ(data_relative_name("rocks/basalt.toml"), "data/rocks/basalt.toml");  // relative to the working directory
  fs::current_path(cwd);
  // A data directory inside another (the source tree given as $TBMDEM_DATA_DIR): the deepest names the file.
  ::setenv("TBMDEM_DATA_DIR", fs::weakly_canonical(kData).parent_path().c_str(), 1);
  EXPECT_EQ(data_relative_name(kData / "rocks" / "granite.toml"), "data/rocks/granite.toml");
  ::unsetenv("TBMDEM_DATA_DIR");
  fs::remove_all(dir);
}

TEST(DataFiles, NotFoundSaysWhereItLooked) {
  const std::string m = input_error([&] { resolve_preset_file("basalt", PresetKind::Rock); });
  EXPECT_EQ(m.rfind("rock file 'basalt' was not found: looked for basalt, ", 0), 0u) << m;
  EXPECT_NE(m.find((fs::weakly_canonical(kData) / "rocks" / "basalt.toml").string()), std::string::npos) << m;
  EXPECT_TRUE(one_sentence(m));
}

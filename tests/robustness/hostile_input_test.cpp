// The catalogue of hostile inputs: each case is a command line a careless or hostile
// user could type, the exit code it must end with, words its refusal must hold (the
// flag or file, the value, the rule) and the rule that nothing on disk changes unless the
// command succeeded. Add a case when a new way of misusing tbm is found.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/tbm_program.hpp"

namespace fs = std::filesystem;
using tbmdem::test::slurp;

namespace {

/// A scratch folder per case, removed afterwards; what lies in it (paths, sizes, contents,
/// kinds) is compared before and after the command.
class Workspace {
 public:
  Workspace() {
    static int counter = 0;
    dir_ =
        fs::temp_directory_path() / ("tbmdem_hostile_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~Workspace() { fs::remove_all(dir_); }
  const fs::path& dir() const { return dir_; }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  /// Every entry: its kind and, for a regular file, its contents; links by their target.
  std::map<std::string, std::string> snapshot() const {
    std::map<std::string, std::string> entries;
    for (auto it = fs::recursive_directory_iterator(dir_); it != fs::recursive_directory_iterator(); ++it) {
      const fs::path p = it->path();
      const auto status = fs::symlink_status(p);
      std::string what = std::to_string(int(status.type()));
      if (status.type() == fs::file_type::symlink) what += " -> " + fs::read_symlink(p).string();
      if (status.type() == fs::file_type::regular) what += " " + slurp(p);
      entries[p.string().substr(dir_.string().size())] = what;
    }
    return entries;
  }

 private:
  fs::path dir_;
};

struct Run {
  int exit_code = -1;
  std::string out, err;
};

/// Runs `tbm <args>` through the shell from the source root, with `redirect` appended
/// (default: stdout and stderr to files of the workspace's parent).
Run shell_tbm(const std::string& args, const std::string& redirect = "") {
  static int counter = 0;
  const fs::path base = fs::temp_directory_path() /
                        ("tbmdem_hostile_run_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const std::string out = base.string() + ".out", err = base.string() + ".err";
  const std::string command = "cd '" + std::string(TBMDEM_SOURCE_DIR) + "' && '" + TBMDEM_TBM_PROGRAM + "' " + args +
                              (redirect.empty() ? " > '" + out + "'" : " " + redirect) + " 2> '" + err + "'";
  const int status = std::system(command.c_str());
  Run r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = fs::exists(out) ? slurp(out) : "";
  r.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

/// A case of the catalogue. `args` may hold {ws} for the workspace folder; `prepare` sets
/// the workspace up before the command (links, files, folders).
struct HostileCase {
  std::string name;
  std::string args;
  int exit_code;
  std::vector<std::string> message;  ///< each must appear in stderr
  std::string redirect = {};         ///< shell redirection of stdout (default: a file)
  void (*prepare)(const Workspace&) = nullptr;
};

std::string with_workspace(std::string text, const Workspace& ws) {
  for (std::size_t at; (at = text.find("{ws}")) != std::string::npos;) text.replace(at, 4, ws.dir().string());
  return text;
}

void check(const HostileCase& c) {
  SCOPED_TRACE(c.name + ": tbm " + c.args);
  Workspace ws;
  if (c.prepare) c.prepare(ws);
  const auto before = ws.snapshot();
  const Run r = shell_tbm(with_workspace(c.args, ws), with_workspace(c.redirect, ws));
  EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
  for (const auto& words : c.message) EXPECT_NE(r.err.find(with_workspace(words, ws)), std::string::npos) << r.err;
  // One sentence on one line, nothing printed as a result.
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  if (c.redirect.empty()) {
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  EXPECT_EQ(ws.snapshot(), before) << "the workspace changed";
}

const std::string kCut = "cut --preset coarse --spacing-mm 40 --penetration-mm 3 --steady-mm 10";

void make_file(const Workspace& ws) { std::ofstream(ws.dir() / "file") << "not a folder"; }
void make_bad_law_material(const Workspace& ws) {
  std::string text = slurp(fs::path(TBMDEM_SOURCE_DIR) / "data/materials/granite-initial.toml");
  const std::size_t at = text.find("law = \"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find('\n', at) - at, "law = \"quantum-foam\"");
  std::ofstream(ws.dir() / "bad-law.toml") << text;
}
void make_half_ring_material(const Workspace& ws) {
  std::string text = slurp(fs::path(TBMDEM_SOURCE_DIR) / "data/materials/granite-coarse-flat-joint.toml");
  const std::size_t at = text.find("joint_elements_radial = ");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find('\n', at) - at, "joint_elements_radial = 1.5");
  std::ofstream(ws.dir() / "half-ring.toml") << text;
}
void make_huge_packing(const Workspace& ws) { std::ofstream(ws.dir() / "huge.txt") << "0 0 0 1e300\n1 1 1 1e300\n"; }
void make_coincident_packing(const Workspace& ws) {
  std::ofstream out(ws.dir() / "same.txt");
  for (int k = 0; k < 200; ++k) out << "0 0 0 0.002\n";
}
void make_folder(const Workspace& ws) { fs::create_directories(ws.dir() / "packing.txt"); }
void make_link_to_stdout(const Workspace& ws) { fs::create_symlink("/proc/self/fd/1", ws.dir() / "link"); }
void make_checkpoint(const Workspace& ws) {
  fs::create_directories(ws.dir() / "run");
  std::ofstream(ws.dir() / "run" / "cut.checkpoint") << "a cut under way";
}

/// A CFM sweep of one point in {ws}/study, then `patch` applied to its sweep.json.
void make_study(const Workspace& ws, void (*patch)(nlohmann::ordered_json&)) {
  const Run r = shell_tbm("sweep --out '" + ws.path("study") + "' --spacings-mm 80 --penetrations-mm 6");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path file = ws.dir() / "study" / "sweep.json";
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(slurp(file));
  patch(j);
  std::ofstream(file, std::ios::trunc) << j.dump(2);
}
void negative_spacing(const Workspace& ws) {
  make_study(ws, [](nlohmann::ordered_json& j) { j["points"][0]["cfm"]["spacing_mm"] = -80; });
}
void huge_force(const Workspace& ws) {
  make_study(ws, [](nlohmann::ordered_json& j) { j["points"][0]["cfm"]["normal_kN"] = 1e308; });
}
void huge_machine(const Workspace& ws) {
  make_study(ws, [](nlohmann::ordered_json& j) { j["inputs"]["machine"]["diameter_m"] = 1e6; });
}
void no_points(const Workspace& ws) {
  make_study(ws, [](nlohmann::ordered_json& j) { j["points"] = nlohmann::ordered_json::array(); });
}
void wrong_shape(const Workspace& ws) {
  make_study(ws, [](nlohmann::ordered_json& j) { j["inputs"]["rock"] = nlohmann::ordered_json::array({1, 2}); });
}

const std::vector<HostileCase>& catalogue() {
  static const std::vector<HostileCase> cases = {
      // Counts and seeds are read as signed numbers and range-checked with the value as typed.
      {"negative warm-up",
       "bench --particles 500 --steps 10 --warmup -1",
       2,
       {"the option '--warmup' = -1 is not allowed: it must be 0 or more"}},
      {"negative seed", "lab ucs --seed -1", 2, {"'--seed' = -1 is not allowed: it must be 0 or more"}},
      {"negative particle count", "bench --particles -500", 2, {"'--particles' = -500 is not allowed"}},
      {"fractional step count", "bench --steps 1.5", 2, {"'--steps' = 1.5 is not allowed: it must be a whole number"}},
      {"count beyond 64 bits", "bench --steps 99999999999999999999", 2, {"'--steps' = 99999999999999999999"}},
      // Standard output that cannot take the result.
      {"full standard output (json)",
       "cfm --spacing-mm 80 --penetration-mm 6 --json",
       1,
       {"could not be written to standard output"},
       "> /dev/full"},
      {"full standard output (table)",
       "size --spacing-mm 80 --penetration-mm 6",
       1,
       {"could not be written to standard output"},
       "> /dev/full"},
      {"closed standard output", "cfm --spacing-mm 80 --penetration-mm 6", 1, {"standard output is closed"}, ">&-"},
      // Outputs are written only as new or regular files.
      {"packing written onto a folder",
       "bench --particles 2000 --steps 1 --write-packing {ws}/packing.txt",
       2,
       {"{ws}/packing.txt is a folder"},
       "",
       make_folder},
      {"packing written onto a device",
       "bench --particles 2000 --steps 1 --write-packing /dev/null",
       2,
       {"/dev/null is a device"}},
      {"packing written through a link",
       "bench --particles 2000 --steps 1 --write-packing {ws}/link",
       2,
       {"{ws}/link is a symbolic link"},
       "",
       make_link_to_stdout},
      // Options that silently meant something else.
      {"zero side margin", kCut + " --side-margin-mm 0", 2, {"--side-margin-mm", "= 0 is not allowed"}},
      {"zero depth margin", kCut + " --depth-margin-mm 0", 2, {"--depth-margin-mm", "= 0 is not allowed"}},
      {"checkpoint interval without a folder",
       kCut + " --checkpoint-minutes 1",
       2,
       {"--checkpoint-minutes was given without --out"}},
      {"a million VTK frames",
       kCut + " --out {ws}/run --vtk-every-mm 1e-9",
       2,
       {"--vtk-every-mm = 1e-09 would write about", "it must be at least"}},
      {"a cut under way started again",
       kCut + " --out {ws}/run",
       2,
       {"{ws}/run/cut.checkpoint holds a cut under way: --resume continues it"},
       "",
       make_checkpoint},
      {"sweep into a folder named ''", "sweep --out ''", 2, {"--out = '' is not allowed: it must name where to write"}},
      {"two outputs on one file",
       "lab ucs --curve {ws}/f.csv --cracks {ws}/f.csv",
       2,
       {"--cracks and --curve both name {ws}/f.csv: each output needs a file of its own"}},
      {"curve written onto /dev/full", "lab ucs --curve /dev/full", 2, {"/dev/full is a device"}},
      {"calibration written under a file",
       "calibrate --out {ws}/file/material.toml",
       2,
       {"--out '{ws}/file/material.toml' is not allowed: its folder {ws}/file does not exist"},
       "",
       make_file},
      {"calibration written onto a folder", "calibrate --out {ws}", 2, {"is a folder"}},
      {"calibration started from an unknown law",
       "calibrate --start {ws}/bad-law.toml",
       2,
       {"--start {ws}/bad-law.toml: law = \"quantum-foam\" is not a contact law"},
       "",
       make_bad_law_material},
      // One reading of comma lists for every flag.
      {"list with an empty item", "study lab --resolutions 6,,8", 2, {"--resolutions = 6,,8 is not allowed"}},
      {"list with a trailing comma", "sweep --spacings-mm 80,", 2, {"--spacings-mm = 80, is not allowed"}},
      {"list with nan",
       "sweep --spacings-mm 80,nan",
       2,
       {"--spacings-mm = 80,nan is not allowed: every number must be finite"}},
      // Messages that name the flag and speak its unit.
      {"spacing below the tip width",
       "cut --spacing-mm 10 --penetration-mm 6",
       2,
       {"--spacing-mm (spacing) = 10 is not allowed: it must be in [19, 432]"}},
      {"material that is a device", "lab ucs --material /dev/null", 2, {"'/dev/null' is not a regular file"}},
      {"material that is a folder", "lab ucs --material data", 2, {"'data' is a folder"}},
      {"material of an unknown law",
       "lab ucs --material {ws}/bad-law.toml",
       2,
       {"law = \"quantum-foam\" is not a contact law: it must be"},
       "",
       make_bad_law_material},
      {"flat joint with half a ring of elements",
       "lab ucs --material {ws}/half-ring.toml",
       2,
       {"elements_radial (rings of elements) = 1.5 is not allowed: it must be a whole number"},
       "",
       make_half_ring_material},
      {"packing of spheres a light-year wide",
       "bench --packing {ws}/huge.txt",
       2,
       {"huge.txt line 1 radius (m) = 1e+300 is not allowed: it must be in [1e-06, 1]"},
       "",
       make_huge_packing},
      {"packing of coincident spheres",
       "bench --packing {ws}/same.txt",
       2,
       {"they overlap (or coincide)"},
       "",
       make_coincident_packing},
      {"packing that is a folder", "bench --packing {ws}", 2, {"is not a regular file"}},
      {"output folder under a file",
       kCut + " --out {ws}/file/run",
       2,
       {"{ws}/file/run cannot be used: Not a directory"},
       "",
       make_file},
      {"file name of 300 characters",
       "lab ucs --curve {ws}/" + std::string(300, 'c') + ".csv",
       2,
       {"characters long, above the 255 a file system allows"}},
      // A study folder is checked with the inputs' own tables before a report is written.
      {"report of a negative spacing",
       "report --in {ws}/study",
       2,
       {"sweep.json: points[0].cfm.spacing_mm (spacing S", "= -80 is not allowed"},
       "",
       negative_spacing},
      {"report of an impossible force",
       "report --in {ws}/study",
       2,
       {"points[0].cfm.normal_kN (normal force F_N, kN) = 1e+308 is not allowed"},
       "",
       huge_force},
      {"report of a machine a kilometre wide",
       "report --in {ws}/study",
       2,
       {"sweep.json: inputs.machine.diameter_m", "is not allowed"},
       "",
       huge_machine},
      {"report of a sweep without points",
       "report --in {ws}/study",
       2,
       {"sweep.json: points is empty: a report needs at least one point."},
       "",
       no_points},
      {"report of a file of another shape",
       "report --in {ws}/study",
       2,
       {"sweep.json: inputs.rock is not allowed: it must be a JSON object"},
       "",
       wrong_shape},
  };
  return cases;
}

}  // namespace

// Every command's --help shows its defaults as a person would type them: no
// 17-digit round-off of a double ("0.40000000000000002").
TEST(Help, DefaultsReadAsTyped) {
  for (const char* command : {"cut", "lab ucs", "bench", "calibrate", "sweep", "optimize", "design", "study fidelity",
                              "study lab", "size", "cfm", "report"}) {
    const auto r = shell_tbm(std::string(command) + " --help");
    EXPECT_EQ(r.exit_code, 0) << command;
    for (std::size_t at = r.out.find("(="); at != std::string::npos; at = r.out.find("(=", at + 2)) {
      const std::string value = r.out.substr(at + 2, r.out.find(')', at) - at - 2);
      const bool number = value.find_first_not_of("0123456789.-+e") == std::string::npos;
      if (number) {
        EXPECT_LE(value.size(), 12u) << command << ": default " << value;
      }
    }
  }
}

class HostileInput : public ::testing::TestWithParam<std::size_t> {};

TEST_P(HostileInput, IsRefusedWithASentenceAndChangesNothing) { check(catalogue()[GetParam()]); }

INSTANTIATE_TEST_SUITE_P(Catalogue, HostileInput, ::testing::Range<std::size_t>(0, catalogue().size()),
                         [](const ::testing::TestParamInfo<std::size_t>& param) {
                           std::string name = catalogue()[param.param].name;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

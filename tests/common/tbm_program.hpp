#pragma once
// Running the real `tbm` program from tests, as a user would: exit code, stdout,
// stderr; JSON checks; the one-sentence refusal every command gives bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace tbmdem::test {

namespace fs = std::filesystem;

struct ProgramRun {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `tbm <args>` from the source tree's root (so data/... paths work as typed).
inline ProgramRun tbm(const std::string& args) {
  static int counter = 0;  // one file pair per run
  const fs::path base =
      fs::temp_directory_path() / ("tbmdem_cmd_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const std::string command = "cd '" + std::string(TBMDEM_SOURCE_DIR) + "' && '" + TBMDEM_TBM_PROGRAM + "' " + args +
                              " > '" + base.string() + ".out' 2> '" + base.string() + ".err'";
  const int status = std::system(command.c_str());
  ProgramRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(base.string() + ".out");
  r.err = slurp(base.string() + ".err");
  fs::remove(base.string() + ".out");
  fs::remove(base.string() + ".err");
  return r;
}

inline nlohmann::json parse_json(const ProgramRun& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  return nlohmann::json::parse(r.out);  // throws (fails the test) unless stdout is exactly one JSON value
}

/// As parse_json, for a run that may warn: every line on stderr must be a warning.
inline nlohmann::json parse_json_allowing_warnings(const ProgramRun& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.err);
  for (std::string line; std::getline(lines, line);)
    EXPECT_NE(line.find(": warning: "), std::string::npos) << "not a warning: " << line;
  return nlohmann::json::parse(r.out);
}

inline void expect_finite_numbers(const nlohmann::json& j, const std::string& where = "") {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) expect_finite_numbers(v, where + "." + k);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) expect_finite_numbers(j[i], where + "[" + std::to_string(i) + "]");
  } else {
    EXPECT_FALSE(j.is_null()) << where << " is null (a NaN or infinity)";
    if (j.is_number()) {
      EXPECT_TRUE(std::isfinite(j.get<double>())) << where;
    }
  }
}

/// Exit code 2, nothing on stdout, one sentence on one line of stderr starting with `start`.
inline void expect_refused(const ProgramRun& r, const std::string& start) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.back(), '\n');
  const std::string line = r.err.substr(0, r.err.size() - 1);
  EXPECT_EQ(line.find('\n'), std::string::npos) << "one line: " << r.err;
  EXPECT_EQ(line.back(), '.') << r.err;
  EXPECT_EQ(line.rfind(start, 0), 0u) << r.err;
}

}  // namespace tbmdem::test

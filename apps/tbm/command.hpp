#pragma once
// A tbm subcommand: a name, one line of help, and a function of its arguments.
// Adding a command is one file and one line in main.cpp's table.

#include <string>
#include <vector>

namespace tbmdem::app {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const std::vector<std::string>& args);  ///< exit code
};

int run_bench(const std::vector<std::string>& args);

/// Exit codes shared by every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;     ///< an unexpected error
inline constexpr int kExitBadInput = 2;    ///< refused input (one sentence on stderr)
inline constexpr int kExitSimulation = 3;  ///< the simulation could not go on

}  // namespace tbmdem::app

#pragma once
// A tbm subcommand: a name, one line of help, and a function of its arguments.
// Adding a command is one file: it defines its run function and registers it
// with a static CommandRegistration; main.cpp never changes.

#include <string>
#include <vector>

namespace tbmdem::app {

using CommandFunction = int (*)(const std::vector<std::string>& args);  ///< returns the exit code

struct Command {
  std::string name;
  std::string summary;
  CommandFunction run;
  int order;  ///< position in `tbm --help` (the pipeline's order)
};

/// Every registered command, sorted by `order`.
const std::vector<Command>& commands();

/// Registers a command at static-initialization time.
struct CommandRegistration {
  CommandRegistration(const char* name, const char* summary, CommandFunction run, int order);
};

/// Exit codes shared by every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;     ///< an unexpected error
inline constexpr int kExitBadInput = 2;    ///< refused input (one sentence on stderr)
inline constexpr int kExitSimulation = 3;  ///< the simulation could not go on

}  // namespace tbmdem::app

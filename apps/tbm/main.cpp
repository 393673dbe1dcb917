// tbm: the tbmdem command line. `tbm --help` lists the subcommands; each has --help.

#include <boost/program_options/errors.hpp>
#include <cstring>
#include <exception>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "tbmdem/models/validation.hpp"

namespace {

using tbmdem::app::Command;

const Command kCommands[] = {
    {"bench", "engine benchmark: a bonded block pressed by a platen; particle- and pair-steps per second",
     tbmdem::app::run_bench},
};

void print_help(std::ostream& out) {
  out << "tbm — design the cutting side of a hard-rock TBM from a rock's lab data (DEM + CSM model)\n\n"
         "usage: tbm <command> [options]    (tbm <command> --help for its options)\n\ncommands:\n";
  for (const auto& c : kCommands) out << "  " << c.name << std::string(12 - std::strlen(c.name), ' ') << c.summary << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
    print_help(std::cout);
    return argc < 2 ? tbmdem::app::kExitBadInput : tbmdem::app::kExitOk;
  }
  const std::string name = argv[1];
  for (const auto& c : kCommands) {
    if (name != c.name) continue;
    const std::vector<std::string> args(argv + 2, argv + argc);
    try {
      return c.run(args);
    } catch (const tbmdem::InputError& e) {
      std::cerr << "tbm " << name << ": " << e.what() << "\n";
      return tbmdem::app::kExitBadInput;
    } catch (const boost::program_options::error& e) {
      std::cerr << "tbm " << name << ": " << e.what() << " (see tbm " << name << " --help).\n";
      return tbmdem::app::kExitBadInput;
    } catch (const tbmdem::SimulationError& e) {
      std::cerr << "tbm " << name << ": " << e.what() << "\n";
      return tbmdem::app::kExitSimulation;
    } catch (const std::exception& e) {
      std::cerr << "tbm " << name << ": unexpected error: " << e.what() << "\n";
      return tbmdem::app::kExitFailure;
    }
  }
  std::cerr << "tbm: unknown command '" << name << "': it must be one of";
  for (const auto& c : kCommands) std::cerr << " " << c.name;
  std::cerr << " (see tbm --help).\n";
  return tbmdem::app::kExitBadInput;
}

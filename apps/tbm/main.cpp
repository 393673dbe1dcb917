// tbm: the tbmdem command line. `tbm --help` lists the subcommands; each has --help.

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <boost/program_options/errors.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <set>

#include "command.hpp"
#include "job_ranks.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::app {

namespace {
std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace

const std::vector<Command>& commands() { return registry(); }

CommandRegistration::CommandRegistration(const char* name, const char* summary, CommandFunction run, int order) {
  auto& r = registry();
  r.push_back({name, summary, run, order});
  std::stable_sort(r.begin(), r.end(), [](const Command& a, const Command& b) { return a.order < b.order; });
}

}  // namespace tbmdem::app

namespace {

void print_help(std::ostream& out) {
  out << "tbm — design the cutting side of a hard-rock TBM from a rock's lab data (DEM + CSM model)\n\n"
         "usage: tbm <command> [options]    (tbm <command> --help for its options)\n\ncommands:\n";
  for (const auto& c : tbmdem::app::commands())
    out << "  " << std::left << std::setw(12) << c.name << c.summary << "\n";
}

/// `status`, or kExitFailure with a sentence when what the command printed could not all
/// be written (a full disk, a closed or broken standard output): output lost is a failure.
int with_output_checked(const std::string& name, int status) {
  std::cout.flush();
  const bool lost = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (!lost) return status;
  std::cerr << "tbm " << name << ": its output could not be written to standard output (" << std::strerror(errno)
            << "): it is lost; write it to a file or a terminal that accepts it.\n";
  return status == tbmdem::app::kExitOk ? tbmdem::app::kExitFailure : status;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tbmdem::app;
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
    print_help(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? kExitBadInput : kExitOk;
  }
  const std::string name = argv[1];
  if (::fcntl(STDOUT_FILENO, F_GETFD) == -1) {  // closed: a file opened next would take its place
    std::cerr << "tbm " << name << ": standard output is closed: tbm prints its results there; "
              << "redirect it to a file or /dev/null instead.\n";
    return kExitFailure;
  }
  start_job_ranks();  // MPI when started by mpirun; then only rank 0 prints
  for (const auto& c : commands()) {
    if (name != c.name) continue;
    const std::vector<std::string> args(argv + 2, argv + argc);
    // Under mpirun only the commands made of independent evaluations spread them;
    // the others would run the same work on every rank.
    static const std::set<std::string> spread{"sweep", "optimize", "design", "calibrate", "study"};
    if (job_ranks().size() > 1 && !spread.count(name)) {
      std::cerr << "tbm " << name << ": tbm " << name << " runs on one machine: start it without mpirun (mpirun "
                << "spreads tbm sweep, optimize, design, calibrate and study).\n";
      return kExitBadInput;
    }
    try {
      return with_output_checked(name, c.run(args));
    } catch (const tbmdem::InputError& e) {
      std::cerr << "tbm " << name << ": " << e.what() << "\n";
      return kExitBadInput;
    } catch (const boost::program_options::error& e) {
      std::cerr << "tbm " << name << ": " << e.what() << " (see tbm " << name << " --help).\n";
      return kExitBadInput;
    } catch (const std::filesystem::filesystem_error& e) {  // a path the user gave that cannot be used
      std::cerr << "tbm " << name << ": " << e.path1().string() << " cannot be used: " << e.code().message()
                << " (check the paths given to tbm " << name << ").\n";
      return kExitBadInput;
    } catch (const tbmdem::SimulationError& e) {
      std::cerr << "tbm " << name << ": " << e.what() << "\n";
      return kExitSimulation;
    } catch (const std::exception& e) {
      std::cerr << "tbm " << name << ": unexpected error: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  std::cerr << "tbm: unknown command '" << name << "': it must be one of";
  for (const auto& c : commands()) std::cerr << " " << c.name;
  std::cerr << " (see tbm --help).\n";
  return kExitBadInput;
}

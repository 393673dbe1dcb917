#include "command_line.hpp"

#include <iostream>

namespace tbmdem::app {

bool parse_flags(const std::vector<std::string>& args, const boost::program_options::options_description& options,
                 boost::program_options::variables_map& vm) {
  namespace po = boost::program_options;
  const po::positional_options_description no_positional;  // every argument is a flag
  // Flags are given whole: no unambiguous-prefix guessing (Boost's default), so a flag a
  // script uses keeps its meaning when a later flag shares its prefix, and what a study's
  // resume key reads (the flags as written) names each flag one way only.
  const int style = po::command_line_style::default_style & ~po::command_line_style::allow_guessing;
  po::store(po::command_line_parser(args).options(options).style(style).positional(no_positional).run(), vm);
  if (vm.count("help")) {
    std::cout << options << "\n";
    return false;
  }
  po::notify(vm);
  return true;
}

}  // namespace tbmdem::app

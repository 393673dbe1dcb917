#include "command_line.hpp"

#include <iostream>

namespace tbmdem::app {

bool parse_flags(const std::vector<std::string>& args, const boost::program_options::options_description& options,
                 boost::program_options::variables_map& vm) {
  namespace po = boost::program_options;
  const po::positional_options_description no_positional;  // every argument is a flag
  po::store(po::command_line_parser(args).options(options).positional(no_positional).run(), vm);
  if (vm.count("help")) {
    std::cout << options << "\n";
    return false;
  }
  po::notify(vm);
  return true;
}

}  // namespace tbmdem::app

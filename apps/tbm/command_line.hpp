#pragma once
// Flag parsing shared by every tbm command: flags only (a stray word is refused
// with a sentence), --help prints the options.

#include <boost/program_options.hpp>
#include <string>
#include <vector>

namespace tbmdem::app {

/// Parses `args` into `vm`. Returns false when --help was asked for (the options
/// were printed on stdout and the command should exit 0); otherwise notifies
/// (required flags, stored values) and returns true. Throws program_options errors.
bool parse_flags(const std::vector<std::string>& args, const boost::program_options::options_description& options,
                 boost::program_options::variables_map& vm);

}  // namespace tbmdem::app

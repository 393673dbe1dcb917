#pragma once
// Flag parsing shared by every tbm command: flags only (a stray word is refused
// with a sentence), --help prints the options.

#include <boost/program_options.hpp>
#include <string>
#include <vector>

namespace boost {
/// Counts and seeds (std::size_t, std::uint64_t) are read as signed numbers and refused
/// when negative, fractional or out of range, naming the flag and the value as given:
/// Boost's own reading would wrap "-1" to 18446744073709551615. Found by argument-
/// dependent lookup (boost::any) from Boost's option parser.
void validate(boost::any& value, const std::vector<std::string>& tokens, unsigned long*, int);
}  // namespace boost

namespace tbmdem::app {

/// Parses `args` into `vm`. Returns false when --help was asked for (the options
/// were printed on stdout and the command should exit 0); otherwise notifies
/// (required flags, stored values) and returns true. Throws program_options errors.
bool parse_flags(const std::vector<std::string>& args, const boost::program_options::options_description& options,
                 boost::program_options::variables_map& vm);

/// A number flag whose default --help shows as typed ("0.4", not Boost's
/// "0.40000000000000002"): po::value(target) with *target as its default.
boost::program_options::typed_value<double>* number_flag(double* target);

/// "a,b,c" → numbers, "" → none. Refuses (naming `flag` and the text as typed) an empty
/// item ("6,,8", "80,"), a word that is not a number and a number that is not finite.
std::vector<double> number_list(const std::string& text, const std::string& flag);

/// When `flag` (without its dashes) was given: checks value_mm > 0, naming --flag, and
/// stores it in metres in `target_m`. A length given is that length: 0 never means "the
/// default" (leave the flag out for the default).
void set_positive_mm(const boost::program_options::variables_map& vm, const std::string& flag, double value_mm,
                     double& target_m);

}  // namespace tbmdem::app

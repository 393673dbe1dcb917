#include "command_line.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>

#include "tbmdem/models/atomic_write.hpp"
#include "tbmdem/models/units.hpp"
#include "tbmdem/models/validation.hpp"

namespace boost {

void validate(boost::any& value, const std::vector<std::string>& tokens, unsigned long*, int) {
  namespace po = boost::program_options;
  po::validators::check_first_occurrence(value);
  const std::string& token = po::validators::get_single_string(tokens);
  const auto refuse = [&](const std::string& why) {
    throw po::error_with_option_name("the option '%canonical_option%' = " + token + " is not allowed: " + why);
  };
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  const long long n = std::strtoll(begin, &end, 10);
  if (token.empty() || end == begin || *end != '\0') refuse("it must be a whole number (a count or a seed)");
  if (errno == ERANGE) refuse("it must be at most 9223372036854775807");
  if (n < 0) refuse("it must be 0 or more");
  value = boost::any(static_cast<unsigned long>(n));
}

}  // namespace boost

namespace tbmdem::app {

boost::program_options::typed_value<double>* number_flag(double* target) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", *target);  // a unit conversion's last-digit round-off is not shown
  return boost::program_options::value(target)->default_value(*target, text);
}

std::vector<double> number_list(const std::string& text, const std::string& flag) {
  std::vector<double> out;
  if (text.empty()) return out;
  const auto refuse = [&](const std::string& why) {
    throw InputError(flag + " = " + text + " is not allowed: " + why + ".");
  };
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    const std::string item = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    if (item.find_first_not_of(' ') == std::string::npos)
      refuse("it must be numbers separated by commas, with none left out");
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || item.find_first_not_of(' ', used) != std::string::npos)
      refuse("'" + item + "' is not a number (numbers separated by commas)");
    if (!std::isfinite(v)) refuse("every number must be finite");
    out.push_back(v);
    if (comma == std::string::npos) return out;
    begin = comma + 1;
  }
}

void set_positive_mm(const boost::program_options::variables_map& vm, const std::string& flag, double value_mm,
                     double& target_m) {
  if (!vm.count(flag)) return;
  require_positive("--" + flag, value_mm);
  target_m = models::units::from_mm(value_mm);
}

namespace {

/// The flags that name what a command writes: files, then "out" (a folder, or the file of
/// tbm calibrate, which checks it itself).
constexpr const char* kOutputFiles[] = {"curve", "cracks", "write-packing"};
constexpr const char* kOutputFolders[] = {"out"};

/// Before any work: an output named '' is refused, two outputs may not name one file, and
/// a file that is there must be a regular one (write_file_atomically would refuse it later,
/// after the work).
void check_output_flags(const boost::program_options::variables_map& vm) {
  std::map<std::filesystem::path, std::string> named;
  const auto take = [&](const char* flag, bool file) {
    if (!vm.count(flag)) return;
    const boost::any& held = vm[flag].value();
    if (held.type() != typeid(std::string)) return;
    const std::string path = boost::any_cast<std::string>(held);
    if (path.empty()) throw InputError(std::string("--") + flag + " = '' is not allowed: it must name where to write.");
    const std::filesystem::path key = std::filesystem::absolute(path).lexically_normal();
    if (const auto it = named.find(key); it != named.end())
      throw InputError(std::string("--") + flag + " and --" + it->second + " both name " + path +
                       ": each output needs a file of its own.");
    named[key] = flag;
    if (file) refuse_unless_writable(path);
  };
  for (const char* flag : kOutputFiles) take(flag, true);
  for (const char* flag : kOutputFolders) take(flag, false);
}

}  // namespace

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
  check_output_flags(vm);
  return true;
}

}  // namespace tbmdem::app

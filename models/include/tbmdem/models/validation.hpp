#pragma once
// Input validation shared by every layer: one sentence naming the field, the value
// and the allowed range, thrown as tbmdem::InputError before any work starts.

#include <stdexcept>
#include <string>
#include <string_view>

namespace tbmdem {

/// Input the library refuses. what() is one sentence: field, value, allowed range.
class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A simulation that cannot go on (a non-finite state, an unstable step, ...).
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Shortest decimal text that reads back to the same double ("2.7e-03" style avoided).
std::string format_number(double value);

/// value must be finite.
void require_finite(std::string_view field, double value);
/// value must be finite and > 0.
void require_positive(std::string_view field, double value);
/// value must be finite and >= 0.
void require_non_negative(std::string_view field, double value);
/// lo <= value <= hi (or strict at either end), finite.
void require_in_range(std::string_view field, double value, double lo, double hi, bool lo_inclusive = true,
                      bool hi_inclusive = true);

}  // namespace tbmdem

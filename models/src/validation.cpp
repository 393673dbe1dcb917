#include "tbmdem/models/validation.hpp"

#include <charconv>
#include <cmath>

namespace tbmdem {

std::string format_number(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "infinity" : "-infinity";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

namespace {
[[noreturn]] void refuse(std::string_view field, double value, std::string_view allowed) {
  throw InputError(std::string(field) + " = " + format_number(value) + " is not allowed: it must be " +
                   std::string(allowed) + ".");
}
}  // namespace

void require_finite(std::string_view field, double value) {
  if (!std::isfinite(value)) refuse(field, value, "a finite number");
}

void require_positive(std::string_view field, double value) {
  if (!std::isfinite(value) || !(value > 0.0)) refuse(field, value, "finite and greater than 0");
}

void require_non_negative(std::string_view field, double value) {
  if (!std::isfinite(value) || !(value >= 0.0)) refuse(field, value, "finite and at least 0");
}

void require_in_range(std::string_view field, double value, double lo, double hi, bool lo_inclusive,
                      bool hi_inclusive) {
  const bool above = lo_inclusive ? value >= lo : value > lo;
  const bool below = hi_inclusive ? value <= hi : value < hi;
  if (std::isfinite(value) && above && below) return;
  const std::string range = std::string("in ") + (lo_inclusive ? "[" : "(") + format_number(lo) + ", " +
                            format_number(hi) + (hi_inclusive ? "]" : ")");
  refuse(field, value, range);
}

}  // namespace tbmdem

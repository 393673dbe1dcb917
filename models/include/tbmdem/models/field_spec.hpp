#pragma once
// How a value type's fields appear in files, flags and messages. One table per
// type (rock_fields(), disc_cutter_fields(), machine_fields()) drives validation,
// TOML loading (missing and unknown keys) and command-line overrides, so a field's
// name, unit and allowed range are written down exactly once.

#include <span>
#include <string>
#include <string_view>

#include "tbmdem/models/validation.hpp"

namespace tbmdem::models {

/// A numeric field. The key carries the unit ("ucs_MPa", "diameter_mm"); the
/// member holds SI; the allowed range is stated in the key's unit.
template <class T>
struct QuantityField {
  std::string_view key;       ///< file key and message name, unit included
  std::string_view meaning;   ///< what it is, for messages: "uniaxial compressive strength"
  double T::*member;          ///< the SI member
  double (*to_si)(double);    ///< key unit -> SI (a units.hpp function)
  double (*from_si)(double);  ///< SI -> key unit
  double min;                 ///< allowed range, in the key's unit
  double max;
  bool min_inclusive = true;
  bool max_inclusive = true;
  bool optional = false;       ///< a file may leave it out; it then takes `default_value`
  double default_value = 0.0;  ///< in the key's unit

  /// The member's value in the key's unit.
  double in_key_unit(const T& object) const { return from_si(object.*member); }
  /// Stores a value given in the key's unit, after check().
  void assign(T& object, double value_in_key_unit, std::string_view label) const {
    check(label, value_in_key_unit);
    object.*member = to_si(value_in_key_unit);
  }
  /// Throws InputError "label (meaning) = value is not allowed: it must be in [min, max]."
  void check(std::string_view label, double value_in_key_unit) const {
    require_in_range(std::string(label) + " (" + std::string(meaning) + ")", value_in_key_unit, min, max, min_inclusive,
                     max_inclusive);
  }
};

/// A text field (name, source). Required text fields must be non-empty.
template <class T>
struct TextField {
  std::string_view key;
  std::string_view meaning;
  std::string T::*member;
  bool required;
};

/// Prefixes an InputError's sentence with its context ("granite.toml: ...").
[[noreturn]] inline void rethrow_with_context(std::string_view context, const InputError& error) {
  if (context.empty()) throw error;
  throw InputError(std::string(context) + ": " + error.what());
}

/// Checks every numeric field of `object` against its table; messages start with `context`.
template <class T>
void check_fields(const T& object, std::span<const QuantityField<T>> fields, std::string_view context) {
  try {
    for (const auto& field : fields) field.check(field.key, field.in_key_unit(object));
  } catch (const InputError& error) {
    rethrow_with_context(context, error);
  }
}

/// The field with this key, or nullptr.
template <class T>
const QuantityField<T>* find_field(std::span<const QuantityField<T>> fields, std::string_view key) {
  for (const auto& field : fields)
    if (field.key == key) return &field;
  return nullptr;
}

}  // namespace tbmdem::models

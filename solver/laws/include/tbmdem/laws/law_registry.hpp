#pragma once
// The contact laws by name. A law is one file pair under solver/laws (its bond, its
// kernel, its parameter table and its factory) and one line in law_registry.cpp; a
// program or a test suite may register more laws of its own (register_contact_law).
// Material loading, the calibration and `tbm calibrate` read a law's parameters,
// ranges and calibration unknowns from here, never from the law's name.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tbmdem/engine/contact_law.hpp"

namespace tbmdem::dem {

/// Law parameters by SI-suffixed key, e.g. {"youngs_modulus_Pa", 5e10}.
using LawParameters = std::map<std::string, double>;

/// How a calibration treats a parameter: the range a start value must lie in, and
/// whether the fit moves it (within the same range) or keeps it at the start.
struct CalibrationRange {
  double lower = 0.0, upper = 0.0;
  bool fitted = false;
};

/// One parameter of a law: the row of its table.
struct LawParameterSpec {
  std::string key;                  ///< e.g. "bond_radius_factor"
  std::string unit;                 ///< SI unit, "1" for a number
  std::string meaning;              ///< what it is, with its symbol
  std::string label;                ///< the field's name in a refusal, e.g. "bond.radius_factor (bond radius / r_min)"
  double lower = 0.0, upper = 0.0;  ///< allowed range [lower, upper] (upper may be +∞)
  bool positive = false;            ///< the range is (0, ∞) instead
  bool whole = false;               ///< a count: only whole numbers are allowed
  std::optional<double> default_value;          ///< absent (and no default_from): the parameter is required
  std::string default_from;                     ///< or: defaults to this other parameter's value
  std::optional<CalibrationRange> calibration;  ///< the calibration's range (bonded laws), if it takes it

  /// Throws InputError naming prefix + label when `value` is outside the range (or not whole).
  void check(const std::string& prefix, double value) const;
};

/// A contact law: its name, its parameter table and how to build it.
struct LawDescriptor {
  std::string name;     ///< e.g. "parallel-bond"
  std::string summary;  ///< one line
  bool bonds = true;    ///< whether its pairs carry bonds
  std::vector<LawParameterSpec> parameters;
  /// Builds the law from a complete table (every key of `parameters`, defaults filled in,
  /// no other key); the law validates its ranges on construction.
  std::function<ContactLawPtr(const LawParameters&)> make;

  /// The row of `key`, or nullptr.
  const LawParameterSpec* parameter(const std::string& key) const;
  /// The row of `key`; throws std::logic_error when the law has none (a law's own code asks).
  const LawParameterSpec& row(const std::string& key) const;
};

/// Every law: the built-in ones, then those registered, in that order.
std::vector<const LawDescriptor*> contact_laws();
/// The law called `name`; otherwise throws InputError 'law = "name" is not a contact law:
/// it must be a, b or c.' (callers prefix the file or flag it came from).
const LawDescriptor& contact_law(const std::string& name);
/// Adds a law; throws InputError when its name is taken or its table is inconsistent.
void register_contact_law(LawDescriptor law);
/// Registered names, in registry order.
std::vector<std::string> contact_law_names();
/// "a", "a or b", "a, b or c".
std::string joined_with_or(const std::vector<std::string>& names);
/// The laws whose table has `key`, joined_with_or.
std::string laws_with_parameter(const std::string& key);

/// Builds a registered law; throws InputError for an unknown name or a missing,
/// unknown or out-of-range parameter.
ContactLawPtr make_contact_law(const std::string& name, const LawParameters& parameters);

}  // namespace tbmdem::dem

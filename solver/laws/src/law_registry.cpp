#include "tbmdem/laws/law_registry.hpp"

#include <cmath>
#include <deque>
#include <mutex>
#include <stdexcept>

#include "tbmdem/laws/elastic_brittle_bond.hpp"
#include "tbmdem/laws/flat_joint.hpp"
#include "tbmdem/laws/frictional_contact.hpp"
#include "tbmdem/laws/mohr_coulomb_bond.hpp"
#include "tbmdem/laws/parallel_bond.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

namespace {

/// The built-in laws, one line each, in the order they are listed to users.
const std::vector<const LawDescriptor*>& built_in_laws() {
  static const std::vector<const LawDescriptor*> laws = {
      &elastic_brittle_law(),
      &mohr_coulomb_law(),
      &parallel_bond_law(),
      &flat_joint_law(),
      &frictional_law(),
  };
  return laws;
}

/// Laws registered at run time (a deque: their addresses never move).
struct Registered {
  std::mutex mutex;
  std::deque<LawDescriptor> laws;
};
Registered& registered() {
  static Registered r;
  return r;
}

}  // namespace

std::string joined_with_or(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return text;
}

void LawParameterSpec::check(const std::string& prefix, double value) const {
  if (positive)
    require_positive(prefix + label, value);
  else
    require_in_range(prefix + label, value, lower, upper);
  if (whole && value != std::floor(value))
    throw InputError(prefix + label + " = " + format_number(value) + " is not allowed: it must be a whole number.");
}

const LawParameterSpec* LawDescriptor::parameter(const std::string& key) const {
  for (const auto& p : parameters)
    if (p.key == key) return &p;
  return nullptr;
}

const LawParameterSpec& LawDescriptor::row(const std::string& key) const {
  if (const auto* p = parameter(key)) return *p;
  throw std::logic_error("contact law " + name + " has no parameter row " + key);
}

std::vector<const LawDescriptor*> contact_laws() {
  std::vector<const LawDescriptor*> laws = built_in_laws();
  Registered& r = registered();
  const std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& law : r.laws) laws.push_back(&law);
  return laws;
}

std::vector<std::string> contact_law_names() {
  std::vector<std::string> names;
  for (const auto* law : contact_laws()) names.push_back(law->name);
  return names;
}

const LawDescriptor& contact_law(const std::string& name) {
  for (const auto* law : contact_laws())
    if (law->name == name) return *law;
  throw InputError("law = \"" + name + "\" is not a contact law: it must be " + joined_with_or(contact_law_names()) +
                   ".");
}

std::string laws_with_parameter(const std::string& key) {
  std::vector<std::string> names;
  for (const auto* law : contact_laws())
    if (law->parameter(key)) names.push_back(law->name);
  return joined_with_or(names);
}

void register_contact_law(LawDescriptor law) {
  if (law.name.empty() || !law.make) throw InputError("a contact law needs a name and a factory to be registered.");
  for (const auto& n : contact_law_names())
    if (n == law.name) throw InputError("contact law " + law.name + " is registered already.");
  for (std::size_t i = 0; i < law.parameters.size(); ++i) {
    const auto& p = law.parameters[i];
    for (std::size_t j = 0; j < i; ++j)
      if (law.parameters[j].key == p.key)
        throw InputError("contact law " + law.name + " lists the parameter " + p.key + " twice.");
    if (!p.default_from.empty()) {
      bool earlier = false;
      for (std::size_t j = 0; j < i; ++j) earlier = earlier || law.parameters[j].key == p.default_from;
      if (!earlier)
        throw InputError("contact law " + law.name + ": " + p.key + " defaults to " + p.default_from +
                         ", which must be listed before it.");
    }
  }
  Registered& r = registered();
  const std::lock_guard<std::mutex> lock(r.mutex);
  r.laws.push_back(std::move(law));
}

ContactLawPtr make_contact_law(const std::string& name, const LawParameters& parameters) {
  const LawDescriptor& law = contact_law(name);
  LawParameters complete;
  for (const auto& p : law.parameters) {
    const auto given = parameters.find(p.key);
    if (given != parameters.end())
      complete[p.key] = given->second;
    else if (p.default_value)
      complete[p.key] = *p.default_value;
    else if (!p.default_from.empty())
      complete[p.key] = complete.at(p.default_from);
    else
      throw InputError("contact law " + name + " needs the parameter " + p.key + ", which is missing.");
  }
  for (const auto& [key, value] : parameters)
    if (!law.parameter(key))
      throw InputError("contact law " + name + " has no parameter " + key + " (value " + format_number(value) + ").");
  return law.make(complete);
}

}  // namespace tbmdem::dem

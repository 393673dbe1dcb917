#include "tbmdem/engine/run_identity.hpp"

#include <cstdio>
#include <stdexcept>

#include "tbmdem/models/fnv1a.hpp"

namespace tbmdem::dem {

void RunIdentity::append(std::string key, std::string value) {
  if (key.empty() || key.find_first_of("=\n") != std::string::npos || key.front() == ' ' || key.back() == ' ')
    throw std::logic_error("run identity: the key \"" + key + "\" cannot be written as a row");
  if (value.find('\n') != std::string::npos)
    throw std::logic_error("run identity: the value of " + key + " holds a line break");
  if (find(key)) throw std::logic_error("run identity: the key " + key + " is listed twice");
  rows_.emplace_back(std::move(key), std::move(value));
}

void RunIdentity::add(std::string key, double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  append(std::move(key), text);
}

void RunIdentity::add(std::string key, bool value) { append(std::move(key), value ? "true" : "false"); }
void RunIdentity::add(std::string key, long long value) { append(std::move(key), std::to_string(value)); }
void RunIdentity::add(std::string key, std::uint64_t value) { append(std::move(key), std::to_string(value)); }
void RunIdentity::add(std::string key, std::string_view value) { append(std::move(key), std::string(value)); }

void RunIdentity::add(const std::string& prefix, const RunIdentity& other) {
  for (const auto& [key, value] : other.rows_) append(prefix + key, value);
}

const std::string* RunIdentity::find(std::string_view key) const {
  for (const auto& row : rows_)
    if (row.first == key) return &row.second;
  return nullptr;
}

std::string RunIdentity::text() const {
  std::string out;
  for (const auto& [key, value] : rows_) out += key + " = " + value + "\n";
  return out;
}

RunIdentity RunIdentity::parse(std::string_view text) {
  RunIdentity identity;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    if (end == std::string_view::npos) throw std::invalid_argument("run identity: the last row has no line end");
    const std::string_view line = text.substr(0, end);
    const std::size_t eq = line.find(" = ");
    if (eq == std::string_view::npos || eq == 0)
      throw std::invalid_argument("run identity: \"" + std::string(line) + "\" is not a key = value row");
    try {
      identity.append(std::string(line.substr(0, eq)), std::string(line.substr(eq + 3)));
    } catch (const std::logic_error& e) {
      throw std::invalid_argument(e.what());
    }
    text.remove_prefix(end + 1);
  }
  return identity;
}

std::string RunIdentity::hash() const { return models::fnv1a_hex(text()); }

std::string RunIdentity::first_difference(const RunIdentity& other, std::string_view here,
                                          std::string_view there) const {
  for (const auto& [key, value] : rows_) {
    const std::string* theirs = other.find(key);
    if (!theirs) return key + " = " + value + " " + std::string(here) + ", absent " + std::string(there);
    if (*theirs != value)
      return key + " = " + value + " " + std::string(here) + ", " + *theirs + " " + std::string(there);
  }
  for (const auto& [key, value] : other.rows_)
    if (!find(key)) return key + " = " + value + " " + std::string(there) + ", absent " + std::string(here);
  if (rows_ != other.rows_) return "the same rows in another order";
  return {};
}

}  // namespace tbmdem::dem

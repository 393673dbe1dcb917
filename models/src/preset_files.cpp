#include "tbmdem/models/preset_files.hpp"

// toml++ is compiled into this one file (header-only mode), so the installed
// library carries no toml++ dependency and no other file sees its headers.
#define TOML_HEADER_ONLY 1
#define TOML_ENABLE_FORMATTERS 1  // a material's [provenance] table is kept as TOML text
#if __has_include(<toml++/toml.hpp>)
#include <toml++/toml.hpp>
#else
#include <toml++/toml.h>
#endif

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace tbmdem::models {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

/// Levenshtein distance, case-insensitive: suggests the key a typo meant.
std::size_t edit_distance(std::string_view a_in, std::string_view b_in) {
  const std::string a = lower(a_in), b = lower(b_in);
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string_view type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "text";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time:
      return "a date or time";
    default:
      return "a number";
  }
}

template <class T>
T parse_preset(std::string_view text, std::string_view source, std::string_view kind,
               std::span<const QuantityField<T>> fields, std::span<const TextField<T>> text_fields,
               std::span<const std::string_view> free_tables = {}) {
  const std::string where(source);
  toml::table table;
  try {
    table = toml::parse(text, where);
  } catch (const toml::parse_error& error) {
    const auto& at = error.source().begin;
    throw InputError(where + ": not valid TOML at line " + std::to_string(at.line) + ", column " +
                     std::to_string(at.column) + ": " + std::string(error.description()) + ".");
  }

  std::vector<std::string_view> keys;
  for (const auto& f : text_fields) keys.push_back(f.key);
  for (const auto& f : fields) keys.push_back(f.key);

  // Unknown keys first: a typo also makes the intended key look missing.
  for (const auto& [key, node] : table) {
    const std::string_view k = key.str();
    if (std::find(keys.begin(), keys.end(), k) != keys.end()) continue;
    if (node.is_table() && std::find(free_tables.begin(), free_tables.end(), k) != free_tables.end()) continue;
    std::string_view nearest;
    std::size_t best = k.size() / 3 + 2;
    for (const auto candidate : keys) {
      const std::size_t d = edit_distance(k, candidate);
      if (d < best) best = d, nearest = candidate;
    }
    std::string message = where + ": '" + std::string(k) + "' is not a key of a " + std::string(kind) + " file";
    if (!nearest.empty()) {
      message += " (did you mean '" + std::string(nearest) + "'?).";
    } else {
      message += "; its keys are";
      for (std::size_t i = 0; i < keys.size(); ++i) message += (i ? ", " : " ") + std::string(keys[i]);
      message += ".";
    }
    throw InputError(message);
  }

  T object{};
  for (const auto& f : text_fields) {
    const toml::node* node = table.get(f.key);
    if (!node) {
      if (!f.required) continue;
      throw InputError(where + ": the " + std::string(kind) + " file lacks the required key '" + std::string(f.key) +
                       "' (" + std::string(f.meaning) + ").");
    }
    if (!node->is_string())
      throw InputError(where + ": " + std::string(f.key) + " (" + std::string(f.meaning) + ") is " +
                       std::string(type_name(*node)) + ", which is not allowed: it must be text in quotes.");
    object.*f.member = node->as_string()->get();
    if (f.required && (object.*f.member).empty())
      throw InputError(where + ": " + std::string(f.key) + " (" + std::string(f.meaning) +
                       ") is empty, which is not allowed: it must be non-empty text.");
  }
  for (const auto& f : fields) {
    const toml::node* node = table.get(f.key);
    if (!node && f.optional) {
      f.assign(object, f.default_value, f.key);
      continue;
    }
    if (!node)
      throw InputError(where + ": the " + std::string(kind) + " file lacks the required key '" + std::string(f.key) +
                       "' (" + std::string(f.meaning) + ").");
    if (!node->is_number())
      throw InputError(where + ": " + std::string(f.key) + " (" + std::string(f.meaning) + ") is " +
                       std::string(type_name(*node)) + ", which is not allowed: it must be a number.");
    const double value = node->is_integer() ? double(node->as_integer()->get()) : node->as_floating_point()->get();
    try {
      f.assign(object, value, f.key);
    } catch (const InputError& error) {
      rethrow_with_context(where, error);
    }
  }
  object.validate(where);
  return object;
}

std::string read_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(file.string() + ": there is no such file (a TOML file was expected).");
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(file.string() + ": the file cannot be opened for reading (permissions?).");
  const std::string content = text.str();
  if (content.empty()) throw InputError(file.string() + ": the file is empty: a TOML file with its keys was expected.");
  return content;
}

}  // namespace

Rock parse_rock(std::string_view toml, std::string_view source_name) {
  return parse_preset<Rock>(toml, source_name, "rock", rock_fields(), rock_text_fields());
}
DiscCutter parse_disc_cutter(std::string_view toml, std::string_view source_name) {
  return parse_preset<DiscCutter>(toml, source_name, "disc cutter", disc_cutter_fields(), disc_cutter_text_fields());
}
Machine parse_machine(std::string_view toml, std::string_view source_name) {
  return parse_preset<Machine>(toml, source_name, "machine", machine_fields(), machine_text_fields());
}

DemMaterial parse_dem_material(std::string_view toml, std::string_view source_name) {
  static constexpr std::string_view kFreeTables[] = {"provenance"};
  DemMaterial material = parse_preset<DemMaterial>(toml, source_name, "material", dem_material_fields(),
                                                   dem_material_text_fields(), kFreeTables);
  const toml::table table = toml::parse(toml, std::string(source_name));  // valid: parsed above
  if (const toml::table* provenance = table["provenance"].as_table()) {
    std::ostringstream text;
    text << *provenance;
    material.provenance = text.str();
  }
  return material;
}

DemMaterial load_dem_material(const std::filesystem::path& file) {
  return parse_dem_material(read_file(file), file.string());
}

Rock load_rock(const std::filesystem::path& file) { return parse_rock(read_file(file), file.string()); }
DiscCutter load_disc_cutter(const std::filesystem::path& file) {
  return parse_disc_cutter(read_file(file), file.string());
}
Machine load_machine(const std::filesystem::path& file) { return parse_machine(read_file(file), file.string()); }

}  // namespace tbmdem::models

#include "tbmdem/calibration/material_file.hpp"

#include <sstream>

#include "tbmdem/models/validation.hpp"

namespace tbmdem::calibration {

namespace {
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}
}  // namespace

std::string format_material_file(const models::DemMaterial& m, const std::string& header_comment,
                                 const std::string& provenance_toml) {
  std::ostringstream out;
  std::istringstream comment(header_comment);
  for (std::string line; std::getline(comment, line);) out << "# " << line << "\n";
  out << "name = " << quoted(m.name) << "\n";
  if (!m.source.empty()) out << "source = " << quoted(m.source) << "\n";
  out << "law = " << quoted(m.law) << "\n";
  for (const auto& field : models::dem_material_fields()) {
    const double v = field.in_key_unit(m);
    if (field.optional && v == field.default_value) continue;  // e.g. tan φ_b of a law without it
    out << field.key << " = " << format_number(v) << "  # " << field.meaning << "\n";  // shortest exact text
  }
  if (!provenance_toml.empty()) out << "\n[provenance]\n" << provenance_toml;
  return out.str();
}

}  // namespace tbmdem::calibration

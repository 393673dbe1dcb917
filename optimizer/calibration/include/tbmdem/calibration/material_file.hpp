#pragma once
// A DemMaterial as material-file text (the format of data/materials/*.toml, read by
// models::parse_dem_material): name, source, law, every field under its unit key,
// then an optional [provenance] table given as TOML text.

#include <string>

#include "tbmdem/models/dem_material.hpp"

namespace tbmdem::calibration {

/// `header_comment` lines are written as "# ..." at the top; `provenance_toml` is
/// the body of the [provenance] table (key = value lines), empty for none.
std::string format_material_file(const models::DemMaterial& material, const std::string& header_comment,
                                 const std::string& provenance_toml);

}  // namespace tbmdem::calibration

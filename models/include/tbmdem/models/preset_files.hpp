#pragma once
// Rock, disc cutter and machine presets as TOML files (data/rocks, data/cutters,
// data/machines). A file is one flat table: a `name`, an optional `source`, and
// every numeric field of the type's table (rock_fields(), ...) under its key, the
// unit in the key (`ucs_MPa = 147.3`). Integers and floats are both numbers.
//
// Refused, with one sentence that starts with the file's name: text that is not
// TOML, a missing key, an unknown key (a typo is never ignored; the nearest key is
// suggested), a value of the wrong type, a value out of range, and a cross-field
// rule broken (BTS < UCS, tip fillet <= T/2).

#include <filesystem>
#include <string_view>

#include "tbmdem/models/dem_material.hpp"
#include "tbmdem/models/disc_cutter.hpp"
#include "tbmdem/models/machine.hpp"
#include "tbmdem/models/rock.hpp"

namespace tbmdem::models {

/// Reads and validates a file; InputError names the file. A material file may
/// also hold a [provenance] table, kept as text in DemMaterial::provenance.
DemMaterial load_dem_material(const std::filesystem::path& file);
DemMaterial parse_dem_material(std::string_view toml, std::string_view source_name);
Rock load_rock(const std::filesystem::path& file);
DiscCutter load_disc_cutter(const std::filesystem::path& file);
Machine load_machine(const std::filesystem::path& file);

/// The same from TOML text; `source_name` starts every message (e.g. a file name).
Rock parse_rock(std::string_view toml, std::string_view source_name);
DiscCutter parse_disc_cutter(std::string_view toml, std::string_view source_name);
Machine parse_machine(std::string_view toml, std::string_view source_name);

}  // namespace tbmdem::models

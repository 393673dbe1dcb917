#pragma once
// Finding the shipped presets (data/rocks, data/cutters, data/machines). A request
// is a path ("data/rocks/granite.toml", "/tmp/my_rock.toml") or a preset name
// ("granite"). Search order, first hit wins:
//   1. the path as given (relative to the working directory);
//   2. each data directory, in order: $TBMDEM_DATA_DIR; the source tree's data/
//      (compiled in); share/tbmdem beside the running program (../share/tbmdem
//      from its bin/); the install prefix's share/tbmdem (compiled in).
//   In each: <dir>/<request>, <dir>/<kind folder>/<request>, and the same with
//   ".toml" appended; a leading "data/" in the request is dropped there.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace tbmdem::models {

enum class PresetKind { Rock, DiscCutter, Machine, Material };

/// "rocks", "cutters", "machines", "materials": the folder under a data directory.
std::string_view preset_folder(PresetKind kind);

/// The data directories that exist, in search order.
std::vector<std::filesystem::path> data_directories();

/// The file a request names; InputError ("rock file 'x' was not found: looked
/// for ...") when none of the candidates exists.
std::filesystem::path resolve_preset_file(std::string_view request, PresetKind kind);

/// How a file is named in what the program writes (provenance, reports): a file in a
/// data directory (the deepest, when one lies in another) as "data/<folder>/<name>",
/// the request that finds it again wherever that directory is on a machine ($TBMDEM_DATA_DIR's
/// files included: they come first); any other file as its path, unchanged.
std::string data_relative_name(const std::filesystem::path& file);

}  // namespace tbmdem::models

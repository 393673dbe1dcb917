#pragma once
// What a report trusts of a study folder, checked before it writes anything: the
// inputs against the same field tables the input files use (rock, cutter, machine),
// every point's S and p against the disc, its forces and specific energy finite and
// within what a disc can carry, a sweep with points. A file of another shape (a key
// missing, a value of another type) is refused naming the file and the key.

#include <filesystem>
#include <nlohmann/json.hpp>

namespace tbmdem::app {

/// Throws InputError ("FILE: inputs.machine.diameter_m (...) = 1e+06 is not allowed: ...").
void check_study_file(const nlohmann::ordered_json& study, const std::filesystem::path& file);

}  // namespace tbmdem::app

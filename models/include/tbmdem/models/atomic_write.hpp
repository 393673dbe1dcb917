#pragma once
// Writes a whole file or nothing (DESIGN.md "Outputs"): the text goes to a
// temporary file beside the target, which is then renamed over it, so a killed run
// never leaves a half-written result.

#include <filesystem>
#include <string_view>

namespace tbmdem {

/// Throws InputError naming the path when it cannot be written.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace tbmdem

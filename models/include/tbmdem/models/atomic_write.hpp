#pragma once
// Writes a whole file or nothing (DESIGN.md "Outputs"): the text goes to a
// temporary file beside the target, which is then renamed over it, so a killed run
// never leaves a half-written result.

#include <filesystem>
#include <string_view>

namespace tbmdem {

/// Throws InputError unless `path` is absent or a regular file: what every output checks
/// before a command starts its work, and write_file_atomically before it writes.
void refuse_unless_replaceable(const std::filesystem::path& path);

/// Throws InputError unless write_file_atomically(path) can succeed as far as can be told
/// before any work: `path` absent or a regular file, and its folder (or the nearest one
/// of its parents that exists, the rest being made) a folder this process may write in.
void refuse_unless_writable(const std::filesystem::path& path);

/// Throws InputError naming the path when `path` is there but is not a regular file (a
/// folder, a device, a symbolic link: never replaced) or cannot be written; no temporary
/// file is left behind either way.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace tbmdem

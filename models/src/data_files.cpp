#include "tbmdem/models/data_files.hpp"

#include <cstdlib>
#include <string>
#include <system_error>

#include "tbmdem/models/validation.hpp"

#ifndef TBMDEM_SOURCE_DATA_DIR
#define TBMDEM_SOURCE_DATA_DIR ""
#endif
#ifndef TBMDEM_INSTALL_DATA_DIR
#define TBMDEM_INSTALL_DATA_DIR ""
#endif

namespace tbmdem::models {

namespace fs = std::filesystem;

namespace {

bool is_existing_directory(const fs::path& p) {
  std::error_code ec;
  return !p.empty() && fs::is_directory(p, ec);
}

bool is_existing_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

std::string_view kind_name(PresetKind kind) {
  switch (kind) {
    case PresetKind::Rock:
      return "rock";
    case PresetKind::DiscCutter:
      return "cutter";
    case PresetKind::Machine:
      return "machine";
    case PresetKind::Material:
      return "material";
  }
  return "preset";
}

}  // namespace

std::string_view preset_folder(PresetKind kind) {
  switch (kind) {
    case PresetKind::Rock:
      return "rocks";
    case PresetKind::DiscCutter:
      return "cutters";
    case PresetKind::Machine:
      return "machines";
    case PresetKind::Material:
      return "materials";
  }
  return "";
}

std::vector<fs::path> data_directories() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("TBMDEM_DATA_DIR"); env && *env) candidates.emplace_back(env);
  candidates.emplace_back(TBMDEM_SOURCE_DATA_DIR);
  std::error_code ec;
  const fs::path program = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(program.parent_path().parent_path() / "share" / "tbmdem");
  candidates.emplace_back(TBMDEM_INSTALL_DATA_DIR);

  std::vector<fs::path> directories;
  for (const auto& c : candidates) {
    if (!is_existing_directory(c)) continue;
    const fs::path canonical = fs::weakly_canonical(c, ec);
    bool seen = false;
    for (const auto& d : directories) seen = seen || d == canonical;
    if (!seen) directories.push_back(canonical);
  }
  return directories;
}

fs::path resolve_preset_file(std::string_view request, PresetKind kind) {
  if (request.empty())
    throw InputError(std::string(kind_name(kind)) + " file '' is not allowed: it must name a file or a preset.");
  std::vector<fs::path> tried;
  auto attempt = [&](const fs::path& p) {
    tried.push_back(p);
    return is_existing_file(p);
  };
  const fs::path given(request);
  if (attempt(given)) return given;
  std::error_code ec;
  if (fs::exists(given, ec) && !fs::is_regular_file(given, ec))
    throw InputError(std::string(kind_name(kind)) + " file '" + std::string(request) + "' is " +
                     (fs::is_directory(given, ec) ? "a folder" : "not a regular file (a device or a pipe)") +
                     ": it must name a TOML file or a preset.");

  fs::path relative = given;
  if (!given.is_absolute()) {
    // "data/rocks/granite.toml" means the same file inside any data directory.
    auto it = given.begin();
    if (it != given.end() && *it == "data") {
      relative.clear();
      for (++it; it != given.end(); ++it) relative /= *it;
    }
    const bool has_extension = given.extension() == ".toml";
    for (const auto& dir : data_directories()) {
      for (const fs::path& base : {dir / relative, dir / preset_folder(kind) / relative}) {
        if (attempt(base)) return base;
        if (!has_extension) {
          fs::path with_extension = base;
          with_extension += ".toml";
          if (attempt(with_extension)) return with_extension;
        }
      }
    }
  }
  std::string looked;
  for (std::size_t i = 0; i < tried.size(); ++i) looked += (i ? ", " : "") + tried[i].string();
  throw InputError(std::string(kind_name(kind)) + " file '" + std::string(request) + "' was not found: looked for " +
                   looked + ".");
}

std::string data_relative_name(const fs::path& file) {
  std::error_code ec;
  // The folder resolved, not the file: a file that is a link out of a data directory is
  // still named by where it was found.
  const fs::path folder = fs::weakly_canonical(fs::absolute(file).parent_path(), ec);
  if (ec) return file.string();
  const fs::path found = folder / file.filename();
  fs::path best;  // the deepest data directory holding the file (one may lie inside another)
  for (const auto& dir : data_directories()) {
    const fs::path relative = found.lexically_relative(dir);
    if (relative.empty() || *relative.begin() == "..") continue;
    if (best.empty() || relative.native().size() < best.native().size()) best = relative;
  }
  return best.empty() ? file.string() : (fs::path("data") / best).generic_string();
}

}  // namespace tbmdem::models

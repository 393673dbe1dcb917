#include "tbmdem/models/atomic_write.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "tbmdem/models/validation.hpp"

namespace tbmdem {

namespace {
constexpr std::size_t kLongestName = 255;  // NAME_MAX of Linux file systems, bytes per path component
}  // namespace

void refuse_unless_replaceable(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(path, ec);
  if (ec || status.type() == fs::file_type::not_found || status.type() == fs::file_type::regular) return;
  const char* what = status.type() == fs::file_type::directory ? "a folder"
                     : status.type() == fs::file_type::symlink ? "a symbolic link"
                     : status.type() == fs::file_type::character || status.type() == fs::file_type::block
                         ? "a device"
                         : "not a regular file";
  throw InputError("the file " + path.string() + " is " + what +
                   ": tbm writes only new files or replaces regular ones; name another file.");
}

void refuse_unless_writable(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  refuse_unless_replaceable(path);
  for (const auto& part : path)
    if (part.native().size() > kLongestName)
      throw InputError("the file " + path.string() + " cannot be written: the name " + part.string().substr(0, 40) +
                       "... is " + std::to_string(part.native().size()) + " characters long, above the " +
                       std::to_string(kLongestName) + " a file system allows.");
  std::error_code ec;
  fs::path folder = fs::absolute(path, ec).parent_path();
  while (!folder.empty() && !fs::exists(folder, ec) && folder != folder.parent_path()) folder = folder.parent_path();
  if (!fs::is_directory(folder, ec))
    throw InputError("the file " + path.string() + " cannot be written: " + folder.string() + " is not a folder.");
  if (::access(folder.c_str(), W_OK) != 0)
    throw InputError("the file " + path.string() + " cannot be written: the folder " + folder.string() +
                     " is not writable.");
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  namespace fs = std::filesystem;
  std::error_code ec;
  refuse_unless_replaceable(path);
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  // Unique per process, so two runs writing the same file do not mix their text.
  const fs::path temporary = path.string() + ".partial." + std::to_string(::getpid());
  {
    errno = 0;
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
      throw InputError("the file " + path.string() + " cannot be written (" +
                       (errno != 0 ? std::string(std::strerror(errno)) : std::string("unknown reason")) +
                       "): its folder must exist and be writable, and its name fit the file system.");
    out.write(content.data(), std::streamsize(content.size()));
    out.flush();
    if (!out) {
      out.close();
      fs::remove(temporary, ec);
      throw InputError("the file " + path.string() + " could not be written completely (disk full?).");
    }
  }
  refuse_unless_replaceable(path);  // nothing took its place meanwhile
  fs::rename(temporary, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw InputError("the file " + path.string() + " could not be moved into place: " + why + ".");
  }
}

}  // namespace tbmdem

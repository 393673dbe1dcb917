#include "tbmdem/models/atomic_write.hpp"

#include <unistd.h>

#include <fstream>
#include <string>
#include <system_error>

#include "tbmdem/models/validation.hpp"

namespace tbmdem {

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  // Unique per process, so two runs writing the same file do not mix their text.
  const fs::path temporary = path.string() + ".partial." + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
      throw InputError("the file " + path.string() + " cannot be written: its folder must exist and be writable.");
    out.write(content.data(), std::streamsize(content.size()));
    out.flush();
    if (!out) {
      fs::remove(temporary, ec);
      throw InputError("the file " + path.string() + " could not be written completely (disk full?).");
    }
  }
  fs::rename(temporary, path, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw InputError("the file " + path.string() + " could not be moved into place: " + ec.message() + ".");
  }
}

}  // namespace tbmdem

#include "config/input_file.h"

namespace hallway::config {

std::string input_file_problem(const std::filesystem::path& path, std::uintmax_t max_bytes, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  const std::string p = path.string();
  if (!fs::exists(status)) return p + ": does not exist";
  if (fs::is_directory(status)) return p + ": is a folder; expected " + what;
  if (!fs::is_regular_file(status)) return p + ": is not a regular file (a pipe or a device); expected " + what;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return p + ": cannot read its size (" + ec.message() + ")";
  if (size > max_bytes)
    return p + ": " + std::to_string(size) + " bytes; " + what + " may have at most " + std::to_string(max_bytes) +
           " (read whole into memory)";
  return "";
}

}  // namespace hallway::config

#include "config/input_file.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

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

std::string read_input_file(const std::filesystem::path& path, std::uintmax_t max_bytes, const std::string& what,
                            std::string& problem) {
  problem = input_file_problem(path, max_bytes, what);
  if (!problem.empty()) return {};
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) {
    problem = path.string() + ": cannot open file (" + std::strerror(errno) + ")";
    return {};
  }
  std::string text;
  std::error_code ec;
  const std::uintmax_t reported = std::filesystem::file_size(path, ec);
  if (!ec) text.reserve(std::size_t(std::min(reported, max_bytes)));  // no doubling copy on the way
  char buffer[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
    if (text.size() + n > max_bytes) {
      problem = path.string() + ": more than " + std::to_string(max_bytes) + " bytes; " + what + " may have at most " +
                std::to_string(max_bytes);
      return {};
    }
    text.append(buffer, n);
  }
  if (std::ferror(file.get())) {
    problem = path.string() + ": read error";
    return {};
  }
  return text;  // moved, not copied (a conditional expression here copied 250 MB)
}

}  // namespace hallway::config

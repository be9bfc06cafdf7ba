// The tests' temporary folders and file helpers, apart from test_support.h so that the tests of
// libraries without Eigen (the render tests) have them too; test_support.h includes this.
#pragma once

#include <stdlib.h>  // mkdtemp

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace hallway::test {

inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A fresh empty folder of its own, <system temp folder>/hallway_test_<tag>_XXXXXX made by mkdtemp
// (unique even when CTest runs test cases of one executable side by side), removed with all it
// holds when the object goes.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    const std::string pattern = (std::filesystem::temp_directory_path() / ("hallway_test_" + tag + "_XXXXXX")).string();
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    if (::mkdtemp(name.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = name.data();
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  // Writes text into the file name of the folder; returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    write_file(file(name), text);
    return file(name);
  }

 private:
  std::filesystem::path path_;
};

}  // namespace hallway::test

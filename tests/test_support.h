// Shared helpers of the tests: pose comparison with separate tolerances, temporary folders, files.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>

#include "localizer/pose2.h"

namespace hallway::test {

// True when a and b agree within tol_m in translation and tol_rad in (wrapped) rotation.
inline bool pose_near(const localizer::Pose2& a, const localizer::Pose2& b, double tol_m, double tol_rad) {
  return std::hypot(a.x - b.x, a.y - b.y) <= tol_m && std::abs(localizer::wrap_angle(a.theta - b.theta)) <= tol_rad;
}

// A fresh empty folder under the system temp folder, removed when the object goes.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("hallway_test_" + tag + "_" + std::to_string(rd()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline std::string source_path(const std::string& relative) { return std::string(HALLWAY_SOURCE_DIR) + "/" + relative; }

}  // namespace hallway::test

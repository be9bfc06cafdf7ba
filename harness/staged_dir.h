// Output folders appear whole or not at all: a run writes into a hidden staging folder beside the
// target and renames it into place on commit(); a run that fails midway leaves nothing behind.
#pragma once

#include <filesystem>

namespace hallway::harness {

class StagedDir {
 public:
  explicit StagedDir(std::filesystem::path target);
  ~StagedDir();
  StagedDir(const StagedDir&) = delete;
  StagedDir& operator=(const StagedDir&) = delete;

  const std::filesystem::path& path() const { return staging_; }
  // Replaces the target with the staged folder.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

// Writes text to a file; throws std::runtime_error naming the path when it cannot.
void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace hallway::harness

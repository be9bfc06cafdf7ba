// What every fuzz target shares: a private work folder for the files a parser reads, and the
// rule that separates a finding from a rejection.
//
// The targets feed the loaders' in-memory entry points what `hallway` reads from a file (the
// text, named by a path in the work folder), so no file is written per input and a campaign runs
// at the parsers' speed; files a loader opens itself (a world's image, the repository's worlds)
// stay on disk. A loader may reject its input only
// with hallway's own error types (config::ConfigError for YAML, harness::LogError for logs and
// dataset files), each naming the file: those are the exit-2 paths of the CLI. Any other
// exception (std::out_of_range, yaml-cpp's, OpenCV's) escapes the target and libFuzzer reports
// it as a crash, like an abort, a sanitizer report, a leak or a timeout.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "config/config_error.h"
#include "harness/formats/carmen_log.h"
#include "sim/simulation.h"
#include "sim/world_loader.h"

namespace hallway::fuzz {

// A new folder of its own per process under $TMPDIR (or /tmp; mkdtemp, so nothing that was there
// is touched), removed at exit.
class WorkDir {
 public:
  WorkDir() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = (std::filesystem::path(tmp && *tmp ? tmp : "/tmp") / "hallway_fuzz_XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      std::perror(("hallway fuzz: cannot create " + pattern).c_str());
      std::abort();
    }
    path_ = pattern;
  }
  ~WorkDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  WorkDir(const WorkDir&) = delete;
  WorkDir& operator=(const WorkDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The one work folder of this process.
inline const WorkDir& work_dir() {
  static const WorkDir dir;
  return dir;
}

inline void write_bytes(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  if (!out) throw std::runtime_error("fuzz: cannot write " + path.string());
}

// The folder of hallway's sources (worlds/ and scenarios/ are read from there).
inline std::filesystem::path source_dir() { return HALLWAY_SOURCE_DIR; }

// A rejection must name the file it is about, as the CLI's exit-2 message does; every file a
// target's loader reads lies in the work folder.
inline void check_names_a_file(const char* message) {
  if (std::string_view(message).find(work_dir().path().string()) != std::string_view::npos) return;
  std::fprintf(stderr, "fuzz: a rejection that names no input file: %s\n", message);
  std::abort();
}

// What the simulator does with a world file: load it and build its Box2D fixtures, so geometry
// Box2D would assert on must have been refused by the loader.
inline void build_world(const sim::WorldDef& def) {
  b2World world(b2Vec2(0.0f, 0.0f));
  sim::add_static_geometry(world, def.geometry);
}

// The world text at path (not written), loaded as load_world loads a file, and built.
inline void load_and_build_world(std::string_view text, const std::string& path) {
  build_world(sim::world_from_yaml(config::load_yaml_text(std::string(text), path), path));
}

// Runs one input through `load`; hallway's own rejections are the expected outcome of bad input.
template <class Load>
int run_one(Load&& load) {
  try {
    load();
  } catch (const config::ConfigError& e) {
    check_names_a_file(e.what());
  } catch (const harness::LogError& e) {
    check_names_a_file(e.what());
  }
  return 0;
}

}  // namespace hallway::fuzz

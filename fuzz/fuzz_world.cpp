// Fuzz target: a world YAML of primitives (walls with openings, boxes, cylinders, polygons),
// loaded as a scenario's `world:` is (sim::load_world) and built into Box2D fixtures as the
// simulator builds it, so geometry Box2D would assert on must be rejected by the loader.
#include <filesystem>
#include <string>

#include "fuzz/fuzz_support.h"

namespace fs = std::filesystem;
using namespace hallway;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fs::path world_file = [] {
    const fs::path dir = fuzz::work_dir().path() / "worlds";
    fs::create_directories(dir);
    return dir / "fuzz.yaml";
  }();
  fuzz::write_bytes(world_file, std::string_view(reinterpret_cast<const char*>(data), size));
  return fuzz::run_one([&] { fuzz::load_and_build_world(world_file.string()); });
}

// Fuzz target: a world YAML of primitives (walls with openings, boxes, cylinders, polygons),
// loaded as a scenario's `world:` is (sim::world_from_yaml, load_world's checks without the file)
// and built into Box2D fixtures as the simulator builds it, so geometry Box2D would assert on must
// be rejected by the loader.
#include <filesystem>
#include <string>

#include "fuzz/fuzz_support.h"

using namespace hallway;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string world = (fuzz::work_dir().path() / "fuzz_world.yaml").string();
  return fuzz::run_one(
      [&] { fuzz::load_and_build_world(std::string_view(reinterpret_cast<const char*>(data), size), world); });
}

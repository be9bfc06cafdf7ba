// Fuzz target: a world YAML of primitives (walls with openings, boxes, cylinders, polygons),
// loaded as a scenario's `world:` is (sim::load_world) and built into Box2D fixtures as the
// simulator builds it, so geometry Box2D would assert on must be rejected by the loader.
#include <box2d/box2d.h>

#include <filesystem>
#include <string>

#include "fuzz/fuzz_support.h"
#include "sim/simulation.h"
#include "sim/world_loader.h"

namespace fs = std::filesystem;
using namespace hallway;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fs::path world_file = [] {
    const fs::path dir = fuzz::work_dir().path() / "worlds";
    fs::create_directories(dir);
    return dir / "fuzz.yaml";
  }();
  fuzz::write_bytes(world_file, std::string_view(reinterpret_cast<const char*>(data), size));
  return fuzz::run_one([&] {
    const sim::WorldDef def = sim::load_world(world_file.string());
    b2World world(b2Vec2(0.0f, 0.0f));
    sim::add_static_geometry(world, def.geometry);
  });
}

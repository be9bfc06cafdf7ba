// Fuzz target: a ROS map_server world, its YAML and its image. The input is the YAML, a line
// "#image", then the image's bytes, written as map.pgm and as map.png beside where the YAML is
// named (so `image: map.pgm` or `image: map.png` reads them). Loaded by sim::world_from_yaml and
// built into Box2D fixtures as the simulator builds it.
#include <filesystem>
#include <string>
#include <string_view>

#include "fuzz/fuzz_support.h"

namespace fs = std::filesystem;
using namespace hallway;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fs::path dir = [] {
    const fs::path d = fuzz::work_dir().path() / "map";
    fs::create_directories(d);
    return d;
  }();
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  constexpr std::string_view kMarker = "\n#image\n";
  const std::size_t cut = input.find(kMarker);
  const std::string_view yaml = input.substr(0, cut);
  const std::string_view image =
      cut == std::string_view::npos ? std::string_view() : input.substr(cut + kMarker.size());
  // The image is a file (the loader reads it by name, as OpenCV decodes it); the YAML is not.
  fuzz::write_bytes(dir / "map.pgm", image);
  fuzz::write_bytes(dir / "map.png", image);
  return fuzz::run_one([&] { fuzz::load_and_build_world(yaml, (dir / "map.yaml").string()); });
}

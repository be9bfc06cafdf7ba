// Fuzz target: a scenario YAML, loaded as `hallway run` loads it (harness::scenario_from_yaml over
// config::load_yaml_text, the checks of load_scenario without the file), named as a file in the
// work folder beside the repository's worlds, so `world: ../worlds/NAME.yaml` resolves as in
// scenarios/. Each world file is read once (harness::WorldMemo): the world target fuzzes worlds,
// and reading the map_server worlds' images took more than half of this target's time.
#include <filesystem>
#include <string>

#include "fuzz/fuzz_support.h"
#include "harness/simulate/scenario.h"

namespace fs = std::filesystem;
using namespace hallway;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string scenario = [] {
    const fs::path dir = fuzz::work_dir().path() / "scenarios";
    fs::create_directories(dir);
    fs::create_directory_symlink(fuzz::source_dir() / "worlds", fuzz::work_dir().path() / "worlds");
    return (dir / "fuzz.yaml").string();
  }();
  static harness::WorldMemo worlds(64);
  const std::string text(reinterpret_cast<const char*>(data), size);
  return fuzz::run_one(
      [&] { harness::scenario_from_yaml(config::load_yaml_text(text, scenario), scenario, std::ref(worlds)); });
}

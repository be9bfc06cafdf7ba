// Fuzz target: a scenario YAML, loaded as `hallway run` loads it (harness::load_scenario), with
// the repository's worlds beside it so `world: ../worlds/NAME.yaml` resolves as in scenarios/.
#include <filesystem>
#include <string>

#include "fuzz/fuzz_support.h"
#include "harness/simulate/scenario.h"

namespace fs = std::filesystem;
using namespace hallway;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fs::path scenario = [] {
    const fs::path dir = fuzz::work_dir().path() / "scenarios";
    fs::create_directories(dir);
    fs::create_directory_symlink(fuzz::source_dir() / "worlds", fuzz::work_dir().path() / "worlds");
    return dir / "fuzz.yaml";
  }();
  fuzz::write_bytes(scenario, std::string_view(reinterpret_cast<const char*>(data), size));
  return fuzz::run_one([&] { harness::load_scenario(scenario.string()); });
}

// Fuzz target: a `.keyframes.txt` file, loaded with a small log (fuzz/fuzz_dataset.h) as `hallway replay`
// loads a dataset folder (harness::load_dataset): parsing, stamp matching and the checks on it.
#include <string_view>

#include "fuzz/fuzz_dataset.h"
#include "harness/formats/dataset.h"

using namespace hallway;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path& dir = fuzz::dataset_dir();
  fuzz::write_bytes(dir / "mini.keyframes.txt", std::string_view(reinterpret_cast<const char*>(data), size));
  return fuzz::run_one([&] { harness::load_dataset(dir.string()); });
}

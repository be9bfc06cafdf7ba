// Fuzz target: a `.relations` file, resolved against a small log (fuzz/fuzz_dataset.h) as `hallway
// replay` resolves a dataset folder's (harness::resolve_dataset): parsing, stamp matching and the
// checks on it, from memory.
#include <string>

#include "fuzz/fuzz_dataset.h"

using namespace hallway;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  return fuzz::run_one([&] {
    harness::Dataset d = fuzz::mini_dataset();
    harness::resolve_dataset(d, harness::parse_relations(text, d.relations_path),
                             harness::parse_keyframes(fuzz::kMiniKeyframes, d.keyframes_path));
  });
}

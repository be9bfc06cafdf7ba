// Fuzz target: a CARMEN log (`.clf`), read as `hallway replay` reads it (harness::parse_carmen_log, from memory):
// strictly (the first malformed line is an error) and, when that rejects it, leniently (malformed
// lines skipped), so both paths of the reader run on every input.
#include <filesystem>
#include <string>

#include "fuzz/fuzz_support.h"
#include "harness/formats/carmen_log.h"

namespace fs = std::filesystem;
using namespace hallway;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string log = (fuzz::work_dir().path() / "fuzz.clf").string();
  const std::string text(reinterpret_cast<const char*>(data), size);
  bool strict_ok = true;
  fuzz::run_one([&] {
    strict_ok = false;
    harness::parse_carmen_log(text, log);
    strict_ok = true;
  });
  if (strict_ok) return 0;
  harness::CarmenReaderConfig lenient;
  lenient.skip_bad_lines = true;
  return fuzz::run_one([&] { harness::parse_carmen_log(text, log, lenient); });
}

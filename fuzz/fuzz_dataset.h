// The dataset the relations and keyframes targets resolve (harness::resolve_dataset, load_dataset's
// checks after its files are read): a small log of its own and valid relations and keyframes for
// it; a target replaces one of the two reference texts with its input. The log has 6 FLASER scans of 12 beams, 0.2 s
// apart from t = 100.1 s, driving 0.1 m per scan along x.
#pragma once

#include <filesystem>
#include <string>

#include "fuzz/fuzz_support.h"
#include "harness/formats/dataset.h"

namespace hallway::fuzz {

inline std::string mini_log() {
  std::string out = "# hallway fuzz: a 6-scan log\n";
  for (int k = 0; k < 6; ++k) {
    const std::string x = std::to_string(0.1 * k);
    const std::string stamp = std::to_string(100.1 + 0.2 * k);
    out += "ODOM " + x + " 0 0 0.5 0 0 " + stamp + " fuzz " + stamp + "\n";
    out += "FLASER 12";
    for (int i = 0; i < 12; ++i) out += " " + std::to_string(2.0 + 0.25 * ((i + k) % 5));
    out += " " + x + " 0 0 " + x + " 0 0 " + stamp + " fuzz " + stamp + "\n";
  }
  return out;
}

inline constexpr const char* kMiniRelations =
    "100.100000 100.300000 0.1 0 0 0 0 0\n100.300000 100.900000 0.3 0 0 0 0 0\n";
inline constexpr const char* kMiniKeyframes = "100.100000 0 0 0 0 0 0 0\n100.500000 2 0.2 0 0 0.2 0 0\n";

// The mini dataset as load_dataset holds it before its reference files: names in the work folder
// (nothing is written there), the log parsed once; a copy per input.
inline harness::Dataset mini_dataset() {
  static const harness::Dataset base = [] {
    harness::Dataset d;
    const std::filesystem::path dir = work_dir().path() / "mini";
    d.name = "mini";
    d.folder = dir.string();
    d.log_path = (dir / "mini.clf").string();
    d.relations_path = (dir / "mini.relations").string();
    d.keyframes_path = (dir / "mini.keyframes.txt").string();
    d.log = harness::parse_carmen_log(mini_log(), d.log_path);
    return d;
  }();
  return base;
}

}  // namespace hallway::fuzz

// The dataset folder the relations and keyframes targets load (harness::load_dataset): a small
// log of its own, written once, and valid relations and keyframes for it; a target overwrites one
// of the two reference files with its input. The log has 6 FLASER scans of 12 beams, 0.2 s apart
// from t = 100.1 s, driving 0.1 m per scan along x.
#pragma once

#include <filesystem>
#include <string>

#include "fuzz/fuzz_support.h"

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

// Writes the folder once; returns it.
inline const std::filesystem::path& dataset_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d = work_dir().path() / "mini";
    std::filesystem::create_directories(d);
    write_bytes(d / "mini.clf", mini_log());
    write_bytes(d / "mini.relations", "100.100000 100.300000 0.1 0 0 0 0 0\n100.300000 100.900000 0.3 0 0 0 0 0\n");
    write_bytes(d / "mini.keyframes.txt", "100.100000 0 0 0 0 0 0 0\n100.500000 2 0.2 0 0 0.2 0 0\n");
    return d;
  }();
  return dir;
}

}  // namespace hallway::fuzz

// The row builders of the `localizer:` key table (localizer_keys.cpp, localizer_check_keys.cpp):
// a key's type, unit, range and doc; its name and default are filled in by localizer_block().
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "config/yaml_keys.h"

namespace hallway::harness::key_rows {

using K = config::KeySpec;

inline K num(const char* unit, double lo, double hi, const char* doc) {
  return K::number("", unit, 0.0).in(lo, hi).about(doc);
}
inline K pos(const char* unit, double lo, double hi, const char* doc) {
  return K::number("", unit, 0.0).above(lo, hi).about(doc);
}
inline K whole(double lo, double hi, const char* doc) { return K::integer("", 0.0).in(lo, hi).about(doc); }
inline K flag(const char* doc) { return K::flag("", false).about(doc); }
inline K pick(std::vector<std::string> names, const char* doc) {
  return K::choice("", "", std::move(names)).about(doc);
}

}  // namespace hallway::harness::key_rows

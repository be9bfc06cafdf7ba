// The key table of the YAML a user writes: one KeySpec per key a loader accepts, grouped in one
// KeyBlock per map (a world, a wall, a scenario's `lidar:`, `localizer.csm`, ...). It is the one
// source of truth for three readers:
//  - the loaders: a YamlMap given a block (yaml_reader.h) takes each key's range and choices from
//    its row, and a loader that asks for a key without a row is a programming error (logic_error),
//    so a loader cannot accept a key the table does not know;
//  - docs/yaml-reference.md and the JSON Schemas, printed from the table by tools/gen_docs.cpp;
//  - tests/config/test_yaml_keys.cpp, which loads every row at its default and its range edges, just
//    outside them, and compares each block's "allowed here:" list with the block's rows.
// Values are in the units of the YAML (degrees for *_deg keys); defaults are read from the C++
// structs' own default members (rad_to_deg of a radian field), never retyped, and the loaders fall
// back to the same members, so an empty block is the default-constructed struct.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace hallway::config {

enum class KeyType {
  kNumber,   // a real number
  kInteger,  // a whole number
  kBoolean,  // true or false
  kText,     // any text
  kChoice,   // one of `names`
  kNumbers,  // a list of exactly `count` numbers, e.g. [x, y] or [x, y, yaw_deg]
  kPoints,   // a list of [x, y] points
  kNames,    // a list of names, each one of `names`
  kMap,      // a map, its keys in `block`
  kMaps,     // a list of maps, their keys in `block`
};

struct KeyBlock;

struct KeySpec {
  std::string name;
  KeyType type = KeyType::kNumber;
  std::string unit;     // of the YAML value ("m", "deg", "m/s", "s"); empty for none
  std::string doc;      // one line: what it does (and why its range)
  std::string example;  // a legal YAML value, in flow style
  bool required = false;
  std::optional<double> default_number;  // kNumber, kInteger: in YAML units
  std::string default_text;              // kText, kChoice, kBoolean ("true"/"false"); empty: none
  bool has_range = false;                // kNumber, kInteger: [lo, hi], or (lo, hi] when lo_open
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;
  std::string note;                 // a further constraint the loader checks (another key, the world)
  bool narrowed = false;            // the loader narrows the range at load time, as `note` says
  std::vector<double> only;         // the only numbers allowed (within the range), when not empty
  std::vector<std::string> names;   // kChoice, kNames
  std::size_t count = 0;            // kNumbers
  const KeyBlock* block = nullptr;  // kMap, kMaps

  // Builders; the chained setters below complete the row.
  static KeySpec number(std::string name, std::string unit, double fallback);
  static KeySpec integer(std::string name, double fallback);
  static KeySpec flag(std::string name, bool fallback);
  static KeySpec text(std::string name, std::string fallback);
  static KeySpec choice(std::string name, std::string fallback, std::vector<std::string> names);
  static KeySpec numbers(std::string name, std::size_t count, std::string unit);
  static KeySpec points(std::string name, std::string unit);
  static KeySpec name_list(std::string name, std::vector<std::string> names);
  static KeySpec map(std::string name, const KeyBlock& block);
  static KeySpec maps(std::string name, const KeyBlock& block);

  KeySpec& in(double lo_, double hi_);     // [lo, hi]
  KeySpec& above(double lo_, double hi_);  // (lo, hi]
  KeySpec& must();                         // required (no default)
  KeySpec& about(std::string doc_);
  KeySpec& eg(std::string example_);
  KeySpec& also(std::string note_);    // see `note`
  KeySpec& within(std::string note_);  // see `narrowed`
  KeySpec& one_of(std::vector<double> only_);
  KeySpec& no_default();  // absent means "not set" (e.g. an optional bound)

  // "[0, 5]", "(0, 1]", "0.25 or 0.5", "adjacent, longest"; empty when nothing is checked.
  std::string allowed_text() const;
  std::string default_text_or_empty() const;  // the default as YAML would give it
};

struct KeyBlock {
  std::string id;     // "lidar", "faults.dust", "localizer.csm": where it sits ([] for list items)
  std::string title;  // one line for the reference
  std::vector<KeySpec> keys;

  const KeySpec* find(const std::string& name) const;  // nullptr when the block has no such key
  std::vector<std::string> names() const;              // sorted, as the "allowed here:" message lists them
};

// A number as the reference prints it: whole numbers without a point, others with 6 digits.
std::string number_text(double v);

}  // namespace hallway::config

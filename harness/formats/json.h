// JSON for the output files, through nlohmann-json: objects keep insertion order
// (nlohmann::ordered_json), and dump_json prints in hallway's one number format.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace hallway::harness {

using Json = nlohmann::ordered_json;

// The text of every JSON hallway writes for people and tools: two-space indent, a final newline,
// numbers with 9 significant digits (as printf's %.9g; integral values print as integers),
// non-finite numbers as null, invalid UTF-8 in strings replaced by U+FFFD instead of failing.
// Files that must round-trip exactly (sweep shards) use Json::dump, which keeps 17 digits.
std::string dump_json(const Json& j);

}  // namespace hallway::harness

#include "config/yaml_keys.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hallway::config {

std::string number_text(double v) {
  char buf[64];
  if (v == std::floor(v) && std::abs(v) < 1e15)
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else
    std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

KeySpec KeySpec::number(std::string name, std::string unit, double fallback) {
  KeySpec k;
  k.name = std::move(name);
  k.unit = std::move(unit);
  k.default_number = fallback;
  return k;
}

KeySpec KeySpec::integer(std::string name, double fallback) {
  KeySpec k = number(std::move(name), "", fallback);
  k.type = KeyType::kInteger;
  return k;
}

KeySpec KeySpec::flag(std::string name, bool fallback) {
  KeySpec k;
  k.name = std::move(name);
  k.type = KeyType::kBoolean;
  k.default_text = fallback ? "true" : "false";
  return k;
}

KeySpec KeySpec::text(std::string name, std::string fallback) {
  KeySpec k;
  k.name = std::move(name);
  k.type = KeyType::kText;
  k.default_text = std::move(fallback);
  return k;
}

KeySpec KeySpec::choice(std::string name, std::string fallback, std::vector<std::string> names) {
  KeySpec k = text(std::move(name), std::move(fallback));
  k.type = KeyType::kChoice;
  k.names = std::move(names);
  return k;
}

KeySpec KeySpec::numbers(std::string name, std::size_t count, std::string unit) {
  KeySpec k;
  k.name = std::move(name);
  k.type = KeyType::kNumbers;
  k.count = count;
  k.unit = std::move(unit);
  return k;
}

KeySpec KeySpec::points(std::string name, std::string unit) {
  KeySpec k = numbers(std::move(name), 2, std::move(unit));
  k.type = KeyType::kPoints;
  return k;
}

KeySpec KeySpec::name_list(std::string name, std::vector<std::string> names) {
  KeySpec k;
  k.name = std::move(name);
  k.type = KeyType::kNames;
  k.names = std::move(names);
  return k;
}

KeySpec KeySpec::map(std::string name, const KeyBlock& block) {
  KeySpec k;
  k.name = std::move(name);
  k.type = KeyType::kMap;
  k.block = &block;
  return k;
}

KeySpec KeySpec::maps(std::string name, const KeyBlock& block) {
  KeySpec k = map(std::move(name), block);
  k.type = KeyType::kMaps;
  return k;
}

KeySpec& KeySpec::in(double lo_, double hi_) {
  has_range = true;
  lo = lo_;
  hi = hi_;
  lo_open = false;
  return *this;
}

KeySpec& KeySpec::above(double lo_, double hi_) {
  in(lo_, hi_);
  lo_open = true;
  return *this;
}

KeySpec& KeySpec::must() {
  required = true;
  return no_default();
}

KeySpec& KeySpec::about(std::string doc_) {
  doc = std::move(doc_);
  return *this;
}

KeySpec& KeySpec::eg(std::string example_) {
  example = std::move(example_);
  return *this;
}

KeySpec& KeySpec::also(std::string note_) {
  note = std::move(note_);
  return *this;
}

KeySpec& KeySpec::within(std::string note_) {
  narrowed = true;
  return also(std::move(note_));
}

KeySpec& KeySpec::one_of(std::vector<double> only_) {
  only = std::move(only_);
  return *this;
}

KeySpec& KeySpec::no_default() {
  default_number.reset();
  default_text.clear();
  return *this;
}

std::string KeySpec::allowed_text() const {
  if (!only.empty()) {
    std::string s;
    for (std::size_t i = 0; i < only.size(); ++i)
      s += (i == 0 ? "" : i + 1 == only.size() ? " or " : ", ") + number_text(only[i]);
    return s;
  }
  if (has_range) return (lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) + "]";
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string KeySpec::default_text_or_empty() const {
  if (default_number) return number_text(*default_number);
  return default_text;
}

const KeySpec* KeyBlock::find(const std::string& name) const {
  for (const auto& k : keys)
    if (k.name == name) return &k;
  return nullptr;
}

std::vector<std::string> KeyBlock::names() const {
  std::vector<std::string> out;
  for (const auto& k : keys) out.push_back(k.name);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace hallway::config

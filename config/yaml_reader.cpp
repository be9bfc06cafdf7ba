#include "config/yaml_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "localizer/pose2.h"

namespace hallway::config {
namespace {

std::string range_text(double lo, double hi, bool lo_open) {
  std::ostringstream s;
  s << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
  return s.str();
}

std::string show(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

}  // namespace

YamlMap::YamlMap(YAML::Node node, std::string file, std::string where, const KeyBlock* keys)
    : node_(std::move(node)), file_(std::move(file)), where_(std::move(where)), keys_(keys) {
  if (!node_.IsMap()) {
    throw ConfigError(file_ + ":" + std::to_string(node_.Mark().line + 1) + ": " +
                      (where_.empty() ? "document" : "key '" + where_ + "'") + ": expected a map, got " + show(node_));
  }
}

int YamlMap::line() const { return node_.Mark().line + 1; }

std::string YamlMap::key_path(const std::string& key) const { return where_.empty() ? key : where_ + "." + key; }

void YamlMap::fail(const std::string& key, const std::string& what) const {
  const YAML::Node n = node_[key];
  fail_at(n ? n : node_, key, what);
}

void YamlMap::fail_at(const YAML::Node& at, const std::string& key, const std::string& what) const {
  const int line = at.Mark().line >= 0 ? at.Mark().line + 1 : this->line();
  throw ConfigError(file_ + ":" + std::to_string(line) + ": key '" + key_path(key) + "': " + what);
}

bool YamlMap::has(const std::string& key) const { return bool(node_[key]); }

YAML::Node YamlMap::node(const std::string& key) {
  mark(key);
  return node_[key];
}

bool YamlMap::present(const std::string& key) {
  mark(key);
  return has(key);
}

// A loader asking for a key its block has no row for is a bug of the loader or the table, not of
// the user's file: the table would then not list every accepted key.
const KeySpec& YamlMap::spec(const std::string& key) const {
  if (!keys_) throw std::logic_error("key table: no block for '" + key_path(key) + "'");
  const KeySpec* k = keys_->find(key);
  if (!k) throw std::logic_error("key table: block '" + keys_->id + "' has no row for key '" + key + "'");
  return *k;
}

void YamlMap::mark(const std::string& key) {
  if (keys_) spec(key);
  used_.insert(key);
}

const KeySpec& YamlMap::ranged(const std::string& key) const {
  const KeySpec& k = spec(key);
  if (!k.has_range) throw std::logic_error("key table: key '" + key_path(key) + "' has no range");
  return k;
}

const KeyBlock* YamlMap::child(const std::string& key) const { return keys_ ? spec(key).block : nullptr; }

double YamlMap::number(const std::string& key, double fallback) {
  if (!has(key)) {
    ranged(key);
    mark(key);
    return fallback;
  }
  return required_number(key);
}

double YamlMap::number(const std::string& key) {
  const KeySpec& k = ranged(key);
  if (!k.default_number) throw std::logic_error("key table: key '" + key_path(key) + "' has no default");
  return number(key, *k.default_number);
}

// The key's row gives the range and, when it lists them, the only values allowed within it.
double YamlMap::required_number(const std::string& key) {
  const KeySpec& k = ranged(key);
  const double v = required_number(key, k.lo, k.hi, k.lo_open);
  if (!k.only.empty() && std::find(k.only.begin(), k.only.end(), v) == k.only.end())
    fail_at(node(key), key, "expected " + k.allowed_text() + ", got " + node(key).Scalar());
  return v;
}

double YamlMap::degrees(const std::string& key, double fallback_rad) {
  if (!has(key)) {  // the fallback itself, not its round trip through degrees (1 ulp off for some)
    ranged(key);
    mark(key);
    return fallback_rad;
  }
  return localizer::deg_to_rad(required_number(key));
}

double YamlMap::degrees(const std::string& key) { return localizer::deg_to_rad(number(key)); }

int YamlMap::integer(const std::string& key, int fallback) {
  const KeySpec& k = ranged(key);
  return integer(key, fallback, int(k.lo), int(k.hi));
}

int YamlMap::integer(const std::string& key) {
  const KeySpec& k = ranged(key);
  if (!k.default_number) throw std::logic_error("key table: key '" + key_path(key) + "' has no default");
  return integer(key, int(*k.default_number));
}

std::string YamlMap::choice(const std::string& key, const std::string& fallback) {
  return choice(key, fallback, spec(key).names);
}

std::string YamlMap::choice(const std::string& key) { return choice(key, spec(key).default_text); }

double YamlMap::to_number(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail_at(n, key, "expected a number, got " + show(n));
  const std::string& text = n.Scalar();
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) fail_at(n, key, "expected a number, got " + show(n));
  return v;
}

double YamlMap::number(const std::string& key, double fallback, double lo, double hi, bool lo_open) {
  if (!has(key)) {
    mark(key);
    return fallback;
  }
  return required_number(key, lo, hi, lo_open);
}

double YamlMap::required_number(const std::string& key, double lo, double hi, bool lo_open) {
  const YAML::Node n = node(key);
  if (!n) fail(key, "missing; expected a number in " + range_text(lo, hi, lo_open));
  const double v = to_number(n, key);
  if (v < lo || v > hi || (lo_open && v == lo)) {
    std::ostringstream s;
    s << "expected a number in " << range_text(lo, hi, lo_open) << ", got " << n.Scalar();
    fail_at(n, key, s.str());
  }
  return v;
}

double YamlMap::degrees(const std::string& key, double fallback_rad, double lo_deg, double hi_deg, bool lo_open) {
  if (!has(key)) {  // the fallback itself, not its round trip through degrees (1 ulp off for some)
    mark(key);
    return fallback_rad;
  }
  return localizer::deg_to_rad(required_number(key, lo_deg, hi_deg, lo_open));
}

int YamlMap::integer(const std::string& key, int fallback, int lo, int hi) {
  if (!has(key)) {
    mark(key);
    return fallback;
  }
  const YAML::Node n = node(key);
  const double v = to_number(n, key);
  if (v != std::floor(v) || v < lo || v > hi) {
    fail_at(n, key,
            "expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + n.Scalar());
  }
  return int(v);
}

bool YamlMap::boolean(const std::string& key, bool fallback) {
  if (!has(key)) {
    mark(key);
    return fallback;
  }
  const YAML::Node n = node(key);
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == "true" || s == "True" || s == "yes") return true;
    if (s == "false" || s == "False" || s == "no") return false;
  }
  fail_at(n, key, "expected true or false, got " + show(n));
}

std::string YamlMap::string(const std::string& key, const std::string& fallback) {
  if (!has(key)) {
    mark(key);
    return fallback;
  }
  return required_string(key);
}

std::string YamlMap::required_string(const std::string& key) {
  const YAML::Node n = node(key);
  if (!n) fail(key, "missing; expected a text value");
  if (!n.IsScalar()) fail_at(n, key, "expected a text value, got " + show(n));
  return n.Scalar();
}

std::string YamlMap::choice(const std::string& key, const std::string& fallback,
                            const std::vector<std::string>& allowed) {
  const std::string v = string(key, fallback);
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "expected one of " + list + ", got '" + v + "'");
}

std::vector<double> read_numbers(const YamlMap& ctx, const YAML::Node& n, const std::string& key, std::size_t count) {
  if (!n.IsSequence() || n.size() != count) {
    ctx.fail_at(n, key, "expected a list of " + std::to_string(count) + " numbers, got " + show(n));
  }
  std::vector<double> out;
  for (const auto& item : n) {
    char* end = nullptr;
    const std::string text = item.IsScalar() ? item.Scalar() : "";
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v)) {
      ctx.fail_at(n, key, "expected a list of " + std::to_string(count) + " numbers, got " + show(item));
    }
    out.push_back(v);
  }
  return out;
}

std::vector<double> YamlMap::numbers(const std::string& key, std::size_t count) {
  const YAML::Node n = node(key);
  if (!n) fail(key, "missing; expected a list of " + std::to_string(count) + " numbers");
  std::vector<double> v = read_numbers(*this, n, key, count);
  if (keys_ && keys_->find(key)) check_each_in_range(n, key, v);
  return v;
}

// Each number of a list within its row's range (the schemas carry the same range per item).
void YamlMap::check_each_in_range(const YAML::Node& n, const std::string& key, const std::vector<double>& v) const {
  const KeySpec& k = spec(key);
  if (!k.has_range) return;
  for (const double x : v)
    if (x > k.hi || (k.lo_open ? !(x > k.lo) : !(x >= k.lo)))
      fail_at(n, key, "each number must be in " + k.allowed_text() + ", got " + number_text(x));
}

localizer::Pose2 YamlMap::pose(const std::string& key, double max_abs_m) {
  const auto v = numbers(key, 3);
  if (!(std::abs(v[0]) <= max_abs_m && std::abs(v[1]) <= max_abs_m && std::abs(v[2]) <= 360.0)) {
    std::ostringstream s;
    s << "expected [x, y, yaw_deg] with |x|, |y| <= " << max_abs_m << " m and |yaw_deg| <= 360, got [" << v[0] << ", "
      << v[1] << ", " << v[2] << "]";
    fail_at(node(key), key, s.str());
  }
  return {v[0], v[1], localizer::deg_to_rad(v[2])};
}

Eigen::Vector2d YamlMap::vec2(const std::string& key) {
  const auto v = numbers(key, 2);
  return {v[0], v[1]};
}

YamlMap YamlMap::map(const std::string& key) {
  const YAML::Node n = node(key);
  if (!n) fail(key, "missing; expected a map");
  return YamlMap(n, file_, key_path(key), child(key));
}

std::optional<YamlMap> YamlMap::optional_map(const std::string& key) {
  if (!has(key)) {
    mark(key);
    return std::nullopt;
  }
  return map(key);
}

std::vector<YamlMap> YamlMap::maps(const std::string& key) {
  std::vector<YamlMap> out;
  const YAML::Node n = node(key);
  if (!n) return out;
  if (!n.IsSequence()) fail_at(n, key, "expected a list of maps, got " + show(n));
  for (std::size_t i = 0; i < n.size(); ++i)
    out.emplace_back(n[i], file_, key_path(key) + "[" + std::to_string(i) + "]", child(key));
  return out;
}

void YamlMap::finish() const {
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) fail_at(kv.first, show(kv.first), "a key must be a plain name, not a list or a map");
    const std::string key = kv.first.as<std::string>();
    if (!used_.count(key)) {
      std::string allowed;
      for (const auto& u : used_) allowed += (allowed.empty() ? "" : ", ") + u;
      fail_at(kv.first, key, "unknown key; allowed here: " + allowed);
    }
  }
}

}  // namespace hallway::config

#include "config/option_values.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hallway::config {

std::string joined(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

long long parse_whole_number(const std::string& option, const std::string& text, long long lo, long long hi) {
  std::size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || v < lo || v > hi)
    throw UsageError("option " + option + ": expected a whole number in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got '" + text + "'");
  return v;
}

double parse_number(const std::string& option, const std::string& text, double lo, double hi) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || !std::isfinite(v) || !(v >= lo && v <= hi)) {
    std::ostringstream range;
    range << "[" << lo << ", " << hi << "]";
    throw UsageError("option " + option + ": expected a number in " + range.str() + ", got '" + text + "'");
  }
  return v;
}

std::vector<double> parse_numbers(const std::string& option, const std::string& text, double lo, double hi) {
  std::vector<double> out;
  for (const auto& part : split_list(text)) out.push_back(parse_number(option, part, lo, hi));
  if (out.empty()) throw UsageError("option " + option + ": expected a comma-separated list of numbers");
  return out;
}

std::vector<std::string> parse_names(const std::string& option, const std::string& text,
                                     const std::vector<std::string>& allowed) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string name; std::getline(s, name, ',');) {
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
      throw UsageError("option " + option + ": unknown name '" + name + "'; expected one of " + joined(allowed));
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  }
  if (out.empty()) throw UsageError("option " + option + ": expected a comma-separated list");
  return out;
}

std::vector<std::string> split_list(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, separator);)
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace hallway::config

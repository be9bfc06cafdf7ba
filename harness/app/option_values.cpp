#include "harness/app/option_values.h"

#include <algorithm>
#include <sstream>

#include "harness/run/parallel.h"
#include "localizer/variants.h"

namespace hallway::harness {

std::vector<std::string> parse_variants(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string name; std::getline(s, name, ',');) {
    if (!localizer::is_variant_name(name))
      throw config::UsageError("option --variants: unknown variant '" + name + "'; expected one of " +
                               config::joined(localizer::variant_names()));
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  }
  if (out.empty()) throw config::UsageError("option --variants: expected a comma-separated list of variants");
  return out;
}

int parse_jobs(const std::string& text) {
  return text.empty() ? default_jobs() : int(config::parse_whole_number("--jobs", text, 1, 256));
}

}  // namespace hallway::harness

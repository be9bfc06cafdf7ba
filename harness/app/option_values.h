// The command-line values that know hallway itself: --variants (localizer/variants.h) and --jobs
// (run/parallel.h); the generic readers and UsageError are config/option_values.h.
#pragma once

#include <string>
#include <vector>

#include "config/option_values.h"

namespace hallway::harness {

// --variants a,b,...: names of localizer/variants.h.
std::vector<std::string> parse_variants(const std::string& text);
// --jobs N in [1, 256]; empty text: the machine's cores (parallel.h default_jobs).
int parse_jobs(const std::string& text);

}  // namespace hallway::harness

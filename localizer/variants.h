// The named localizer variants of the design ("odometry", "csm", ...), built from one config.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "localizer/correlative_scan_matcher.h"
#include "localizer/likelihood_field.h"
#include "localizer/localizer.h"

namespace hallway::localizer {

struct LocalizerConfig {
  LikelihoodFieldConfig field;
  CsmConfig csm;
};

// Names accepted by make_localizer, in the order reports list them.
const std::vector<std::string>& variant_names();
bool is_variant_name(const std::string& name);

// The field must outlive the returned localizer. Throws std::invalid_argument on an unknown name.
std::unique_ptr<Localizer> make_localizer(const std::string& name, const LocalizerConfig& config,
                                          const LikelihoodField& field);

}  // namespace hallway::localizer

// --junit FILE.xml of `hallway run` and `hallway replay`: every expect bound and ratio as a JUnit
// test case, so the CI of a localizer project (GitLab, Jenkins, GitHub test reporters) shows
// which bound failed, by how much, without reading hallway's own files.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "harness/eval/bounds.h"

namespace hallway::harness {

// One scenario or dataset: the suite. Its cases are the checks (name: the bound, e.g.
// "csm rmse_translation_m <= 0.05"; a failure's message: measured value and limit; a bound on a
// variant that did not run: skipped), then one failed case per external localizer that failed.
struct JunitSuite {
  std::string name;
  std::vector<Check> checks;
  std::map<std::string, std::string> external_failures;  // variant -> why
  double time_s = 0.0;
};

// The XML document (UTF-8; text escaped; characters XML 1.0 forbids replaced by '?').
std::string junit_xml(const std::vector<JunitSuite>& suites);

}  // namespace hallway::harness

// Shared helpers of the tests: the pose matcher and how a pose prints, temporary folders and files
// (temp_dir.h), source paths.
#pragma once

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "localizer/pose2.h"
#include "temp_dir.h"

// How a pose prints in a failed assertion: x and y in m, theta in rad and deg.
namespace Catch {
template <>
struct StringMaker<hallway::localizer::Pose2> {
  static std::string convert(const hallway::localizer::Pose2& p) {
    char text[160];
    std::snprintf(text, sizeof text, "{x %.10g m, y %.10g m, theta %.10g rad (%.6g deg)}", p.x, p.y, p.theta,
                  hallway::localizer::rad_to_deg(p.theta));
    return text;
  }
};
}  // namespace Catch

namespace hallway::test {

// Built under AddressSanitizer (tools/build.sh --sanitize: clang; g++ defines __SANITIZE_ADDRESS__),
// where a test runs some 10x slower: a test with many random cases may run fewer of them there,
// since the Release build runs them all (tools/test.sh runs both).
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

// Matches a pose within tol_m of the expected one in translation (Euclidean) and within tol_rad in
// (wrapped) rotation: CHECK_THAT(estimate, test::pose_near(truth, 0.05, deg_to_rad(0.5))). Symmetric
// in the two poses. match() alone answers the same question where a test counts hits.
class PoseNear : public Catch::MatcherBase<localizer::Pose2> {
 public:
  PoseNear(const localizer::Pose2& expected, double tol_m, double tol_rad)
      : expected_(expected), tol_m_(tol_m), tol_rad_(tol_rad) {}

  bool match(const localizer::Pose2& p) const override {
    return std::hypot(p.x - expected_.x, p.y - expected_.y) <= tol_m_ &&
           std::abs(localizer::wrap_angle(p.theta - expected_.theta)) <= tol_rad_;
  }

  std::string describe() const override {
    // "<pose> near <expected> within ...", negated "<pose> not near <expected> within ...".
    char text[160];
    std::snprintf(text, sizeof text, " within %.6g m and %.6g rad (%.6g deg)", tol_m_, tol_rad_,
                  localizer::rad_to_deg(tol_rad_));
    return "near " + Catch::StringMaker<localizer::Pose2>::convert(expected_) + text;
  }

 private:
  localizer::Pose2 expected_;
  double tol_m_;
  double tol_rad_;
};

inline PoseNear pose_near(const localizer::Pose2& expected, double tol_m, double tol_rad) {
  return PoseNear(expected, tol_m, tol_rad);
}

inline std::string source_path(const std::string& relative) { return std::string(HALLWAY_SOURCE_DIR) + "/" + relative; }

// A file of the shared CARMEN logs: CMake's HALLWAY_DATASETS_DIR (default ../shared/datasets).
inline std::string dataset_path(const std::string& relative) {
  return std::string(HALLWAY_DATASETS_DIR) + "/" + relative;
}

// The names after "allowed here: " in an unknown-key message (config/yaml_reader.h), in order.
inline std::vector<std::string> allowed_here(const std::string& message) {
  const std::string marker = "allowed here: ";
  const std::size_t at = message.find(marker);
  if (at == std::string::npos) return {};
  std::vector<std::string> names;
  std::stringstream s(message.substr(at + marker.size()));
  for (std::string k; std::getline(s, k, ',');) names.push_back(k.substr(k.find_first_not_of(' ')));
  return names;
}

}  // namespace hallway::test

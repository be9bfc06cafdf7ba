#include "localizer/variants.h"

#include <algorithm>
#include <stdexcept>

namespace hallway::localizer {
namespace {

// Dead reckoning: the start pose composed with the odometry since the start.
class OdometryLocalizer final : public Localizer {
 public:
  const std::string& name() const override { return name_; }
  void reset(const Pose2& T_map_base, const Pose2& odom) override { predictor_.reset(T_map_base, odom); }
  Estimate update(const LaserScan&, const Pose2& odom) override { return {predictor_.predict(odom)}; }

 private:
  std::string name_ = "odometry";
  OdometryPredictor predictor_;
};

// The paper's baseline: CSM tracking (Algorithm 1) from the odometry prediction, with no regard
// to the environment.
class CsmLocalizer final : public Localizer {
 public:
  CsmLocalizer(const LikelihoodField& field, const CsmConfig& config) : matcher_(field, config) {}
  const std::string& name() const override { return name_; }
  void reset(const Pose2& T_map_base, const Pose2& odom) override { predictor_.reset(T_map_base, odom); }
  Estimate update(const LaserScan& scan, const Pose2& odom) override {
    const CsmResult r = matcher_.match(scan, predictor_.predict(odom));
    predictor_.commit(r.pose, odom);
    Estimate e;
    e.pose = r.pose;
    e.score = r.score;
    return e;
  }

 private:
  std::string name_ = "csm";
  CorrelativeScanMatcher matcher_;
  OdometryPredictor predictor_;
};

}  // namespace

const std::vector<std::string>& variant_names() {
  static const std::vector<std::string> names{"odometry", "csm"};
  return names;
}

bool is_variant_name(const std::string& name) {
  const auto& names = variant_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::unique_ptr<Localizer> make_localizer(const std::string& name, const LocalizerConfig& config,
                                          const LikelihoodField& field) {
  if (name == "odometry") return std::make_unique<OdometryLocalizer>();
  if (name == "csm") return std::make_unique<CsmLocalizer>(field, config.csm);
  throw std::invalid_argument("unknown localizer variant '" + name + "'");
}

}  // namespace hallway::localizer

#include "harness/eval/replay_metrics.h"

#include <functional>
#include <numeric>
#include <utility>

namespace hallway::harness {
namespace {

using localizer::Pose2;

bool in_replay(const RunRecord& run, std::size_t scan) {
  return scan >= run.first_scan && scan < run.first_scan + run.stamps_s.size();
}

// The track's poses at the held-out keyframes inside the replay, and those keyframes' poses.
// Without a start pose, only the keyframes from the variant's first fix on (metrics.h).
std::pair<std::vector<Pose2>, std::vector<Pose2>> at_keyframes(const RunRecord& run, const VariantTrack& track,
                                                               const std::vector<Keyframe>& keyframes) {
  std::pair<std::vector<Pose2>, std::vector<Pose2>> out;
  const std::size_t from = run.first_scan + first_scored_scan(run, track);
  for (const Keyframe& k : keyframes) {
    if (!in_replay(run, k.scan_index) || k.scan_index < from) continue;
    out.first.push_back(track.scans[k.scan_index - run.first_scan].estimate.pose);
    out.second.push_back(k.pose);
  }
  return out;
}

// The covariances the track reported at the keyframes at_keyframes takes, in its order.
std::vector<std::optional<Eigen::Matrix3d>> covariances_at_keyframes(const RunRecord& run, const VariantTrack& track,
                                                                     const std::vector<Keyframe>& keyframes) {
  std::vector<std::optional<Eigen::Matrix3d>> out;
  const std::size_t from = run.first_scan + first_scored_scan(run, track);
  for (const Keyframe& k : keyframes)
    if (in_replay(run, k.scan_index) && k.scan_index >= from)
      out.push_back(track.scans[k.scan_index - run.first_scan].estimate.covariance);
  return out;
}

void add_eq13(std::map<std::string, ReplayVariantMetrics>& out, const std::map<std::string, PoseErrors>& errors,
              const std::string& baseline) {
  const auto base = errors.find(baseline);
  if (base == errors.end()) return;
  for (auto& [name, m] : out) {
    const Eq13Percent p = eq13_percent(errors.at(name), base->second);
    m.eq13_translation_percent = p.translation;
    m.eq13_rotation_percent = p.rotation;
  }
}

}  // namespace

std::vector<Pose2> poses_by_scan_index(const RunRecord& run, const VariantTrack& track) {
  std::vector<Pose2> poses(run.first_scan + track.scans.size());
  for (std::size_t i = 0; i < track.scans.size(); ++i) poses[run.first_scan + i] = track.scans[i].estimate.pose;
  return poses;
}

std::vector<Relation> scored_relations(const RunRecord& run, const std::vector<Relation>& relations) {
  std::vector<Relation> scored;
  for (const Relation& r : relations)
    if (in_replay(run, r.from_scan) && in_replay(run, r.to_scan)) scored.push_back(r);
  return scored;
}

ReplayScore score_replay(const RunRecord& run, const std::vector<Keyframe>& held_out,
                         const std::vector<Relation>& relations, const std::string& baseline) {
  ReplayScore score;
  const std::vector<Relation> scored = scored_relations(run, relations);
  score.relations_scored = scored.size();
  score.relations_excluded = relations.size() - scored.size();
  const SeedMetrics per_scan = score_scans(run);  // time and matching rate; a log has no truth
  std::map<std::string, PoseErrors> errors;
  for (const VariantTrack& track : run.variants) {
    ReplayVariantMetrics m;
    const auto [estimate, reference] = at_keyframes(run, track, held_out);
    score.held_out = std::max(score.held_out, reference.size());
    m.keyframes_scored = reference.size();
    m.ape = absolute_pose_error(estimate, reference);
    m.covariance = covariance_consistency(estimate, covariances_at_keyframes(run, track, held_out), reference);
    errors[track.name] = pose_errors(estimate, reference);
    std::vector<Relation> mine;  // without a start pose: the relations from the first fix on
    const std::size_t from = run.first_scan + first_scored_scan(run, track);
    for (const Relation& r : scored)
      if (r.from_scan >= from && r.to_scan >= from) mine.push_back(r);
    m.relations = relation_metric(poses_by_scan_index(run, track), mine);
    m.relations.translation_errors_m.clear();
    m.relations.rotation_errors_deg.clear();
    const VariantMetrics& v = per_scan.variants.at(track.name);
    m.mean_ms_per_scan = v.mean_ms_per_scan;
    m.median_ms_per_scan = v.median_ms_per_scan;
    m.matching_rate = v.matching_rate;
    m.long_straight_rate = v.long_straight_rate;
    m.startup_wall_s = v.startup_wall_s;
    m.tracking = v.tracking;
    score.variants[track.name] = m;
  }
  add_eq13(score.variants, errors, baseline);
  for (auto& [name, others] : track_agreement(run)) score.variants.at(name).agreement = others;
  return score;
}

namespace {

using Getter = std::function<std::optional<double>(const ReplayVariantMetrics&)>;

const std::vector<std::pair<std::string, Getter>>& metric_table() {
  static const std::vector<std::pair<std::string, Getter>> table{
      {"ape_rmse_translation_m", [](const ReplayVariantMetrics& m) { return std::optional(m.ape.rmse_translation_m); }},
      {"ape_rmse_rotation_deg", [](const ReplayVariantMetrics& m) { return std::optional(m.ape.rmse_rotation_deg); }},
      {"relations_count", [](const ReplayVariantMetrics& m) { return std::optional(double(m.relations.count)); }},
      {"relations_translation_mean_m",
       [](const ReplayVariantMetrics& m) { return std::optional(m.relations.translation_mean_m); }},
      {"relations_translation_std_m",
       [](const ReplayVariantMetrics& m) { return std::optional(m.relations.translation_std_m); }},
      {"relations_rotation_mean_deg",
       [](const ReplayVariantMetrics& m) { return std::optional(m.relations.rotation_mean_deg); }},
      {"relations_rotation_std_deg",
       [](const ReplayVariantMetrics& m) { return std::optional(m.relations.rotation_std_deg); }},
      {"matching_rate", [](const ReplayVariantMetrics& m) { return std::optional(m.matching_rate); }},
      {"eq13_translation_percent", [](const ReplayVariantMetrics& m) { return m.eq13_translation_percent; }},
      {"eq13_rotation_percent", [](const ReplayVariantMetrics& m) { return m.eq13_rotation_percent; }},
      {"tracking_rejected_scans",
       [](const ReplayVariantMetrics& m) { return std::optional(m.tracking.rejected_scans); }},
      {"tracking_lost_episodes", [](const ReplayVariantMetrics& m) { return std::optional(m.tracking.lost_episodes); }},
      {"tracking_lost_scans", [](const ReplayVariantMetrics& m) { return std::optional(m.tracking.lost_scans); }},
      {"tracking_relocalizations",
       [](const ReplayVariantMetrics& m) { return std::optional(m.tracking.relocalizations); }},
      {"tracking_first_fix_s", [](const ReplayVariantMetrics& m) { return m.tracking.first_fix_s; }},
      {"tracking_odometry_suspect_scans",
       [](const ReplayVariantMetrics& m) { return std::optional(m.tracking.odometry_suspect_scans); }},
      {"tracking_odometry_suspect_episodes",
       [](const ReplayVariantMetrics& m) { return std::optional(m.tracking.odometry_suspect_episodes); }},
      {"ape_max_translation_m", [](const ReplayVariantMetrics& m) { return std::optional(m.ape.max_translation_m); }},
      {"agreement_rms_translation_m",
       [](const ReplayVariantMetrics& m) {
         std::optional<double> worst;
         for (const auto& [other, g] : m.agreement)
           if (g.scans) worst = std::max(worst.value_or(0.0), g.rms_translation_m);
         return worst;
       }},
  };
  return table;
}

}  // namespace

const std::vector<std::string>& replay_metric_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, get] : metric_table()) n.push_back(name);
    return n;
  }();
  return names;
}

bool replay_metric_needs_reference(const std::string& name) {
  return name.rfind("ape_", 0) == 0 || name.rfind("relations_", 0) == 0 || name.rfind("eq13_", 0) == 0;
}

bool replay_metric_absent_by_rule(const std::string& name) { return name.rfind("eq13_", 0) == 0; }

std::optional<double> replay_metric(const ReplayVariantMetrics& m, const std::string& name) {
  if (!m.referenced && replay_metric_needs_reference(name)) return std::nullopt;
  for (const auto& [key, get] : metric_table())
    if (key == name) return get(m);
  return std::nullopt;
}

}  // namespace hallway::harness

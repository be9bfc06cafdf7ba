#include "harness/replay/replay_report.h"

#include <cmath>
#include <cstdio>

#include "harness/eval/report_writer.h"

namespace hallway::harness {
namespace {

// The paper's figures for a dataset it reports (section IV.B, Tables 4 and 5). Its datasets are
// ACES-Building and MIT-Killian-Court; Intel is not among them.
struct PaperFigures {
  const char* name;
  double translation_decrease_percent;  // Table 4: csm_linefit against csm, eq 13 as a decrease
  double rotation_decrease_percent;
  double icp_ms, icp_matching_percent;  // Table 5, "average output time of single pose"
  double csm_ms, csm_matching_percent;
};

const PaperFigures* paper_figures(const std::string& dataset) {
  static const PaperFigures aces{"ACES-Building", 23.22, 24.14, 3.281, 77.31, 5.866, 95.53};
  return dataset == "aces" ? &aces : nullptr;
}

Json relations_json(const RelationMetric& m) {
  Json j = Json::object();
  j["count"] = m.count;
  j["translation_mean_m"] = m.translation_mean_m;
  j["translation_std_m"] = m.translation_std_m;
  j["translation_sq_mean_m2"] = m.translation_sq_mean_m2;
  j["translation_sq_std_m2"] = m.translation_sq_std_m2;
  j["rotation_mean_deg"] = m.rotation_mean_deg;
  j["rotation_std_deg"] = m.rotation_std_deg;
  j["rotation_sq_mean_deg2"] = m.rotation_sq_mean_deg2;
  j["rotation_sq_std_deg2"] = m.rotation_sq_std_deg2;
  return j;
}

Json agreement_json(const std::map<std::string, TrackAgreement>& agreement) {
  Json j = Json::object();
  for (const auto& [other, g] : agreement) {
    Json a = Json::object();
    a["scans"] = g.scans;
    a["rms_translation_m"] = g.scans ? Json(g.rms_translation_m) : Json();  // null: no scan to compare
    a["max_translation_m"] = g.scans ? Json(g.max_translation_m) : Json();
    a["rms_rotation_deg"] = g.scans ? Json(g.rms_rotation_deg) : Json();
    j[other] = a;
  }
  return j;
}

// Without a reference the APE and relation keys are left out, not written as zeros.
Json replay_variant_json(const ReplayVariantMetrics& m) {
  Json j = Json::object();
  if (m.referenced) {
    j["ape_rmse_translation_m"] = m.ape.rmse_translation_m;
    j["ape_rmse_rotation_deg"] = m.ape.rmse_rotation_deg;
    j["ape_count"] = m.ape.count;
    j["ape_max_translation_m"] = m.ape.max_translation_m;
    j["relations"] = relations_json(m.relations);
  }
  add_cost_json(j, m);
  j["agreement"] = agreement_json(m.agreement);
  return j;
}

Json log_json(const ReplayResult& r) {
  Json j = Json::object();
  j["path"] = r.log_path;
  j["scans"] = r.log_scans;
  j["no_return_m"] = r.no_return_m;
  j["skipped_lines"] = r.skipped_lines;
  j["backward_stamps"] = r.backward_stamps;
  j["repeated_stamps"] = r.repeated_stamps;
  Json skipped = Json::array();
  for (const auto& s : r.skipped_messages) skipped.push_back(s);
  j["skipped_messages"] = skipped;
  add_odometry_consistency_json(j, r.odometry);
  return j;
}

Json reference_json(const ReplayResult& r) {
  Json j = Json::object();
  j["source"] = r.referenced ? "keyframes" : "none";  // none: --map, nothing scored against a truth
  if (!r.referenced) j["map_path"] = r.map_path;
  j["keyframes"] = r.keyframes;
  j["map_keyframes"] = r.map_keyframes;
  j["held_out_keyframes"] = r.score.held_out;
  j["relations"] = r.relations;
  j["relations_scored"] = r.score.relations_scored;
  j["relations_excluded"] = r.score.relations_excluded;
  Json map = Json::object();
  map["resolution_m"] = r.map_resolution_m;
  map["width"] = r.map_width;
  map["height"] = r.map_height;
  j["map"] = map;
  return j;
}

}  // namespace

Json replay_metrics_json(const ReplayResult& r) {
  Json j = Json::object();
  j["dataset"] = r.dataset;
  j["source"] = r.source;
  j["log"] = log_json(r);
  j["first_scan"] = r.first_scan;
  j["localizer_start"] = r.unknown_start ? "unknown" : "known";  // a scenario's key of the same name
  j["scans"] = r.replayed_scans;
  j["seeds"] = Json::array();
  j["reference"] = reference_json(r);
  j["localizer_config"] = localizer_config_json(r.localizer);  // every key, as --set takes it
  j["faults"] = log_faults_json(r.faults);
  Json variants = Json::object();
  for (const auto& name : r.variants) variants[name] = replay_variant_json(r.score.variants.at(name));
  j["variants"] = variants;
  j["wall_s"] = r.wall_s;
  add_outcome_json(j, r.margin_note, r.checks, r.external_failures, r.passed);
  return j;
}

namespace {

// One line on the injected faults (log_faults.h), so a faulted report is not read as a clean one.
std::string faults_markdown(const LogFaults& f, bool keyframe_map = true) {
  std::string md = "Faults injected into the replayed scans (fault seed " + std::to_string(f.fault_seed) + "):";
  if (f.every > 1) md += " every " + std::to_string(f.every) + "th scan kept;";
  if (f.beam_dropout > 0.0) md += format_number(" beam dropout %.3g;", f.beam_dropout);
  if (std::isfinite(f.range_max_m)) md += format_number(" readings beyond %.3g m dropped;", f.range_max_m);
  if (f.odometry_bias != 0.0) md += format_number(" odometry increments scaled by %.4g;", 1.0 + f.odometry_bias);
  const localizer::Pose2& o = f.start_offset;
  if (o.x != 0.0 || o.y != 0.0 || o.theta != 0.0)
    md += format_number(" start offset (%.3g m, ", o.x) + format_number("%.3g m, ", o.y) +
          format_number("%.3g deg);", localizer::rad_to_deg(o.theta));
  if (f.odometry_reverse.on())
    md += format_number(" odometry translation reversed from t = %.6g s", f.odometry_reverse.t0_s) +
          format_number(" to %.6g s;", f.odometry_reverse.t1_s);
  if (f.odometry_freeze.on())
    md += format_number(" odometry frozen from t = %.6g s", f.odometry_freeze.t0_s) +
          format_number(" to %.6g s;", f.odometry_freeze.t1_s);
  const LogFaults::Jump& jump = f.odometry_jump;
  if (jump.on)
    md += format_number(" odometry jump at t = %.6g s by (", jump.t_s) + format_number("%.3g m, ", jump.step.x) +
          format_number("%.3g m, ", jump.step.y) + format_number("%.3g deg);", localizer::rad_to_deg(jump.step.theta));
  md.back() = '.';
  return md + (keyframe_map ? " The map is the clean log's.\n\n" : "\n\n");
}

std::string start_text(const ReplayResult& r) {
  const std::string where = r.referenced ? " (the first keyframe" : " (the bag's first scan";
  if (r.unknown_start)
    return where +
           "), the variants started without a pose (--unknown-start: each localizes globally and is scored from "
           "its first fix)";
  return where + (r.referenced ? ", at its corrected pose)" : ", at --start)");
}

// The map and what a replay without a reference scores.
std::string unreferenced_markdown(const ReplayResult& r) {
  std::string md = "Map: `" + r.map_path + "` (" + std::to_string(r.map_width) + " x " + std::to_string(r.map_height) +
                   " cells of " + format_number("%.3f m", r.map_resolution_m) +
                   "). **No reference**: APE, the relation metric and eq 13 are not scored. What needs no truth is: "
                   "time per pose, matching rate, tracking health and how far the variants' tracks are apart.\n\n";
  if (r.faults.any()) md += faults_markdown(r.faults, false);
  return md;
}

std::string intro_markdown(const ReplayResult& r) {
  std::string md = "Log `" + r.log_path + "`: " + std::to_string(r.log_scans) + " scans; replayed " +
                   std::to_string(r.replayed_scans) +
                   (r.source == "ros_bag" ? " scans in the bag's time order" : " scans in file order") + " from scan " +
                   std::to_string(r.first_scan) + start_text(r);
  md += r.skipped_lines ? "; " + std::to_string(r.skipped_lines) + " malformed lines skipped" : "";
  if (r.backward_stamps || r.repeated_stamps)
    md += "; " + std::to_string(r.backward_stamps) + " scans are stamped before the scan before them and " +
          std::to_string(r.repeated_stamps) + " the same (" +
          (r.source == "ros_bag" ? "the bag's order" : "file order") + " is kept)";
  md += ".\n\n";
  md += "Odometry: " + odometry_consistency_text(r.odometry) + " (times from the log's first scan).\n\n";
  if (!r.referenced) return md + unreferenced_markdown(r);
  md += "Map: log-odds occupancy at " + format_number("%.3f m", r.map_resolution_m) + " from the scans of the " +
        std::to_string(r.map_keyframes) + " even-numbered keyframes at their corrected poses. Scored at the " +
        std::to_string(r.score.held_out) + " odd-numbered keyframes (held out of the map) and on " +
        std::to_string(r.score.relations_scored) + " of " + std::to_string(r.relations) + " benchmark relations";
  const std::string outside = r.faults.every > 1
                                  ? " reach scans outside the replay: before the first keyframe, or dropped by --every"
                                  : " reach scans before the first keyframe";
  md += r.score.relations_excluded ? " (" + std::to_string(r.score.relations_excluded) + outside + ").\n\n" : ".\n\n";
  if (r.faults.any()) md += faults_markdown(r.faults);
  return md;
}

std::string relations_markdown(const ReplayResult& r) {
  std::string md = "## Relation metric (Kümmerle et al. 2009)\n\n";
  md +=
      "| variant | relations | translation mean ± std [m] | translation² mean [m²] | rotation mean ± std [deg] | "
      "rotation² mean [deg²] |\n|---|---:|---:|---:|---:|---:|\n";
  for (const auto& name : r.variants) {
    const RelationMetric& m = r.score.variants.at(name).relations;
    md += "| " + name + " | " + std::to_string(m.count) + " | " + format_number("%.4f", m.translation_mean_m) + " ± " +
          format_number("%.4f", m.translation_std_m) + " | " + format_number("%.5f", m.translation_sq_mean_m2) + " | " +
          format_number("%.3f", m.rotation_mean_deg) + " ± " + format_number("%.3f", m.rotation_std_deg) + " | " +
          format_number("%.3f", m.rotation_sq_mean_deg2) + " |\n";
  }
  return md + "\n";
}

std::string agreement_markdown(const ReplayResult& r) {
  std::string rows;
  for (const auto& name : r.variants)
    for (const auto& [other, g] : r.score.variants.at(name).agreement)
      if (name < other)
        rows +=
            "| " + name + " | " + other + " | " + std::to_string(g.scans) + " | " +
            (g.scans ? format_number("%.4f", g.rms_translation_m) + " | " + format_number("%.4f", g.max_translation_m) +
                           " | " + format_number("%.3f", g.rms_rotation_deg)
                     : std::string("- | - | -")) +
            " |\n";
  if (rows.empty()) return "";
  return "## Agreement between variants (no truth needed)\n\n| variant | other | scans compared | RMS distance "
         "[m] | largest distance [m] | RMS heading difference [deg] |\n|---|---|---:|---:|---:|---:|\n" +
         rows +
         "\nAt the scans where both hold a pose (neither lost; without a start pose, after both first fixes). "
         "Agreement does not show that either is right; disagreement shows that one is wrong.\n\n";
}

void add_paper_rows(const ReplayResult& r, ReportContent& c) {
  const PaperFigures* p = paper_figures(r.dataset);
  if (!p) return;
  c.accuracy_extra_rows = std::string("| paper, ") + p->name + ", csm_linefit vs csm | | | " +
                          format_number("%.2f %%", 100.0 - p->translation_decrease_percent) + " (" +
                          format_number("-%.2f %%", p->translation_decrease_percent) + ") | " +
                          format_number("%.2f %%", 100.0 - p->rotation_decrease_percent) + " (" +
                          format_number("-%.2f %%", p->rotation_decrease_percent) + ") | |\n";
  c.cost_extra_rows = std::string("| paper, ") + p->name + ", ICP-based | " + format_number("%.3f ms", p->icp_ms) +
                      " | | " + format_number("%.2f %%", p->icp_matching_percent) + " | |\n";
  c.cost_extra_rows += std::string("| paper, ") + p->name + ", CSM-based | " + format_number("%.3f ms", p->csm_ms) +
                       " | | " + format_number("%.2f %%", p->csm_matching_percent) + " | |\n";
}

}  // namespace

std::string replay_report_markdown(const ReplayResult& r) {
  ReportContent c;
  c.title = r.dataset + " (hallway replay)";
  c.intro = intro_markdown(r);
  if (r.referenced) c.accuracy_heading = "Accuracy at the held-out keyframes (eqs 11-13; the paper's Table 4)";
  c.translation_column = "APE translation RMSE [m] (eq 11)";
  c.rotation_column = "APE rotation RMSE [deg] (eq 12)";
  c.eq13_format = "%.2f %%";
  for (const auto& name : r.variants) {
    const ReplayVariantMetrics& m = r.score.variants.at(name);
    c.accuracy.push_back({name, m.ape.rmse_translation_m, m.ape.rmse_rotation_deg, m.eq13_translation_percent,
                          m.eq13_rotation_percent, m.long_straight_rate});
    c.cost.push_back({name, m.mean_ms_per_scan, m.median_ms_per_scan, m.matching_rate, m.startup_wall_s});
  }
  add_paper_rows(r, c);
  c.accuracy_note =
      "Eq 13: the sum of the variant's errors at the held-out keyframes over the sum of `csm`'s (100 % = no "
      "change). The paper's reference is its own loop-optimized trajectory at every output pose; ours the "
      "corrected keyframes.";
  c.source_sections = (r.referenced ? relations_markdown(r) : "") + agreement_markdown(r);
  c.cost_note =
      "Time per pose: wall time of the variant's update on one core (the paper's \"average output time of "
      "single pose\" is a mean). Matching rate: the share of scan endpoints within one cell of an occupied cell "
      "at the estimate, averaged over the replayed scans. Start-up: the variant's start before its first scan (an "
      "external's until it answers `ready`), counted apart from the time per pose.";
  c.margin_note = r.margin_note;
  c.checks = r.checks;
  c.passed = r.passed;
  c.external_failures = r.external_failures;
  c.figures = r.figures;
  return report_markdown(c);
}

}  // namespace hallway::harness

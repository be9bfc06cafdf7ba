#include "harness/simulate/scenario_report.h"

#include <algorithm>
#include <cstdio>

#include "harness/eval/report_writer.h"

namespace hallway::harness {

Json variant_json(const VariantMetrics& m) {
  Json j = Json::object();
  j["rmse_translation_m"] = m.rmse_translation_m;
  j["rmse_rotation_deg"] = m.rmse_rotation_deg;
  add_cost_json(j, m);
  if (m.kidnap) {
    const KidnapMetrics& k = *m.kidnap;
    auto opt = [](const std::optional<double>& v) { return v ? Json(*v) : Json(); };
    Json kj = Json::object();
    kj["events"] = k.events;
    kj["detected"] = k.detected;
    kj["recovered"] = k.recovered;
    kj["recovered_in_2s"] = k.recovered_in_2s;
    kj["median_detection_s"] = opt(k.median_detection_s());
    kj["median_recovery_s"] = opt(k.median_recovery_s());
    kj["longest_confident_wrong_s"] = k.longest_confident_wrong_s;
    kj["longest_wrong_fix_s"] = k.longest_wrong_fix_s;
    kj["ambiguous_events"] = k.ambiguous_events;
    kj["median_ambiguous_s"] = opt(k.median_ambiguous_s());
    kj["rmse_tracking_translation_m"] = opt(m.rmse_tracking_translation_m);
    kj["rmse_tracking_rotation_deg"] = opt(m.rmse_tracking_rotation_deg);
    j["kidnap"] = kj;
  }
  return j;
}

namespace {

Json simulation_json(const RunRecord& run) {
  Json sim = Json::object();
  sim["simulated_s"] = run.sim_time_s;
  sim["route_finished"] = run.route_finished;
  sim["ended_by"] = run.ended_by;
  sim["waypoints_reached"] = run.waypoints_reached;
  sim["waypoints"] = run.waypoint_count;
  sim["source_wall_s"] = run.source_wall_time_s;
  sim["wall_s"] = run.wall_time_s;
  return sim;
}

// The route over the seeds: completed when every seed's was; the fewest waypoints reached; how
// the first seed that did not complete it ended (route_done when all did).
Json route_json(const std::vector<RunRecord>& runs) {
  Json route = Json::object();
  bool completed = !runs.empty();
  std::size_t reached = runs.empty() ? 0 : runs.front().waypoints_reached;
  std::string ended_by = runs.empty() ? "" : runs.front().ended_by;
  for (const RunRecord& run : runs) {
    reached = std::min(reached, run.waypoints_reached);
    if (!run.route_finished && completed) ended_by = run.ended_by;
    completed = completed && run.route_finished;
  }
  route["completed"] = completed;
  route["waypoints_reached"] = reached;
  route["waypoints"] = runs.empty() ? 0 : runs.front().waypoint_count;
  route["ended_by"] = ended_by;
  return route;
}

// One line per seed whose route was not done, for the report's introduction.
std::string unfinished_routes(const ScenarioResult& r) {
  std::string out;
  for (const RunRecord& run : r.runs) {
    if (run.route_finished) continue;
    char line[200];
    std::snprintf(line, sizeof line,
                  "**Route not completed** (seed %llu): ended by %s at %.1f s, %zu of %zu waypoints.\n\n",
                  static_cast<unsigned long long>(run.seed), run.ended_by.c_str(), run.sim_time_s,
                  run.waypoints_reached, run.waypoint_count);
    out += line;
  }
  return out;
}

}  // namespace

Json metrics_json(const ScenarioResult& r, const Expectations& expect) {
  Json j = Json::object();
  j["scenario"] = r.name;
  j["source"] = "simulation";
  j["scans"] = r.seeds.empty() ? 0ul : r.seeds.front().scans;
  Json seeds = Json::array();
  for (const auto& s : r.seeds) seeds.push_back(Json(static_cast<unsigned long long>(s.seed)));
  j["seeds"] = seeds;
  Json variants = Json::object();
  for (const auto& name : r.variants)
    if (const auto it = r.mean.find(name); it != r.mean.end()) variants[name] = variant_json(it->second);
  j["variants"] = variants;
  Json per_seed = Json::object();
  for (std::size_t i = 0; i < r.seeds.size(); ++i) {
    Json s = Json::object();
    s["scans"] = r.seeds[i].scans;
    Json v = Json::object();
    for (const auto& name : r.variants) v[name] = variant_json(r.seeds[i].variants.at(name));
    s["variants"] = v;
    if (i < r.runs.size()) s["simulation"] = simulation_json(r.runs[i]);
    per_seed[std::to_string(r.seeds[i].seed)] = s;
  }
  j["per_seed"] = per_seed;
  j["route"] = route_json(r.runs);
  add_outcome_json(j, expect.margin_note, r.checks, r.external_failures, r.passed);
  return j;
}

std::string report_markdown(const ScenarioResult& r, const Expectations& expect) {
  ReportContent c;
  c.title = r.name;
  if (!r.description.empty()) c.intro += r.description + "\n\n";
  c.intro += "Seeds:";
  for (const auto& s : r.seeds) c.intro += " " + std::to_string(s.seed);
  c.intro += "; scans per run: " + std::to_string(r.seeds.empty() ? 0 : r.seeds.front().scans);
  c.intro += r.seeds.size() > 1 ? ". Figures below are means over the seeds.\n\n" : ".\n\n";
  c.intro += unfinished_routes(r);
  c.accuracy_heading = "Accuracy (eqs 11-13; the paper's Table 4)";
  c.translation_column = "RMSE translation [m] (eq 11)";
  c.rotation_column = "RMSE rotation [deg] (eq 12)";
  c.eq13_format = "%.1f %%";
  for (const auto& name : r.variants) {
    const auto it = r.mean.find(name);
    if (it == r.mean.end()) continue;
    const VariantMetrics& m = it->second;
    c.accuracy.push_back({name, m.rmse_translation_m, m.rmse_rotation_deg, m.eq13_translation_percent,
                          m.eq13_rotation_percent, m.long_straight_rate});
    c.cost.push_back({name, m.mean_ms_per_scan, m.median_ms_per_scan, m.matching_rate, m.startup_wall_s});
  }
  c.accuracy_note =
      "Eq 13 is the sum of the variant's per-pose errors over the sum of `csm`'s (100 % = no change; the "
      "paper's Table 4 reports a 27.29 % / 25.82 % decrease, i.e. 72.7 % / 74.2 %).";
  c.cost_note =
      "Time per pose is the wall time of the variant's update on one core; the matching rate is the share of "
      "scan endpoints within one cell of an occupied cell at the estimate. Start-up: the variant's start before its "
      "first scan (an external's until it answers `ready`), counted apart from the time per pose.";
  c.margin_note = expect.margin_note;
  c.checks = r.checks;
  c.passed = r.passed;
  c.external_failures = r.external_failures;
  c.figures = r.figures;
  return report_markdown(c);
}

}  // namespace hallway::harness

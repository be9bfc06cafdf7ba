#include "harness/eval/bounds.h"

#include <cmath>
#include <cstdio>
#include <utility>

namespace hallway::harness {

Check check_bound(std::string what, std::optional<double> value, double bound, bool at_most) {
  Check c;
  c.what = std::move(what);
  c.bound = bound;
  c.ran = value.has_value();
  c.value = value.value_or(0.0);
  c.passed = !c.ran || (at_most ? c.value <= bound : c.value >= bound);
  return c;
}

std::string check_name(const Check& c) {
  const bool has_op = c.what.size() > 2 && (c.what.compare(c.what.size() - 2, 2, "<=") == 0 ||
                                            c.what.compare(c.what.size() - 2, 2, ">=") == 0);
  char bound[32];
  std::snprintf(bound, sizeof bound, "%.6g", c.bound);
  return c.what + (has_op ? " " : " <= ") + bound;
}

void fail_unmeasured(std::vector<Check>& checks) {
  for (Check& c : checks)
    if (c.ran) {
      c.measured = false;
      c.passed = false;
    }
}

bool outcome_passed(const std::vector<Check>& checks, const std::map<std::string, std::string>& external_failures) {
  for (const Check& c : checks)
    if (!c.passed) return false;
  return external_failures.empty();
}

namespace {

// A figure of a variant that ran (nullopt: it did not run).
template <typename Get>
std::optional<double> figure(const std::map<std::string, VariantMetrics>& metrics, const std::string& variant,
                             Get get) {
  const auto it = metrics.find(variant);
  return it == metrics.end() ? std::nullopt : std::optional<double>(get(it->second));
}

// The kidnap figures of a variant (those of no event when the run had no kidnaps).
const KidnapMetrics& kidnap_of(const VariantMetrics& m) {
  static const KidnapMetrics none;
  return m.kidnap ? *m.kidnap : none;
}

void check_variant(const VariantBound& b, const std::map<std::string, VariantMetrics>& metrics,
                   std::vector<Check>& checks) {
  auto add = [&](const std::optional<double>& bound, const char* name, auto get) {
    if (bound) checks.push_back(check_bound(b.variant + " " + name, figure(metrics, b.variant, get), *bound));
  };
  add(b.max_rmse_translation_m, "rmse_translation_m", [](const VariantMetrics& m) { return m.rmse_translation_m; });
  add(b.max_rmse_rotation_deg, "rmse_rotation_deg", [](const VariantMetrics& m) { return m.rmse_rotation_deg; });
  const std::size_t before_kidnap = checks.size();
  add(b.max_kidnap_unrecovered, "kidnap_unrecovered", [](const VariantMetrics& m) {
    const KidnapMetrics& k = kidnap_of(m);
    return k.events > 0.0 ? 1.0 - k.recovered_in_2s / k.events : 0.0;
  });
  add(b.max_kidnap_median_recovery_s, "kidnap_median_recovery_s",
      [](const VariantMetrics& m) { return kidnap_of(m).median_recovery_s().value_or(INFINITY); });
  add(b.max_confident_wrong_s, "confident_wrong_s",
      [](const VariantMetrics& m) { return kidnap_of(m).longest_confident_wrong_s; });
  add(b.max_wrong_fix_s, "wrong_fix_s", [](const VariantMetrics& m) { return kidnap_of(m).longest_wrong_fix_s; });
  // A kidnap bound over no kidnap (none scheduled, or the run ended before them) holds on nothing.
  const auto it = metrics.find(b.variant);
  if (it != metrics.end() && kidnap_of(it->second).events == 0.0)
    for (std::size_t i = before_kidnap; i < checks.size(); ++i) checks[i].measured = checks[i].passed = false;
  add(b.max_ended_lost, "ended_lost", [](const VariantMetrics& m) { return m.tracking.ended_lost; });
}

// x / y, with 0 / 0 = 0 and x / 0 = inf for x > 0.
double ratio(double x, double y) { return y > 0.0 ? x / y : (x > 0.0 ? INFINITY : 0.0); }

void check_ratio(const RatioBound& r, const std::map<std::string, VariantMetrics>& metrics,
                 std::vector<Check>& checks) {
  const auto a = metrics.find(r.variant), b = metrics.find(r.over);
  const bool ran = a != metrics.end() && b != metrics.end();
  const std::string what = r.variant + "/" + r.over;
  if (r.max_translation)
    checks.push_back(check_bound(
        what + " rmse_translation ratio",
        ran ? std::optional(ratio(a->second.rmse_translation_m, b->second.rmse_translation_m)) : std::nullopt,
        *r.max_translation));
  if (r.max_rotation)
    checks.push_back(
        check_bound(what + " rmse_rotation ratio",
                    ran ? std::optional(ratio(a->second.rmse_rotation_deg, b->second.rmse_rotation_deg)) : std::nullopt,
                    *r.max_rotation));
}

}  // namespace

std::vector<Check> check_expectations(const Expectations& expect,
                                      const std::map<std::string, VariantMetrics>& mean_metrics) {
  std::vector<Check> checks;
  for (const VariantBound& b : expect.variants) check_variant(b, mean_metrics, checks);
  for (const RatioBound& r : expect.ratios) check_ratio(r, mean_metrics, checks);
  return checks;
}

std::vector<Check> check_replay(const ReplayExpectations& expect,
                                const std::map<std::string, ReplayVariantMetrics>& metrics) {
  std::vector<Check> checks;
  for (const ReplayBound& b : expect.bounds) {
    const auto it = metrics.find(b.variant);
    const std::optional<double> value = it == metrics.end() ? std::nullopt : replay_metric(it->second, b.metric);
    Check c = check_bound(b.variant + " " + b.metric + (b.at_most ? " <=" : " >="), value, b.bound, b.at_most);
    // No held-out keyframe scored: nothing measured, except, without a reference, what needs none.
    const bool unmeasured = it != metrics.end() && it->second.keyframes_scored == 0 &&
                            (it->second.referenced || replay_metric_needs_reference(b.metric));
    // A figure the variant ran without (never a fix, no other variant to agree with) is not
    // measured; one absent by rule (eq 13's) skips as an unrun variant's bound does.
    const bool missing = it != metrics.end() && !value && !replay_metric_absent_by_rule(b.metric);
    // Without a reference, a figure of the reference is missing, not skipped: the variant ran.
    if ((unmeasured && (c.ran || !it->second.referenced)) || missing) {
      c.ran = true;
      c.measured = false;
      c.passed = false;
    }
    checks.push_back(c);
  }
  return checks;
}

}  // namespace hallway::harness

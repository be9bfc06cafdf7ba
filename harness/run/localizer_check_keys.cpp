// The bindings of the `localizer.odometry_check` block (OdometryCheckConfig, tracking.h), apart
// from localizer_keys.cpp for the house's 400-line limit.
#include <utility>
#include <vector>

#include "harness/run/localizer_key_rows.h"
#include "harness/run/localizer_settings.h"

namespace hallway::harness {
namespace {

using CheckConfig = localizer::OdometryCheckConfig;
using key_rows::flag;
using key_rows::num;
using key_rows::pos;
using key_rows::whole;

// A key of the odometry_check section.
template <typename T>
LocalizerKey check_key(const char* name, const char* example, config::KeySpec spec, T CheckConfig::*member) {
  return key_rows::bind(name, example, std::move(spec), &localizer::LocalizerConfig::odometry_check, member);
}

// Check 1, the reach of an increment.
std::vector<LocalizerKey> reach_rows() {
  return {
      check_key("odometry_check.enabled", "false",
                flag("check each odometry increment against its reach and the scan; suspect odometry widens the prior"),
                &CheckConfig::enabled),
      check_key("odometry_check.max_speed_mps", "1",
                pos("m/s", 0.0, 100.0, "an increment faster than this (beyond reach_floor_m) is out of reach"),
                &CheckConfig::max_speed_mps),
      check_key("odometry_check.max_turn_rate_deg_s", "180",
                pos("deg/s", 0.0, 36000.0, "... or turning faster than this (beyond reach_floor_deg)"),
                &CheckConfig::max_turn_rate_rad_s),
      check_key("odometry_check.reach_floor_m", "0.1",
                num("m", 0.0, 100.0, "the reach allowed on top of max speed × Δt"), &CheckConfig::reach_floor_m),
      check_key("odometry_check.reach_floor_deg", "10",
                num("deg", 0.0, 360.0, "the turn allowed on top of max turn rate × Δt"), &CheckConfig::reach_floor_rad),
  };
}

// Checks 2 and 3 (agreement and fit), the suspect state and its prior.
std::vector<LocalizerKey> suspect_rows() {
  return {
      check_key("odometry_check.mahalanobis", "4",
                pos("", 0.0, 1e6, "a good match farther than this from the nominal prediction (√χ², 3 dof) disagrees"),
                &CheckConfig::mahalanobis),
      check_key("odometry_check.screen_mahalanobis", "2",
                num("", 0.0, 1e6,
                    "a MAP match between this and mahalanobis is judged again by a match of the likelihood alone"),
                &CheckConfig::screen_mahalanobis),
      check_key("odometry_check.window_scans", "8",
                whole(1, 31, "suspect when suspect_after of the last this many checked scans disagree"),
                &CheckConfig::window_scans),
      check_key("odometry_check.suspect_after", "4",
                whole(1, 31, "disagreeing scans among the last window_scans that make the odometry suspect"),
                &CheckConfig::suspect_after),
      check_key("odometry_check.clear_after", "20",
                whole(1, 1000000, "consecutive agreeing scans that end the suspicion"), &CheckConfig::clear_after),
      check_key("odometry_check.clear_rate_margin", "0.1",
                num("", 0.0, 1.0,
                    "while suspect, a scan whose matching rate at the prediction is this near the match's agrees"),
                &CheckConfig::clear_rate_margin),
      check_key("odometry_check.fit_sigmas", "3",
                num("", 0.0, 100.0,
                    "a match fitting this many binomial σ below the norm is checked by a match of the likelihood "
                    "alone, which fitting as usual and this much better says the odometry is wrong (0: off)"),
                &CheckConfig::fit_sigmas),
      check_key("odometry_check.fit_norm_gain", "0.5",
                num("", 0.0, 1.0, "weight of an agreeing match's matching rate in the running norm"),
                &CheckConfig::fit_norm_gain),
      check_key("odometry_check.sigma_per_m", "2",
                num("", 0.0, 100.0, "while suspect, the prediction's σ grows by this per metre of reported motion ..."),
                &CheckConfig::sigma_per_m),
      check_key("odometry_check.translation_sigma_m", "0.1", num("m", 0.0, 10.0, "... plus this per scan"),
                &CheckConfig::translation_sigma_m),
      check_key("odometry_check.rotation_sigma_per_rad", "2",
                num("", 0.0, 100.0, "while suspect, the heading σ grows by this per radian of reported turn ..."),
                &CheckConfig::rotation_sigma_per_rad),
      check_key("odometry_check.rotation_sigma_deg", "2", num("deg", 0.0, 90.0, "... plus this per scan"),
                &CheckConfig::rotation_sigma_rad),
      check_key("odometry_check.linear_window_m", "1", pos("m", 0.0, 10.0, "± search window in x and y while suspect"),
                &CheckConfig::linear_window_m),
      check_key("odometry_check.angular_window_deg", "20", pos("deg", 0.0, 180.0, "± heading window while suspect"),
                &CheckConfig::angular_window_rad),
  };
}

}  // namespace

std::vector<LocalizerKey> odometry_check_rows() {
  std::vector<LocalizerKey> rows = reach_rows();
  for (LocalizerKey& k : suspect_rows()) rows.push_back(std::move(k));
  return rows;
}

}  // namespace hallway::harness

// The bindings of the `localizer.odometry_check` block (OdometryCheckConfig, tracking.h), apart
// from localizer_keys.cpp for the house's 400-line limit.
#include "harness/run/localizer_key_rows.h"
#include "harness/run/localizer_settings.h"

namespace hallway::harness {
namespace {

using C = localizer::LocalizerConfig;
using CheckConfig = localizer::OdometryCheckConfig;

}  // namespace

std::vector<LocalizerKey> odometry_check_rows() {
  return {
      key_rows::bind(
          "odometry_check.enabled", "false",
          flag("check each odometry increment against its reach and the scan; suspect odometry widens the prior"),
          &C::odometry_check, &CheckConfig::enabled),
      key_rows::bind("odometry_check.max_speed_mps", "1",
                     pos("m/s", 0.0, 100.0, "an increment faster than this (beyond reach_floor_m) is out of reach"),
                     &C::odometry_check, &CheckConfig::max_speed_mps),
      key_rows::bind("odometry_check.max_turn_rate_deg_s", "180",
                     pos("deg/s", 0.0, 36000.0, "... or turning faster than this (beyond reach_floor_deg)"),
                     &C::odometry_check, &CheckConfig::max_turn_rate_rad_s),
      key_rows::bind("odometry_check.reach_floor_m", "0.1",
                     num("m", 0.0, 100.0, "the reach allowed on top of max speed × Δt"), &C::odometry_check,
                     &CheckConfig::reach_floor_m),
      key_rows::bind("odometry_check.reach_floor_deg", "10",
                     num("deg", 0.0, 360.0, "the turn allowed on top of max turn rate × Δt"), &C::odometry_check,
                     &CheckConfig::reach_floor_rad),
      key_rows::bind(
          "odometry_check.mahalanobis", "4",
          pos("", 0.0, 1e6, "a good match farther than this from the nominal prediction (√χ², 3 dof) disagrees"),
          &C::odometry_check, &CheckConfig::mahalanobis),
      key_rows::bind("odometry_check.screen_mahalanobis", "2",
                     num("", 0.0, 1e6,
                         "a MAP match between this and mahalanobis is judged again by a match of the likelihood alone"),
                     &C::odometry_check, &CheckConfig::screen_mahalanobis),
      key_rows::bind("odometry_check.window_scans", "8",
                     whole(1, 31, "suspect when suspect_after of the last this many checked scans disagree"),
                     &C::odometry_check, &CheckConfig::window_scans),
      key_rows::bind("odometry_check.suspect_after", "4",
                     whole(1, 31, "disagreeing scans among the last window_scans that make the odometry suspect"),
                     &C::odometry_check, &CheckConfig::suspect_after),
      key_rows::bind("odometry_check.clear_after", "20",
                     whole(1, 1000000, "consecutive agreeing scans that end the suspicion"), &C::odometry_check,
                     &CheckConfig::clear_after),
      key_rows::bind("odometry_check.clear_rate_margin", "0.1",
                     num("", 0.0, 1.0,
                         "while suspect, a scan whose matching rate at the prediction is this near the match's agrees"),
                     &C::odometry_check, &CheckConfig::clear_rate_margin),
      key_rows::bind("odometry_check.fit_sigmas", "3",
                     num("", 0.0, 100.0,
                         "a match fitting this many binomial σ below the norm is checked by a match of the likelihood "
                         "alone, which fitting as usual and this much better says the odometry is wrong (0: off)"),
                     &C::odometry_check, &CheckConfig::fit_sigmas),
      key_rows::bind("odometry_check.fit_norm_gain", "0.5",
                     num("", 0.0, 1.0, "weight of an agreeing match's matching rate in the running norm"),
                     &C::odometry_check, &CheckConfig::fit_norm_gain),
      key_rows::bind(
          "odometry_check.sigma_per_m", "2",
          num("", 0.0, 100.0, "while suspect, the prediction's σ grows by this per metre of reported motion ..."),
          &C::odometry_check, &CheckConfig::sigma_per_m),
      key_rows::bind("odometry_check.translation_sigma_m", "0.1", num("m", 0.0, 10.0, "... plus this per scan"),
                     &C::odometry_check, &CheckConfig::translation_sigma_m),
      key_rows::bind("odometry_check.rotation_sigma_per_rad", "2",
                     num("", 0.0, 100.0, "while suspect, the heading σ grows by this per radian of reported turn ..."),
                     &C::odometry_check, &CheckConfig::rotation_sigma_per_rad),
      key_rows::bind("odometry_check.rotation_sigma_deg", "2", num("deg", 0.0, 90.0, "... plus this per scan"),
                     &C::odometry_check, &CheckConfig::rotation_sigma_rad),
      key_rows::bind("odometry_check.linear_window_m", "1",
                     pos("m", 0.0, 10.0, "± search window in x and y while suspect"), &C::odometry_check,
                     &CheckConfig::linear_window_m),
      key_rows::bind("odometry_check.angular_window_deg", "20",
                     pos("deg", 0.0, 180.0, "± heading window while suspect"), &C::odometry_check,
                     &CheckConfig::angular_window_rad),
  };
}

}  // namespace hallway::harness

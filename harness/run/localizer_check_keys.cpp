// The key table's rows of the `localizer.odometry_check` block (OdometryCheckConfig, tracking.h),
// apart from localizer_keys.cpp for the house's 400-line limit.
#include "harness/run/localizer_key_rows.h"
#include "harness/run/localizer_settings.h"
#include "localizer/pose2.h"

namespace hallway::harness {
namespace {

using localizer::rad_to_deg;
using B = LocalizerBlock;
using K = config::KeySpec;

// odometry_check (OdometryCheckConfig, tracking.h): getters by member, the plain, degree and whole ones.
using C = localizer::OdometryCheckConfig;
template <double C::*F>
SettingValue check_value(const B& b) {
  return b.config.odometry_check.*F;
}
template <double C::*F>
SettingValue check_degrees(const B& b) {
  return rad_to_deg(b.config.odometry_check.*F);
}
template <int C::*F>
SettingValue check_whole(const B& b) {
  return double(b.config.odometry_check.*F);
}

}  // namespace

std::vector<LocalizerKey> odometry_check_rows() {
  return {
      {"localizer.odometry_check.enabled", [](const B& b) -> SettingValue { return b.config.odometry_check.enabled; },
       "false",
       key_rows::flag(
           "check each odometry increment against its reach and the scan; suspect odometry widens the prior")},
      {"localizer.odometry_check.max_speed_mps", check_value<&C::max_speed_mps>, "1",
       key_rows::pos("m/s", 0.0, 100.0, "an increment faster than this (beyond reach_floor_m) is out of reach")},
      {"localizer.odometry_check.max_turn_rate_deg_s", check_degrees<&C::max_turn_rate_rad_s>, "180",
       key_rows::pos("deg/s", 0.0, 36000.0, "... or turning faster than this (beyond reach_floor_deg)")},
      {"localizer.odometry_check.reach_floor_m", check_value<&C::reach_floor_m>, "0.1",
       key_rows::num("m", 0.0, 100.0, "the reach allowed on top of max speed × Δt")},
      {"localizer.odometry_check.reach_floor_deg", check_degrees<&C::reach_floor_rad>, "10",
       key_rows::num("deg", 0.0, 360.0, "the turn allowed on top of max turn rate × Δt")},
      {"localizer.odometry_check.mahalanobis", check_value<&C::mahalanobis>, "4",
       key_rows::pos("", 0.0, 1e6,
                     "a good match farther than this from the nominal prediction (√χ², 3 dof) disagrees")},
      {"localizer.odometry_check.screen_mahalanobis", check_value<&C::screen_mahalanobis>, "2",
       key_rows::num("", 0.0, 1e6,
                     "a MAP match between this and mahalanobis is judged again by a match of the likelihood alone")},
      {"localizer.odometry_check.window_scans", check_whole<&C::window_scans>, "8",
       key_rows::whole(1, 31, "suspect when suspect_after of the last this many checked scans disagree")},
      {"localizer.odometry_check.suspect_after", check_whole<&C::suspect_after>, "4",
       key_rows::whole(1, 31, "disagreeing scans among the last window_scans that make the odometry suspect")},
      {"localizer.odometry_check.clear_after", check_whole<&C::clear_after>, "20",
       key_rows::whole(1, 1000000, "consecutive agreeing scans that end the suspicion")},
      {"localizer.odometry_check.clear_rate_margin", check_value<&C::clear_rate_margin>, "0.1",
       key_rows::num("", 0.0, 1.0,
                     "while suspect, a scan whose matching rate at the prediction is this near the match's agrees")},
      {"localizer.odometry_check.fit_sigmas", check_value<&C::fit_sigmas>, "3",
       key_rows::num("", 0.0, 100.0,
                     "a match fitting this many binomial σ below the norm is checked by a match of the likelihood "
                     "alone, which fitting as usual and this much better says the odometry is wrong (0: off)")},
      {"localizer.odometry_check.fit_norm_gain", check_value<&C::fit_norm_gain>, "0.5",
       key_rows::num("", 0.0, 1.0, "weight of an agreeing match's matching rate in the running norm")},
      {"localizer.odometry_check.sigma_per_m", check_value<&C::sigma_per_m>, "2",
       key_rows::num("", 0.0, 100.0,
                     "while suspect, the prediction's σ grows by this per metre of reported motion ...")},
      {"localizer.odometry_check.translation_sigma_m", check_value<&C::translation_sigma_m>, "0.1",
       key_rows::num("m", 0.0, 10.0, "... plus this per scan")},
      {"localizer.odometry_check.rotation_sigma_per_rad", check_value<&C::rotation_sigma_per_rad>, "2",
       key_rows::num("", 0.0, 100.0, "while suspect, the heading σ grows by this per radian of reported turn ...")},
      {"localizer.odometry_check.rotation_sigma_deg", check_degrees<&C::rotation_sigma_rad>, "2",
       key_rows::num("deg", 0.0, 90.0, "... plus this per scan")},
      {"localizer.odometry_check.linear_window_m", check_value<&C::linear_window_m>, "1",
       key_rows::pos("m", 0.0, 10.0, "± search window in x and y while suspect")},
      {"localizer.odometry_check.angular_window_deg", check_degrees<&C::angular_window_rad>, "20",
       key_rows::pos("deg", 0.0, 180.0, "± heading window while suspect")},
  };
}

}  // namespace hallway::harness

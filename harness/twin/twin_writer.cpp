#include "harness/twin/twin_writer.h"

#include <cstdio>
#include <iostream>

#include "harness/formats/staged_dir.h"
#include "harness/formats/trajectory_io.h"
#include "sim/map_server.h"

namespace hallway::harness {
namespace {

using localizer::rad_to_deg;

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

Json fitted(const Fitted& f) { return Json{{"value", f.value}, {"spread", f.spread}}; }

}  // namespace

std::string twin_scenario_yaml(const TwinFit& fit, int seeds) {
  const SensorFit& s = fit.sensor;
  const OdometryFit& o = fit.odometry;
  const sim::TimedPose& start = fit.trajectory.front();
  std::string y;
  y += "# The twin of the log '" + fit.dataset + "' (hallway twin): its keyframe map as the world, its corrected\n";
  y += "# trajectory as the route, its scanner's geometry, and the noise fitted from the log (twin.json).\n";
  y += "description: twin of " + fit.dataset + "\n";
  y += "world: world.yaml\nseed: 1\nseeds: " + std::to_string(seeds) + "\n";
  y += "start: [" + num(start.pose.x) + ", " + num(start.pose.y) + ", " + num(rad_to_deg(start.pose.theta)) + "]\n";
  y += "max_duration_s: " + num(fit.trajectory.back().t_s + 5.0) + "\n";
  y += "robot: {model: generic, max_speed_mps: " + num(fit.max_speed_mps) +
       ", max_turn_rate_deg_s: " + num(rad_to_deg(fit.max_turn_rate_rad_s)) +
       ", max_accel_mps2: 3, max_turn_accel_deg_s2: 600, body_radius_m: 0.15}\n";
  y += "encoders: {scale_sigma: 0, slip_sigma_sqrt_m: 0, rot_var_per_rad: " + num(o.rot_var_per_rad.value) +
       ", rot_var_per_m: " + num(o.rot_var_per_m.value) + ", trans_var_per_m: " + num(o.trans_var_per_m.value) +
       ", trans_var_per_rad: " + num(o.trans_var_per_rad.value) + ", slip: " + num(o.slip.value) + "}\n";
  y += "gyro: {noise_sigma_deg_s: 0, bias_deg_s: 0, bias_sigma_deg_s: 0}\n";
  y += "lidar:\n  model: generic\n";
  y += "  resolution_deg: " + num(rad_to_deg(s.resolution_rad)) + "\n";
  y += "  fov_deg: " + num(rad_to_deg((s.beams - 1) * s.resolution_rad)) + "\n";
  y += "  first_angle_deg: " + num(rad_to_deg(s.first_angle_rad)) + "\n";
  y += "  rate_hz: " + num(s.rate_hz) + "\n";
  y += "  range_min_m: " + num(s.range_min_m) + "\n  range_max_m: " + num(s.range_max_m) + "\n";
  y += "  range_sigma_m: " + num(s.range_sigma_m.value) + "\n";
  y += "  range_sigma_per_m: " + num(s.range_sigma_per_m.value) + "\n";
  y += "  bearing_sigma_deg: 0\n";
  y += "  short_rate: " + num(s.short_rate.value) + "\n";
  y += "  short_lambda_per_m: " + num(s.short_lambda_per_m.value) + "\n";
  y += "  random_rate: " + num(s.random_rate.value) + "\n";
  y += "  dropout: " + num(s.dropout.value) + "\n";
  y += "  dropout_per_range: " + num(s.dropout_per_range.value) + "\n";
  y += "  dropout_per_incidence: " + num(s.dropout_per_incidence.value) + "\n";
  y += "  mount: [" + num(s.T_base_laser.x) + ", " + num(s.T_base_laser.y) + ", " +
       num(rad_to_deg(s.T_base_laser.theta)) + "]\n";
  y += "route: {trajectory: trajectory.tum}\n";
  y += "variants: [odometry, csm, csm_linefit, icp_ransac, csm_info]\n";
  return y;
}

Json twin_json(const TwinFit& fit) {
  const SensorFit& s = fit.sensor;
  const OdometryFit& o = fit.odometry;
  Json j;
  j["dataset"] = fit.dataset;
  j["lidar"] = {{"beams", s.beams},
                {"first_angle_deg", rad_to_deg(s.first_angle_rad)},
                {"resolution_deg", rad_to_deg(s.resolution_rad)},
                {"rate_hz", s.rate_hz},
                {"range_min_m", s.range_min_m},
                {"range_max_m", s.range_max_m}};
  j["beam_model"] = {{"range_sigma_m", fitted(s.range_sigma_m)},
                     {"range_sigma_per_m", fitted(s.range_sigma_per_m)},
                     {"short_rate", fitted(s.short_rate)},
                     {"short_lambda_per_m", fitted(s.short_lambda_per_m)},
                     {"random_rate", fitted(s.random_rate)},
                     {"dropout", fitted(s.dropout)},
                     {"dropout_per_range", fitted(s.dropout_per_range)},
                     {"dropout_per_incidence", fitted(s.dropout_per_incidence)},
                     {"mean_hit_residual_m", s.mean_hit_residual_m},
                     {"scans", s.scans},
                     {"readings", s.readings},
                     {"hits", s.hits},
                     {"shorts", s.shorts},
                     {"randoms", s.randoms},
                     {"no_returns", s.no_returns}};
  j["odometry"] = {{"rot_var_per_rad", fitted(o.rot_var_per_rad)},
                   {"rot_var_per_m", fitted(o.rot_var_per_m)},
                   {"trans_var_per_m", fitted(o.trans_var_per_m)},
                   {"trans_var_per_rad", fitted(o.trans_var_per_rad)},
                   {"slip", fitted(o.slip)},
                   {"pairs", o.pairs}};
  j["base"] = {{"max_speed_mps", fit.max_speed_mps}, {"max_turn_rate_deg_s", rad_to_deg(fit.max_turn_rate_rad_s)}};
  j["route"] = {{"poses", fit.trajectory.size()}, {"duration_s", fit.trajectory.back().t_s}};
  j["world"] = {{"width", fit.world.width},
                {"height", fit.world.height},
                {"resolution_m", fit.world.resolution_m},
                {"cleared_cells", fit.cleared_cells}};
  return j;
}

std::string twin_summary(const TwinFit& fit) {
  const SensorFit& s = fit.sensor;
  const OdometryFit& o = fit.odometry;
  std::string t;
  char line[200];
  const auto row = [&](const char* name, const Fitted& f, const char* unit) {
    std::snprintf(line, sizeof line, "  %-24s %12.6g ± %-10.3g %s\n", name, f.value, f.spread, unit);
    t += line;
  };
  std::snprintf(line, sizeof line, "%s twin: %d beams from %.2f deg every %.3f deg, %.2f Hz, range to %.2f m\n",
                fit.dataset.c_str(), s.beams, rad_to_deg(s.first_angle_rad), rad_to_deg(s.resolution_rad), s.rate_hz,
                s.range_max_m);
  t += line;
  std::snprintf(line, sizeof line,
                "beam model from %zu scans (%zu readings: %zu hits, %zu short, %zu random, %zu none):\n", s.scans,
                s.readings, s.hits, s.shorts, s.randoms, s.no_returns);
  t += line;
  row("range_sigma_m", s.range_sigma_m, "m");
  row("range_sigma_per_m", s.range_sigma_per_m, "m/m");
  row("short_rate", s.short_rate, "");
  row("short_lambda_per_m", s.short_lambda_per_m, "1/m");
  row("random_rate", s.random_rate, "");
  row("dropout", s.dropout, "");
  row("dropout_per_range", s.dropout_per_range, "");
  row("dropout_per_incidence", s.dropout_per_incidence, "");
  std::snprintf(line, sizeof line, "odometry model from %zu keyframe pairs:\n", o.pairs);
  t += line;
  row("rot_var_per_rad", o.rot_var_per_rad, "rad²/rad");
  row("rot_var_per_m", o.rot_var_per_m, "rad²/m");
  row("trans_var_per_m", o.trans_var_per_m, "m²/m");
  row("trans_var_per_rad", o.trans_var_per_rad, "m²/rad");
  row("slip", o.slip, "");
  std::snprintf(line, sizeof line, "route: %zu poses over %.1f s, base up to %.2f m/s and %.0f deg/s\n",
                fit.trajectory.size(), fit.trajectory.back().t_s, fit.max_speed_mps,
                rad_to_deg(fit.max_turn_rate_rad_s));
  t += line;
  return t;
}

void write_twin_files(const std::filesystem::path& dir, const TwinFit& fit, int seeds) {
  write_text_file(dir / "map.pgm", sim::map_server_pgm(fit.world));
  write_text_file(dir / "world.yaml", "# The twin's world: the even keyframes' map of " + fit.dataset + "\n" +
                                          sim::map_server_yaml(fit.world, "map.pgm"));
  std::vector<double> t;
  std::vector<localizer::Pose2> poses;
  for (const auto& p : fit.trajectory) {
    t.push_back(p.t_s);
    poses.push_back(p.pose);
  }
  write_text_file(dir / "trajectory.tum", tum_text(t, poses));
  write_text_file(dir / kTwinScenarioFile, twin_scenario_yaml(fit, seeds));
  write_text_file(dir / "twin.json", dump_json(twin_json(fit)) + "\n");
}

int run_twin_command(const std::string& dataset_folder, const std::filesystem::path& out) {
  const Dataset dataset = load_dataset(dataset_folder);
  const TwinFit fit = fit_twin(dataset);
  std::fputs(twin_summary(fit).c_str(), stdout);
  StagedDir dir(out);
  write_twin_files(dir.path(), fit);
  dir.commit();
  std::fprintf(stdout, "-> %s (hallway run %s)\n", out.string().c_str(), (out / kTwinScenarioFile).string().c_str());
  return 0;
}

}  // namespace hallway::harness

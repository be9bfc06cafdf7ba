// The twin's world, route and base (twin_fit.h); the noise fits are in twin_sensor_fit.cpp and
// twin_odometry_fit.cpp.
#include "harness/twin/twin_fit.h"

#include <algorithm>
#include <cmath>

#include "harness/formats/errors.h"
#include "harness/replay/keyframe_map.h"
#include "sim/world.h"
#include "sim/world_limits.h"

namespace hallway::harness {
namespace {

// Route poses are at least this far apart in time. A log's scan stamps jitter against the time its
// odometry was read (Intel has scans 6 µs apart and others 10-60 ms apart that moved 0.2 m), so
// scan to scan the route would ask for speeds of 5-20 m/s; over 0.2 s the jitter averages out.
constexpr double kMinRouteStepS = 0.2;

// The correction c scaled by f: (f x, f y, f θ).
localizer::Pose2 scaled(const localizer::Pose2& c, double f) { return {f * c.x, f * c.y, f * c.theta}; }

// Occupied cells within radius of any route position become free; returns how many.
std::size_t clear_route(localizer::OccupancyGrid& grid, const std::vector<sim::TimedPose>& route, double radius) {
  std::size_t cleared = 0;
  const int reach = int(std::ceil(radius / grid.resolution_m)) + 1;
  for (const sim::TimedPose& p : route) {
    const Eigen::Vector2i c = grid.cell_of(p.pose.translation());
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dx = -reach; dx <= reach; ++dx) {
        const int ix = c.x() + dx, iy = c.y() + dy;
        if (!grid.inside(ix, iy) || grid.at(ix, iy) != localizer::kOccupied) continue;
        if ((grid.center_of(ix, iy) - p.pose.translation()).norm() > radius) continue;
        grid.at(ix, iy) = localizer::kFree;
        ++cleared;
      }
  }
  return cleared;
}

}  // namespace

std::vector<sim::TimedPose> twin_trajectory(const Dataset& dataset, double& t0_stamp_s) {
  const std::vector<Keyframe> even = split_keyframes(dataset.keyframes).map;
  const auto& scans = dataset.log.scans;
  std::vector<sim::TimedPose> route;
  if (even.empty()) return route;
  t0_stamp_s = scans[even.front().scan_index].ipc_stamp_s;
  const auto add = [&](double stamp, const localizer::Pose2& pose) {
    const double t = stamp - t0_stamp_s;
    if (route.empty() || t >= route.back().t_s + kMinRouteStepS) route.push_back({t, pose});
  };
  for (std::size_t k = 0; k + 1 < even.size(); ++k) {
    const Keyframe& a = even[k];
    const Keyframe& b = even[k + 1];
    if (b.scan_index <= a.scan_index || !scans[a.scan_index].has_odom || !scans[b.scan_index].has_odom) {
      add(scans[a.scan_index].ipc_stamp_s, a.pose);
      continue;
    }
    // The odometry between the two, its error at b spread linearly in time.
    const localizer::Pose2 odom_a = scans[a.scan_index].odom;
    const localizer::Pose2 predicted_b = a.pose * localizer::between(odom_a, scans[b.scan_index].odom);
    const localizer::Pose2 correction = localizer::between(predicted_b, b.pose);
    const double ta = scans[a.scan_index].ipc_stamp_s, tb = scans[b.scan_index].ipc_stamp_s;
    for (std::size_t i = a.scan_index; i < b.scan_index; ++i) {
      if (!scans[i].has_odom) continue;
      const double f = tb > ta ? std::clamp((scans[i].ipc_stamp_s - ta) / (tb - ta), 0.0, 1.0) : 0.0;
      add(scans[i].ipc_stamp_s, a.pose * localizer::between(odom_a, scans[i].odom) * scaled(correction, f));
    }
  }
  add(scans[even.back().scan_index].ipc_stamp_s, even.back().pose);
  return route;
}

TwinFit fit_twin(const Dataset& dataset, const TwinConfig& config) {
  const KeyframeSplit split = split_keyframes(dataset.keyframes);
  if (split.map.size() < 4) throw LogError(dataset.folder + ": a twin needs at least 4 even-numbered keyframes");
  TwinFit fit;
  fit.dataset = dataset.name;
  fit.trajectory = twin_trajectory(dataset, fit.t0_stamp_s);
  if (fit.trajectory.size() < 2)
    throw LogError(dataset.folder + ": the even keyframes' scans span less than 0.2 s; a twin needs a route in time");
  KeyframeMapConfig map;
  map.resolution_m = config.map_resolution_m;
  fit.world = keyframe_map(dataset.log, split.map, map, dataset.keyframes_path);
  fit.cleared_cells = clear_route(fit.world, fit.trajectory, config.body_radius_m);
  // The twin's world becomes Box2D boxes (the fit's casts, then the scenario's world): bounded as a
  // map world is (sim/world_limits.h), before any is made.
  if (const std::size_t boxes = sim::grid_box_count(fit.world); boxes > sim::kMaxMapBoxes)
    throw LogError(dataset.keyframes_path + ": the even keyframes' map makes " + std::to_string(boxes) +
                   " Box2D boxes; a twin's world may make at most " + std::to_string(sim::kMaxMapBoxes) +
                   " (a noisy log? try a coarser map)");
  // The base: the route's 99th-percentile speed and turn rate with half as much again, so the tracker
  // can catch up (the odometry between keyframes, at scan stamps that jitter, has rare spikes that no
  // base makes; the acceleration limits of twin_scenario_yaml smooth them).
  std::vector<double> v, w;
  for (std::size_t i = 1; i < fit.trajectory.size(); ++i) {
    const auto& a = fit.trajectory[i - 1];
    const auto& b = fit.trajectory[i];
    const double dt = b.t_s - a.t_s;
    v.push_back((b.pose.translation() - a.pose.translation()).norm() / dt);
    w.push_back(std::abs(localizer::wrap_angle(b.pose.theta - a.pose.theta)) / dt);
  }
  const auto p99 = [](std::vector<double>& x) {
    if (x.empty()) return 0.0;
    std::nth_element(x.begin(), x.begin() + std::ptrdiff_t(0.99 * double(x.size() - 1)), x.end());
    return x[std::size_t(0.99 * double(x.size() - 1))];
  };
  fit.max_speed_mps = std::clamp(1.5 * p99(v), 0.2, 5.0);
  fit.max_turn_rate_rad_s = std::clamp(1.5 * p99(w), localizer::deg_to_rad(60.0), localizer::deg_to_rad(720.0));
  fit.sensor = fit_sensor(dataset, fit.world, config);
  fit.odometry = fit_odometry(dataset, config.bootstrap);
  return fit;
}

}  // namespace hallway::harness

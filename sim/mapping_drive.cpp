#include "sim/mapping_drive.h"

#include <boost/random/normal_distribution.hpp>
#include <cmath>
#include <random>

#include "mapping/log_odds_map.h"

namespace hallway::sim {

localizer::OccupancyGrid map_from_mapping_drive(const WorldDef& world, const SimConfig& robot,
                                                const MappingDrive& drive, double resolution_m) {
  SimConfig c = robot;
  c.people.clear();
  c.faults = Faults{};
  c.clutter = localizer::Geometry{};
  c.kidnaps.clear();
  c.commands.clear();
  c.start = drive.start;
  c.waypoints = drive.waypoints;
  c.tracker.cruise_speed_mps = drive.speed_mps;
  Simulation sim(world, c, drive.seed);
  std::mt19937_64 rng(drive.seed ^ 0x5eed5eed5eedULL);
  boost::random::normal_distribution<double> n01(0.0, 1.0);  // the lidar's generator (sim/lidar.h)

  std::vector<localizer::LaserScan> scans;
  std::vector<localizer::Pose2> poses;
  Eigen::Vector3d error = Eigen::Vector3d::Zero();
  const Eigen::Vector3d sigma(drive.translation_sigma_m, drive.translation_sigma_m, drive.rotation_sigma_rad);
  localizer::Pose2 last = drive.start;
  double since_m = drive.scan_spacing_m;  // insert the first scan
  Reading r;
  while (sim.next(r)) {
    if (r.kind != Reading::Kind::kScan) continue;
    const double ds = (r.truth.translation() - last.translation()).norm();
    last = r.truth;
    const double a = std::exp(-ds / drive.correlation_m);
    for (int i = 0; i < 3; ++i) error[i] = a * error[i] + sigma[i] * std::sqrt(1.0 - a * a) * n01(rng);
    since_m += ds;
    if (since_m < drive.scan_spacing_m) continue;
    since_m = 0.0;
    scans.push_back(*r.scan);
    poses.push_back({r.truth.x + error[0], r.truth.y + error[1], localizer::wrap_angle(r.truth.theta + error[2])});
  }
  std::vector<mapping::ScanAtPose> at;
  for (std::size_t i = 0; i < scans.size(); ++i) at.push_back({&scans[i], poses[i]});
  return mapping::build_from_scans(at, resolution_m);
}

}  // namespace hallway::sim

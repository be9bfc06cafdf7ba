// A synthetic real-log dataset for the replay tests: a robot driving a loop inside a box room,
// scans cast against the room's walls (CARMEN FLASER lines), the odometry in a frame of its own
// with a slow drift, relations between keyframes and the keyframes at the true pose.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "carmen_lines.h"
#include "localizer/pose2.h"
#include "temp_dir.h"

namespace hallway::test {

// The room: walls on x = 0 and x = 8, y = 0 and y = 5 (metres), seen from inside.
inline constexpr double kRoomX = 8.0, kRoomY = 5.0;

// Range from p along bearing a (map frame) to the first wall of the room.
inline double cast_in_room(const localizer::Pose2& p, double a) {
  const double dx = std::cos(a), dy = std::sin(a);
  double t = 1e9;
  if (dx > 1e-12) t = std::min(t, (kRoomX - p.x) / dx);
  if (dx < -1e-12) t = std::min(t, -p.x / dx);
  if (dy > 1e-12) t = std::min(t, (kRoomY - p.y) / dy);
  if (dy < -1e-12) t = std::min(t, -p.y / dy);
  return t;
}

// The true poses: one lap of an ellipse around the room's centre, heading along the path.
inline std::vector<localizer::Pose2> loop_poses(int n) {
  std::vector<localizer::Pose2> poses;
  for (int i = 0; i < n; ++i) {
    const double s = 2.0 * localizer::kPi * i / n;
    poses.push_back({4.0 + 2.5 * std::cos(s), 2.5 + 1.2 * std::sin(s), localizer::wrap_angle(s + localizer::kPi / 2)});
  }
  return poses;
}

// Odometry: the truth seen from another frame, with a drift that grows along the log.
inline localizer::Pose2 odometry_of(const localizer::Pose2& truth, int i) {
  const localizer::Pose2 T_odom_map{1.0, -2.0, 0.7};
  return T_odom_map * truth * localizer::Pose2{0.002 * i, -0.001 * i, 0.0004 * i};
}

// A FLASER line at the true pose, CARMEN's convention: from -90 deg, 180 beams 1 deg apart or 361
// beams 0.5 deg apart.
inline std::string flaser(const localizer::Pose2& truth, const localizer::Pose2& odom, double stamp, int beams) {
  const double step_deg = beams == 180 ? 1.0 : 0.5;
  std::string line = "FLASER " + std::to_string(beams);
  for (int b = 0; b < beams; ++b)
    line += " " + fixed(cast_in_room(truth, truth.theta + localizer::deg_to_rad(b * step_deg - 90.0)), 2);
  for (int k = 0; k < 2; ++k) line += " " + fixed(odom.x, 6) + " " + fixed(odom.y, 6) + " " + fixed(odom.theta, 6);
  return line + " " + fixed(stamp, 6) + " bag 0\n";
}

struct RoomLog {
  std::string folder;
  std::vector<localizer::Pose2> truth;
  std::size_t keyframes = 0;
};

// Writes room/room.clf, room.relations (consecutive keyframes and a few long ones) and
// room.keyframes.txt (every 4th scan from scan 2, at the true pose) into dir.
inline RoomLog write_room_dataset(const TempDir& dir, int scans = 120, int beams = 180) {
  RoomLog room;
  room.folder = dir.file("room");
  std::filesystem::create_directories(room.folder);
  room.truth = loop_poses(scans);
  auto stamp = [](int i) { return 10.0 + 0.2 * i; };
  std::string clf = "# synthetic box room\n", kf = "# keyframes\n# t index x y theta ox oy otheta\n", rel;
  std::vector<int> kf_scans;
  for (int i = 0; i < scans; ++i) {
    clf += "ODOM " + fixed(odometry_of(room.truth[i], i).x, 6) + " 0 0 0 0 0 " + fixed(stamp(i) - 0.01, 6) + " bag 0\n";
    clf += flaser(room.truth[i], odometry_of(room.truth[i], i), stamp(i), beams);
    if (i >= 2 && (i - 2) % 4 == 0) kf_scans.push_back(i);
  }
  for (const int i : kf_scans) {
    const localizer::Pose2& p = room.truth[i];
    const std::string pose = fixed(p.x, 6) + " " + fixed(p.y, 6) + " " + fixed(p.theta, 6);
    kf += fixed(stamp(i), 6) + " " + std::to_string(i) + " " + pose + " " + pose + "\n";
  }
  auto relation = [&](int a, int b) {
    const localizer::Pose2 d = localizer::between(room.truth[a], room.truth[b]);
    rel += fixed(stamp(a), 6) + " " + fixed(stamp(b), 6) + " " + fixed(d.x, 6) + " " + fixed(d.y, 6) + " 0 0 0 " +
           fixed(d.theta, 6) + "\n";
  };
  for (std::size_t k = 1; k < kf_scans.size(); ++k) relation(kf_scans[k - 1], kf_scans[k]);
  relation(0, scans / 2);  // reaches before the first keyframe: excluded from the score
  relation(kf_scans.front(), kf_scans.back());
  write_file(room.folder + "/room.clf", clf);
  write_file(room.folder + "/room.relations", rel);
  write_file(room.folder + "/room.keyframes.txt", kf);
  room.keyframes = kf_scans.size();
  return room;
}

}  // namespace hallway::test

// Faults injected into a real log before it is replayed (`hallway replay --every N --beam-dropout F
// --range-max M --odometry-bias F --start-offset DX,DY,DTHETA_DEG --odometry-reverse T0,T1
// --odometry-freeze T0,T1 --odometry-jump T,DX,DY,DTHETA_DEG --fault-seed N`): what a localizer
// meets on another robot or a worse day, on readings whose reference is known.
// One pure function, apply_log_faults, applies them in a fixed order (said there); a scan's
// dropout is seeded by the fault seed and its index in the log, so a scan loses the same beams
// whichever other faults are on.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "harness/formats/carmen_log.h"
#include "harness/formats/json.h"
#include "localizer/pose2.h"

namespace hallway::harness {

struct LogFaults {
  std::uint64_t fault_seed = 1;  // --fault-seed
  std::size_t every = 1;         // --every: keep every N-th scan, 1 keeps all; [1, 1000]
  double beam_dropout = 0.0;     // --beam-dropout: probability a reading becomes a no-return, [0, 1)
  double range_max_m = std::numeric_limits<double>::infinity();  // --range-max: readings beyond, no-returns; > 0
  double odometry_bias = 0.0;     // --odometry-bias: increments scaled by 1 + this; [-0.5, 0.5]
  localizer::Pose2 start_offset;  // --start-offset: in the robot frame of the start pose (θ in rad)
  // --odometry-reverse / --odometry-freeze: [t0_s, t1_s) from the log's first scan; off when empty.
  struct Window {
    double t0_s = 0.0, t1_s = 0.0;
    bool on() const { return t1_s > t0_s; }
    bool contains(double t_s) const { return on() && t_s >= t0_s && t_s < t1_s; }
  };
  Window odometry_reverse, odometry_freeze;
  // --odometry-jump: the odometry pose steps by `step` (robot frame) at t_s; off unless `on`.
  struct Jump {
    bool on = false;
    double t_s = 0.0;
    localizer::Pose2 step;
  };
  Jump odometry_jump;

  bool any() const;
};

// The log as the localizers get it. source_scan[i] is the index in the original log of scan i
// (scans[i].scan_index == i); records and ODOM messages are dropped (a replay reads scans only).
struct FaultedLog {
  CarmenLog log;
  std::vector<std::size_t> source_scan;
  std::size_t start_scan = 0;    // in the faulted log's indices
  localizer::Pose2 T_map_start;  // with the start offset
};

// Applies the faults, in this order:
// 1. odometry: the log's odometry re-integrated increment by increment (odom_{i-1}⁻¹ ⊕ odom_i,
//    between consecutive scans that carry odometry), each increment changed by
//    - the bias: scaled by 1 + F in x, y and θ (a wrong wheel radius and wheel base);
//    - the lies, at the increment's end scan, t seconds after the log's first scan (the odometry
//      of real logs lies like this: a sign lost in a driver, a stalled encoder, a reset):
//      reverse, T0 ≤ t < T1: the translation reported with the wrong sign (x, y negated, θ kept);
//      freeze, T0 ≤ t < T1: no motion reported at all;
//      jump, the first increment with t ≥ T: followed by a step of (DX, DY, DTHETA) in the robot
//      frame, so the odometry pose jumps once and every later increment is true again;
// 2. every N: of the scans from the start scan on, the start scan and every N-th after it are
//    kept, each with its own (biased) odometry; the scans before the start are kept unchanged;
// 3. per kept scan, beam dropout then range-max: a reading becomes the scan's no-return value
//    (LaserScan::range_max_m, +inf when the log has none) with probability F, and a reading beyond
//    M metres becomes one too;
// 4. start offset: the localizers start at T_map_start ⊕ (dx, dy, dθ), the offset in the robot
//    frame of the start pose.
// The dropout of a scan draws from std::mt19937_64 seeded by seed_seq{fault_seed, source scan
// index}, so a scan loses the same beams whichever other faults are on.
FaultedLog apply_log_faults(const CarmenLog& log, std::size_t start_scan, const localizer::Pose2& T_map_start,
                            const LogFaults& faults);

// For each scan of the original log (source_count of them), its index in the faulted log, or
// kDroppedScan for a scan --every dropped.
constexpr std::size_t kDroppedScan = std::numeric_limits<std::size_t>::max();
std::vector<std::size_t> faulted_index(const FaultedLog& f, std::size_t source_count);

// metrics.json `faults`: every option with its value (null for range_max_m and the odometry lies
// when off), fault_seed, and "any".
Json log_faults_json(const LogFaults& f);

}  // namespace hallway::harness

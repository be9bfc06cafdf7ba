// Any localizer as the unit under test (`--external NAME=COMMAND`): COMMAND runs as a child process
// per run (`/bin/sh -c COMMAND`) and speaks a line protocol over its stdin and stdout (docs/external-protocol.md,
// "External localizers"):
//
//   hallway -> child                                  child -> hallway
//   hallway-external V            (V: 1 or 2, --external-protocol)
//   map /abs/path/map.yaml        (map_server YAML)
//   start X Y THETA | start unknown
//   ODOM x y theta 0 0 0 0 hallway 0                  (the odometry at the start pose)
//                                                     ready       (version 2: start-up done)
//   ODOM x y theta tv rv accel t host t               (per scan, CARMEN: the odometry at the scan)
//   ROBOTLASER1 ...                                   X Y THETA   (T_map_base: m, m, rad)
//                                     version 2 also: X Y THETA STATE [XX XY XT YY YT TT]
//   ...                               (STATE tracking|lost; the upper triangle of the covariance)
//   end                                               (the child exits, status 0)
//
// A child that exits early, stays silent past the timeout (or, version 2, is not ready within the
// start-up timeout), or answers anything else fails its own variant (ExternalFailure); the other
// variants are not affected.
#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "localizer/localizer.h"

namespace hallway::harness {

struct ExternalSpec {
  std::string name;     // the variant's name in every output: [a-z][a-z0-9_]*, not a built-in variant
  std::string command;  // run by /bin/sh -c
};

// How hallway talks to the externals of a run: --external-protocol, --external-timeout-s,
// --external-startup-timeout-s.
struct ExternalSettings {
  int protocol = 1;                 // 1 or 2 (docs/external-protocol.md); version 1 is what clients had
  double timeout_s = 10.0;          // per answer (and for the exit after `end`)
  double startup_timeout_s = 60.0;  // version 2: from the start lines until `ready`
};

// The external variants of a run and what every child gets.
struct ExternalLocalizers {
  std::vector<ExternalSpec> specs;
  ExternalSettings settings;
  std::filesystem::path map_yaml;  // the localizer's map, map_server format
  const ExternalSpec* find(const std::string& name) const;
};

// Why NAME cannot name an external variant ("" when it can).
std::string external_name_problem(const std::string& name);
// "NAME=COMMAND" of --external; config::UsageError (config/option_values.h) on a bad name or an empty command.
ExternalSpec parse_external(const std::string& text);

class ExternalFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A localizer behind the protocol. reset() starts the child (version 2: and waits for `ready`);
// update() sends one scan and waits for its answer; finish() sends `end` and waits for a clean exit. Each throws
// ExternalFailure naming the variant. The destructor kills a child that is still running.
class ExternalLocalizer : public localizer::Localizer {
 public:
  ExternalLocalizer(const ExternalSpec& spec, const ExternalLocalizers& setup);
  ~ExternalLocalizer() override;
  ExternalLocalizer(const ExternalLocalizer&) = delete;
  ExternalLocalizer& operator=(const ExternalLocalizer&) = delete;

  const std::string& name() const override { return spec_.name; }
  void reset(const localizer::Pose2& T_map_base, const localizer::Pose2& odom) override;
  void reset_unknown(const localizer::Pose2& odom) override;
  localizer::Estimate update(const localizer::LaserScan& scan, const localizer::Pose2& odom) override;
  void finish();

 private:
  class Process;
  void start(const std::string& start_line, const localizer::Pose2& odom);
  [[noreturn]] void fail(const std::string& what) const;
  localizer::Estimate parse_answer(const std::string& answer) const;

  ExternalSpec spec_;
  const ExternalLocalizers& setup_;
  std::unique_ptr<Process> process_;
  localizer::Pose2 last_odom_;
  double last_stamp_s_ = 0.0;
  bool first_scan_ = true;
  std::string pending_;  // version 1: the start's lines, sent with the first scan's (or with `end`)
  std::size_t scans_ = 0;
};

}  // namespace hallway::harness

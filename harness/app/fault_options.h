// The fault options of `hallway replay` (harness/replay/log_faults.h), parsed and range-checked:
// --every, --beam-dropout, --range-max, --odometry-bias, --start-offset, --odometry-reverse,
// --odometry-freeze, --odometry-jump and --fault-seed. A bad value is a UsageError naming the option.
#pragma once

#include "harness/app/cli_commands.h"
#include "harness/replay/log_faults.h"

namespace hallway::harness {

LogFaults parse_faults(const CommandTexts& a);

}  // namespace hallway::harness

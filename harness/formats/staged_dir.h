// Output folders appear whole or not at all: a run writes into a hidden staging folder beside the
// target and renames it into place on commit(); a run that fails midway leaves nothing behind.
//
// - Interrupted runs: SIGINT and SIGTERM remove every staging folder of the process before it
//   exits with 130 or 143 (install_interrupt_cleanup(), called once by main). The signals are
//   taken by a watcher thread with sigwait, so the cleanup runs as ordinary code, not inside a
//   signal handler.
// - Stale staging folders of the same target whose process no longer exists (a run killed with
//   SIGKILL, a machine that lost power) are removed when a new run of that target starts.
// - Only hallway's own folders are replaced: a target that exists must be a hallway results folder
//   (it holds kResultsMarker, or a metrics.json of ours from before the marker existed), or the run
//   is refused with a ConfigError naming it, before anything is written.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "harness/formats/errors.h"

namespace hallway::harness {

inline constexpr const char* kResultsMarker = ".hallway-results";

class StagedDir {
 public:
  // Throws config::ConfigError when target exists and is not a hallway results folder, IoError when
  // the staging folder cannot be made.
  explicit StagedDir(std::filesystem::path target);
  ~StagedDir();
  StagedDir(const StagedDir&) = delete;
  StagedDir& operator=(const StagedDir&) = delete;

  const std::filesystem::path& path() const { return staging_; }
  // Replaces the target with the staged folder (IoError when it cannot).
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

// True when path is a folder hallway wrote: it holds kResultsMarker, or a metrics.json with our
// top-level keys ("variants" and "passed").
bool is_hallway_results_folder(const std::filesystem::path& path);

// Starts the watcher thread of SIGINT and SIGTERM (see above). Call once, before other threads.
void install_interrupt_cleanup();

// The process groups of this run's children (external localizers, in groups of their own, so a
// terminal's Ctrl-C does not reach them): killed with SIGKILL, descendants and all, when the
// watcher above sees SIGINT or SIGTERM. A child's owner adds its group when it starts and removes
// it once the group has been killed.
void add_child_group(int pgid);
void remove_child_group(int pgid);
// Kills every child group and every remaining child of hallway (SIGKILL), reparented orphans
// included, and reaps them: what a run does when it ends, so no descendant outlives it.
void end_children();
// True once the watcher has seen SIGINT or SIGTERM: it is cleaning up and will exit 128 + signal,
// so the main thread must not end the process first with another status.
bool interrupted();

// Writes text to a file whole or not at all: into .NAME.partial-PID-K beside it, then renamed over
// it, so a failed or interrupted write leaves the old file (or none) and no partial one (SIGINT and
// SIGTERM remove it as they do staging folders; one left by a killed process goes with the next
// write of that name). A replaced file keeps its mode, and one we may not write is refused as it
// was before; a symbolic link stays and its target is replaced; a device or FIFO (/dev/stdout) is
// written in place. Throws IoError naming the path when it cannot.
void write_text_file(const std::filesystem::path& path, const std::string& text);

// A new folder of this process under the system's temp folder (prefix-XXXXXX, mkdtemp), removed
// with its contents when this goes out of scope: the maps handed to external localizers, the
// runs of `bench run`. Only hallway's own files are meant to go there.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& prefix = "hallway");
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace hallway::harness

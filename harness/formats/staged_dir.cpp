#include "harness/formats/staged_dir.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "config/config_error.h"

namespace hallway::harness {

namespace fs = std::filesystem;

namespace {

// The staging folders and partial files of this process that exist now, for the interrupt cleanup.
std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
std::set<fs::path>& registry() {
  static std::set<fs::path> paths;
  return paths;
}

std::atomic<bool> g_interrupted{false};  // set by the watcher when SIGINT or SIGTERM came

std::set<int>& child_groups() {  // guarded by registry_mutex()
  static std::set<int> groups;
  return groups;
}

const std::string kStagingInfix = ".staging-";
const std::string kPartialInfix = ".partial-";

// Removes what a run of another process that is gone left beside the target: .NAME.staging-PID
// folders (staged results) or .NAME.partial-PID-K files (a file being written), by infix.
void remove_stale(const fs::path& parent, const std::string& name, const std::string& infix) {
  const std::string prefix = "." + name + infix;
  const bool folders = infix == kStagingInfix;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const std::string file = entry.path().filename().string();
    if (file.rfind(prefix, 0) != 0 || (folders ? !entry.is_directory(ec) : !entry.is_regular_file(ec))) continue;
    const std::string rest = file.substr(prefix.size());
    const std::string digits = folders ? rest : rest.substr(0, rest.find('-'));
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    if (!folders && (rest.size() == digits.size() + 1 || rest.find_first_not_of("0123456789-") != std::string::npos))
      continue;
    const long pid = std::strtol(digits.c_str(), nullptr, 10);
    if (pid <= 0 || pid == long(::getpid())) continue;
    if (::kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to judge
    fs::remove_all(entry.path(), ec);
  }
}

}  // namespace

bool is_hallway_results_folder(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_directory(path, ec)) return false;
  // Only the marker hallway writes: a user's folder with a metrics.json that happens to contain
  // "variants" and "passed" is not ours to replace.
  return fs::is_regular_file(path / kResultsMarker, ec);
}

StagedDir::StagedDir(fs::path target) : target_(std::move(target)) {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(target_, ec)) && !is_hallway_results_folder(target_))
    throw config::ConfigError(target_.string() + ": exists and is not a hallway results folder (no " + kResultsMarker +
                              "); refusing to replace it. Move it, or choose "
                              "another --out");
  const fs::path parent = target_.parent_path().empty() ? fs::path(".") : target_.parent_path();
  try {
    fs::create_directories(parent);
  } catch (const fs::filesystem_error& e) {
    throw IoError("cannot create the output folder " + parent.string() + ": " + e.code().message());
  }
  remove_stale(parent, target_.filename().string(), kStagingInfix);
  staging_ = parent / ("." + target_.filename().string() + kStagingInfix + std::to_string(::getpid()));
  {
    std::lock_guard<std::mutex> lock(registry_mutex());
    registry().insert(staging_);
  }
  try {
    fs::remove_all(staging_);
    fs::create_directories(staging_);
  } catch (const fs::filesystem_error& e) {
    throw IoError("cannot create the staging folder " + staging_.string() + ": " + e.code().message());
  }
  write_text_file(staging_ / kResultsMarker, "written by hallway; this folder may be replaced by a later run\n");
}

StagedDir::~StagedDir() {
  {
    std::lock_guard<std::mutex> lock(registry_mutex());
    registry().erase(staging_);
  }
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

// The earlier results are moved aside in one rename and removed after the new ones are in place,
// so a concurrent run (or a reader) sees the old folder or the new one, never one half deleted.
// What changed at the target during the run is not bad input but a lost race: IoError (exit 3).
void StagedDir::commit() {
  std::lock_guard<std::mutex> lock(registry_mutex());
  std::error_code ec;
  const fs::path old = staging_.string() + ".replaced";
  registry().insert(old);
  std::string why;
  for (int attempt = 0; attempt < 3 && !committed_; ++attempt) {
    if (fs::exists(fs::symlink_status(target_, ec)) && !is_hallway_results_folder(target_))
      throw IoError(target_.string() + ": appeared during the run and is not a hallway results folder; " +
                    "refusing to replace it (this run's results are not kept)");
    fs::rename(target_, old, ec);  // gone already (another run moved it): nothing to move
    std::error_code put;
    fs::rename(staging_, target_, put);
    fs::remove_all(old, ec);
    committed_ = !put;
    why = put.message();
  }
  registry().erase(old);
  if (!committed_)
    throw IoError("cannot put the results in place at " + target_.string() + ": " + why +
                  " (another run writing the same folder?)");
  registry().erase(staging_);
}

namespace {

// Kills (SIGKILL) and reaps this process's children, a few rounds: with hallway a subreaper
// (install_interrupt_cleanup), a descendant that left its process group (setsid) is reparented to
// hallway when its parent dies, and is a child by the next round.
void kill_children() {
  for (int round = 0; round < 4; ++round) {
    bool any = false;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator("/proc", ec)) {
      const std::string name = e.path().filename().string();
      if (name.find_first_not_of("0123456789") != std::string::npos) continue;
      std::ifstream stat(e.path() / "stat");
      std::string line;
      if (!std::getline(stat, line)) continue;
      const std::size_t paren = line.rfind(')');
      if (paren == std::string::npos) continue;
      std::istringstream rest(line.substr(paren + 1));
      char state = 0;
      long ppid = 0;
      rest >> state >> ppid;
      if (ppid != long(::getpid())) continue;
      any = true;
      ::kill(pid_t(std::stol(name)), SIGKILL);
    }
    if (!any) return;
    while (::waitpid(-1, nullptr, WNOHANG) > 0) {
    }
    ::usleep(20000);
    while (::waitpid(-1, nullptr, WNOHANG) > 0) {
    }
  }
}

// Removes a folder that the main thread may still be writing into (it runs until _Exit): one
// remove_all that lists the folder before the main thread adds a file fails with "not empty" and
// left the folder behind (seen in CI under load). The folder is first renamed away, so the main
// thread's later writes by path fail instead of landing in it, then removed until it is gone
// under both names (a create_directories of a subfolder could bring the old name back).
void remove_while_written(const fs::path& path) {
  std::error_code ec;
  const fs::path doomed = path.string() + ".removing";
  fs::rename(path, doomed, ec);
  for (int attempt = 0; attempt < 200; ++attempt) {
    fs::remove_all(doomed, ec);
    fs::remove_all(path, ec);
    if (!fs::exists(fs::symlink_status(doomed, ec)) && !fs::exists(fs::symlink_status(path, ec))) return;
    ::usleep(1000);
  }
}

}  // namespace

bool interrupted() { return g_interrupted; }

void end_children() {
  {
    std::lock_guard<std::mutex> lock(registry_mutex());
    for (const int pgid : child_groups()) ::kill(-pgid, SIGKILL);
  }
  kill_children();
}

void install_interrupt_cleanup() {
  // Orphaned descendants (an external localizer's setsid'd job) become hallway's children rather
  // than init's, so they can be found and stopped (end_children).
  ::prctl(PR_SET_CHILD_SUBREAPER, 1);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  if (pthread_sigmask(SIG_BLOCK, &set, nullptr) != 0) return;
  std::thread([set] {
    int sig = 0;
    if (sigwait(&set, &sig) != 0) return;
    g_interrupted = true;
    {
      std::lock_guard<std::mutex> lock(registry_mutex());
      for (const int pgid : child_groups()) ::kill(-pgid, SIGKILL);
      for (const auto& p : registry()) remove_while_written(p);
    }
    kill_children();
    std::_Exit(128 + sig);
  }).detach();
}

void add_child_group(int pgid) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  child_groups().insert(pgid);
}

void remove_child_group(int pgid) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  child_groups().erase(pgid);
}

namespace {

// Writes text into file, an IoError naming path (the name the caller gave) when it cannot.
void write_into(const fs::path& file, const std::string& text, const fs::path& path) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw IoError("cannot write " + path.string());
  out << text;
  if (!out.flush()) throw IoError("cannot write " + path.string() + " (disk full?)");
}

// Writes into a file that is not replaced (a pipe, a device, /dev/stdout). Opened without blocking,
// so a FIFO nobody reads is an IoError at once instead of a run that hangs for ever.
void write_into_special(const fs::path& file, const std::string& text, const fs::path& path) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0)
    throw IoError("cannot write " + path.string() + ": " +
                  (errno == ENXIO ? std::string("a pipe that nobody reads") : std::strerror(errno)));
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);  // now a reader exists: write it all
  std::size_t at = 0;
  while (at < text.size()) {
    const ssize_t n = ::write(fd, text.data() + at, text.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      throw IoError("cannot write " + path.string() + ": " + why);
    }
    at += std::size_t(n);
  }
  ::close(fd);
}

// The .NAME.partial-PID-K file a write goes through: listed for the interrupt cleanup while it
// exists, and removed at the end of the write unless it was renamed into place.
class PartialFile {
 public:
  explicit PartialFile(fs::path path) : path_(std::move(path)) {
    std::lock_guard<std::mutex> lock(registry_mutex());
    registry().insert(path_);
  }
  ~PartialFile() {
    std::error_code ec;
    fs::remove(path_, ec);  // nothing there once renamed
    std::lock_guard<std::mutex> lock(registry_mutex());
    registry().erase(path_);
  }
  PartialFile(const PartialFile&) = delete;
  PartialFile& operator=(const PartialFile&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace

void write_text_file(const fs::path& path, const std::string& text) {
  std::error_code ec;
  // A symbolic link keeps pointing where it did: the file it names is the one replaced.
  fs::path target = path;
  if (fs::is_symlink(fs::symlink_status(path, ec))) {
    const fs::path resolved = fs::weakly_canonical(path, ec);
    if (!ec) target = resolved;
  }
  const fs::file_status status = fs::status(target, ec);
  if (fs::is_directory(status)) throw IoError("cannot write " + path.string() + ": it is a folder");
  if (fs::exists(status) && !fs::is_regular_file(status)) {  // /dev/stdout, a FIFO: not replaceable
    write_into_special(target, text, path);
    return;
  }
  // A file that may not be written is not replaced either (the rename alone would allow it).
  if (fs::exists(status) && ::access(target.c_str(), W_OK) != 0)
    throw IoError("cannot write " + path.string() + ": " + std::strerror(errno));
  static std::atomic<unsigned> counter{0};
  const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  remove_stale(parent, target.filename().string(), kPartialInfix);
  const PartialFile partial(parent / ("." + target.filename().string() + kPartialInfix + std::to_string(::getpid()) +
                                      "-" + std::to_string(counter++)));
  write_into(partial.path(), text, path);
  try {
    if (fs::exists(status)) fs::permissions(partial.path(), status.permissions());  // a replaced file keeps its mode
    fs::rename(partial.path(), target);
  } catch (const fs::filesystem_error& e) {
    throw IoError("cannot write " + path.string() + ": " + e.code().message());
  }
}

ScratchDir::ScratchDir(const std::string& prefix) {
  std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
  if (!mkdtemp(pattern.data()))
    throw IoError("cannot create a temporary folder " + pattern + ": " + std::strerror(errno));
  path_ = pattern;
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace hallway::harness

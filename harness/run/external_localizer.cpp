#include "harness/run/external_localizer.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

#include "config/option_values.h"
#include "harness/formats/carmen_log.h"
#include "harness/formats/staged_dir.h"
#include "harness/run/stopwatch.h"
#include "localizer/variants.h"

namespace hallway::harness {

namespace {

constexpr std::size_t kMaxAnswerBytes = 4096;  // one pose line; more without a newline is malformed

int remaining_ms(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return int(std::max<long long>(0, std::min<long long>(left, 1 << 30)));
}

Clock::time_point deadline_after(double seconds) {
  return Clock::now() + std::chrono::microseconds(static_cast<long long>(seconds * 1e6));
}

std::string pose_text(const localizer::Pose2& p) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g", p.x, p.y, p.theta);
  return buf;
}

}  // namespace

// The child: /bin/sh -c COMMAND in its own process group, stdin and stdout one end of a socket pair
// (a socket, so that a write to a child that died fails with EPIPE instead of raising SIGPIPE in
// hallway: send(MSG_NOSIGNAL)). stderr is hallway's, so the child's own messages reach the user.
class ExternalLocalizer::Process {
 public:
  explicit Process(const std::string& command) {
    int sv[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
      throw ExternalFailure(std::string("cannot create the pipe: ") + std::strerror(errno));
    pid_ = fork();
    if (pid_ < 0) {
      close(sv[0]);
      close(sv[1]);
      throw ExternalFailure(std::string("cannot start the process: ") + std::strerror(errno));
    }
    if (pid_ == 0) {  // the child: async-signal-safe calls only until exec
      setpgid(0, 0);
      // hallway blocks SIGINT and SIGTERM for its watcher thread (staged_dir.h); a child would
      // inherit the mask through exec, and its own children could then not be stopped by either.
      sigset_t none;
      sigemptyset(&none);
      sigprocmask(SIG_SETMASK, &none, nullptr);
      dup2(sv[1], 0);
      dup2(sv[1], 1);
      execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    setpgid(pid_, pid_);  // also here, so the group exists before any kill below
    add_child_group(pid_);
    close(sv[1]);
    fd_ = sv[0];
    fcntl(fd_, F_SETFL, fcntl(fd_, F_GETFL) | O_NONBLOCK);
  }

  // The whole group goes, also after a clean `end`: a child's own children (a script's background
  // job, a grandchild) would otherwise outlive the run. The group's id is not reused while any of
  // its members lives, so the kill reaches only this child's descendants.
  ~Process() {
    if (fd_ >= 0) close(fd_);
    if (pid_ <= 0) return;
    kill(-pid_, SIGKILL);
    if (!reaped_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    remove_child_group(pid_);
  }

  // "" when sent, else why not.
  std::string send(const std::string& text, Clock::time_point deadline) {
    std::size_t at = 0;
    while (at < text.size()) {
      const ssize_t n = ::send(fd_, text.data() + at, text.size() - at, MSG_NOSIGNAL);
      if (n > 0) {
        at += std::size_t(n);
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
        pollfd p{fd_, POLLOUT, 0};
        if (poll(&p, 1, remaining_ms(deadline)) == 0) return "did not read its input within the timeout";
        continue;
      }
      // A child that has exited closed the socket both ways: whether the write or the read meets
      // that first is timing, so both say the same (the read's words) when nothing is left to read.
      char c = 0;
      if ((errno == EPIPE || errno == ECONNRESET) && buffer_.empty() &&
          ::recv(fd_, &c, 1, MSG_PEEK | MSG_DONTWAIT) == 0)
        return "closed its output before answering (" + exit_text() + ")";
      return "stopped reading its input (" + exit_text() + ")";
    }
    return "";
  }

  // One line without its newline; why not in `why` (then the return is empty).
  std::string read_line(Clock::time_point deadline, std::string& why) {
    while (true) {
      const std::size_t nl = buffer_.find('\n');
      if (nl != std::string::npos) {
        std::string line = buffer_.substr(0, nl);
        buffer_.erase(0, nl + 1);
        return line;
      }
      if (buffer_.size() > kMaxAnswerBytes) {
        why = "answered a line longer than " + std::to_string(kMaxAnswerBytes) + " bytes";
        return "";
      }
      pollfd p{fd_, POLLIN, 0};
      const int ready = poll(&p, 1, remaining_ms(deadline));
      if (ready < 0 && errno == EINTR) continue;
      if (ready == 0) {
        why = "gave no answer within the timeout";
        return "";
      }
      char chunk[4096];
      const ssize_t n = read(fd_, chunk, sizeof chunk);
      if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
      if (n <= 0) {
        why = "closed its output before answering (" + exit_text() + ")";
        return "";
      }
      buffer_.append(chunk, std::size_t(n));
    }
  }

  // Closes the child's input and waits for it to exit; "" on status 0.
  std::string finish(Clock::time_point deadline) {
    shutdown(fd_, SHUT_WR);
    while (true) {
      int status = 0;
      const pid_t r = waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        reaped_ = true;
        status_ = status;
        return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? "" : "ended with " + exit_text();
      }
      if (remaining_ms(deadline) == 0) return "did not exit within the timeout after `end`";
      usleep(2000);
    }
  }

 private:
  // How the child ended, waiting briefly for it if it is ending.
  std::string exit_text() {
    for (int i = 0; i < 250 && !reaped_; ++i) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        reaped_ = true;
        status_ = status;
      } else {
        usleep(2000);
      }
    }
    if (!reaped_) return "still running";
    if (WIFSIGNALED(status_)) return std::string("killed by signal ") + std::to_string(WTERMSIG(status_));
    const int code = WEXITSTATUS(status_);
    return "exit status " + std::to_string(code) + (code == 127 ? ": command not found?" : "");
  }

  pid_t pid_ = -1;
  int fd_ = -1;
  bool reaped_ = false;
  int status_ = 0;
  std::string buffer_;
};

const ExternalSpec* ExternalLocalizers::find(const std::string& name) const {
  for (const auto& s : specs)
    if (s.name == name) return &s;
  return nullptr;
}

std::string external_name_problem(const std::string& name) {
  bool valid = !name.empty() && name.size() <= 40 && std::islower(static_cast<unsigned char>(name[0]));
  for (const char c : name)
    valid = valid && (std::islower(static_cast<unsigned char>(c)) || std::isdigit(c) || c == '_');
  if (!valid)
    return "expected a name of lower-case letters, digits and _ (at most 40, starting with a letter), got '" + name +
           "'";
  if (localizer::is_variant_name(name) || name == "ground_truth")
    return "'" + name + "' is a built-in variant; give the external one its own name";
  return "";
}

ExternalSpec parse_external(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) throw config::UsageError("option --external: expected NAME=COMMAND, got '" + text + "'");
  const std::string name = text.substr(0, eq), command = text.substr(eq + 1);
  if (const std::string problem = external_name_problem(name); !problem.empty())
    throw config::UsageError("option --external: " + problem);
  if (command.find_first_not_of(" \t") == std::string::npos)
    throw config::UsageError("option --external " + name + ": the COMMAND is empty");
  return {name, command};
}

ExternalLocalizer::ExternalLocalizer(const ExternalSpec& spec, const ExternalLocalizers& setup)
    : spec_(spec), setup_(setup) {}

ExternalLocalizer::~ExternalLocalizer() = default;

void ExternalLocalizer::fail(const std::string& what) const {
  throw ExternalFailure("external localizer " + spec_.name + " (" + spec_.command + ") " + what);
}

void ExternalLocalizer::start(const std::string& start_line, const localizer::Pose2& odom) {
  try {
    process_ = std::make_unique<Process>(spec_.command);
  } catch (const ExternalFailure& e) {
    fail(e.what());
  }
  last_odom_ = odom;
  first_scan_ = true;
  scans_ = 0;
  const ExternalSettings& s = setup_.settings;
  std::string header = "hallway-external " + std::to_string(s.protocol) + "\nmap " +
                       std::filesystem::absolute(setup_.map_yaml).string() + "\n" + start_line + "\n";
  write_carmen_odom_line(header, odom, 0.0);  // the odometry at the start pose
  // Version 1 has no answer at the start, so a client that fails there shows it at scan 0 (or at
  // the end): the header goes with scan 0's lines, and where a failure is reported is not timing.
  if (s.protocol < 2) {
    pending_ = header;
    return;
  }
  if (const std::string why = process_->send(header, deadline_after(s.timeout_s)); !why.empty())
    fail(why + " at the start");
  // Version 2: the start-up (a map to load, a likelihood field to build) has its own timeout, and
  // its time is the variant's startup_wall_s, not its first pose's.
  std::string why;
  const std::string answer = process_->read_line(deadline_after(s.startup_timeout_s), why);
  if (why.rfind("gave no answer", 0) == 0) {
    std::ostringstream limit;
    limit << s.startup_timeout_s;
    fail("was not ready within the start-up timeout (" + limit.str() + " s, --external-startup-timeout-s)");
  }
  if (!why.empty()) fail(why + " at the start");
  if (answer != "ready" && answer != "ready\r")
    fail("answered '" + answer.substr(0, 200) + "' at the start; expected 'ready' (protocol 2)");
}

namespace {

// A number of an answer: the whole word, finite.
bool parse_finite(const std::string& word, double& out) {
  const char* begin = word.c_str();
  char* end = nullptr;
  out = std::strtod(begin, &end);
  return end == begin + word.size() && !word.empty() && std::isfinite(out);
}

// Why the upper triangle c (XX XY XT YY YT TT) is not a covariance ("" when it is): symmetric
// positive semi-definite, up to rounding.
std::string covariance_problem(const Eigen::Matrix3d& c) {
  if (c(0, 0) < 0.0 || c(1, 1) < 0.0 || c(2, 2) < 0.0) return "has a negative variance";
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c, Eigen::EigenvaluesOnly);
  const double scale = std::max(1e-12, c.cwiseAbs().maxCoeff());
  return eig.eigenvalues().minCoeff() < -1e-9 * scale ? "is not positive semi-definite" : "";
}

}  // namespace

// "X Y THETA" in both versions; version 2 may add the state and then the covariance (docs/
// external-protocol.md). The state is the variant's TrackState: `lost` counts as lost in the
// tracking and kidnap figures exactly as a built-in variant's.
localizer::Estimate ExternalLocalizer::parse_answer(const std::string& answer) const {
  std::istringstream in(answer);
  std::vector<std::string> w;
  for (std::string word; in >> word;) w.push_back(word);
  const bool v2 = setup_.settings.protocol >= 2;
  const auto bad = [&](const std::string& why) {
    fail("answered '" + answer.substr(0, 200) + "' at scan " + std::to_string(scans_) + "; " + why +
         (v2 ? "expected one line 'X Y THETA [tracking|lost [XX XY XT YY YT TT]]'" : "expected one line 'X Y THETA'") +
         " (m within ±1e6, m within ±1e6, rad within ±1e4)");
  };
  localizer::Estimate e;
  if (!(w.size() == 3 || (v2 && (w.size() == 4 || w.size() == 10))) || !parse_finite(w[0], e.pose.x) ||
      !parse_finite(w[1], e.pose.y) || !parse_finite(w[2], e.pose.theta) ||
      !(std::abs(e.pose.x) <= kMaxLogPositionM && std::abs(e.pose.y) <= kMaxLogPositionM) ||
      !(std::abs(e.pose.theta) <= kMaxLogHeadingRad))
    bad("");
  e.pose.theta = localizer::wrap_angle(e.pose.theta);
  if (w.size() >= 4) {
    if (w[3] != "tracking" && w[3] != "lost") bad("the state is '" + w[3].substr(0, 40) + "'; ");
    e.state = w[3] == "lost" ? localizer::TrackState::kLost : localizer::TrackState::kTracking;
  }
  if (w.size() == 10) {
    double c[6];
    for (int k = 0; k < 6; ++k)
      if (!parse_finite(w[4 + std::size_t(k)], c[k]))
        bad("covariance entry " + std::to_string(k + 1) + " is not a finite number; ");
    Eigen::Matrix3d m;
    m << c[0], c[1], c[2], c[1], c[3], c[4], c[2], c[4], c[5];
    if (const std::string problem = covariance_problem(m); !problem.empty()) bad("the covariance " + problem + "; ");
    e.covariance = m;
  }
  return e;
}

void ExternalLocalizer::reset(const localizer::Pose2& T_map_base, const localizer::Pose2& odom) {
  start("start " + pose_text(T_map_base), odom);
}

void ExternalLocalizer::reset_unknown(const localizer::Pose2& odom) { start("start unknown", odom); }

localizer::Estimate ExternalLocalizer::update(const localizer::LaserScan& scan, const localizer::Pose2& odom) {
  if (!process_) fail("was given a scan before it was started");
  // tv and rv of the ODOM line as in sensors.clf; 0 at the first scan.
  const OdomVelocity v =
      first_scan_ ? OdomVelocity{} : odometry_velocity(last_odom_, last_stamp_s_, odom, scan.stamp_s);
  std::string lines = std::move(pending_);
  pending_.clear();
  write_carmen_odom_line(lines, odom, scan.stamp_s, v.tv_mps, v.rv_radps);
  write_carmen_robotlaser1_line(lines, scan, odom);
  const auto deadline = deadline_after(setup_.settings.timeout_s);
  if (const std::string why = process_->send(lines, deadline); !why.empty())
    fail(why + " at scan " + std::to_string(scans_));
  std::string why;
  const std::string answer = process_->read_line(deadline, why);
  if (!why.empty()) fail(why + " at scan " + std::to_string(scans_));
  const localizer::Estimate e = parse_answer(answer);
  last_odom_ = odom;
  last_stamp_s_ = scan.stamp_s;
  first_scan_ = false;
  ++scans_;
  return e;
}

void ExternalLocalizer::finish() {
  if (!process_) return;
  const auto deadline = deadline_after(setup_.settings.timeout_s);
  if (const std::string why = process_->send(pending_ + "end\n", deadline); !why.empty()) fail(why + " at the end");
  pending_.clear();
  if (const std::string why = process_->finish(deadline); !why.empty()) fail(why);
  process_.reset();
}

}  // namespace hallway::harness

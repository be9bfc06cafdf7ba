// --external NAME=COMMAND (docs/external-protocol.md): the example client tracks as well as the
// variant it wraps, and a child that crashes, hangs, answers garbage or does not exist fails its
// own variant only, with a message naming it, exit 1; bad --external options are exit 2.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>

#include "cli_support.h"
#include "short_scenario.h"
#include "test_support.h"

namespace hallway {
namespace {

namespace fs = std::filesystem;

// The short scenario (short_scenario.h) with two seeds.
std::string short_run(const test::TempDir& dir) { return test::short_scenario(dir, "short", "seeds: 2\n"); }

// variants.<name>.rmse_translation_m of a metrics.json (-1 when absent).
double rmse_of(const std::string& metrics, const std::string& name) {
  const std::regex re("\"" + name + "\": \\{\\s*\"rmse_translation_m\": ([0-9.e-]+)");
  std::smatch m;
  return std::regex_search(metrics, m, re) ? std::stod(m[1]) : -1.0;
}

}  // namespace

TEST_CASE("the example external localizer tracks as well as the csm it wraps", "[external]") {
  test::TempDir dir("external_ok");
  const auto [code, err] = test::cli({"run", short_run(dir), "--out", dir.file("out"), "--no-figures", "--variants",
                                      "csm", "--external", std::string("ext_csm=") + HALLWAY_EXTERNAL_CSM});
  INFO(err);
  REQUIRE(code == 0);
  const std::string metrics = test::read_file(dir.file("out/short/metrics.json"));
  const double csm = rmse_of(metrics, "csm"), ext = rmse_of(metrics, "ext_csm");
  INFO(metrics.substr(0, 2000));
  REQUIRE(csm > 0.0);
  REQUIRE(ext > 0.0);
  // The same matcher with the defaults, fed through CARMEN lines (ranges rounded to 1 mm).
  CHECK(std::abs(ext - csm) <= 0.2 * csm + 0.002);
  CHECK(fs::exists(dir.file("out/short/ext_csm.tum")));
  CHECK_THAT(test::read_file(dir.file("out/short/per_scan.csv")), Catch::Contains("ext_csm"));
  CHECK_THAT(metrics, !Catch::Contains("external_failures"));
}

TEST_CASE("an external localizer that crashes hangs answers garbage or is missing fails only its own variant",
          "[external]") {
  test::TempDir dir("external_bad");
  const std::string garbage = "while read l; do case $l in ROBOTLASER1*) echo 1 2 nope;; esac; done";
  // Finite but absurd: 1e308 overflowed the cell indices the scoring forms.
  const std::string far = "while read l; do case $l in ROBOTLASER1*) echo 1e308 -1e308 1e308;; esac; done";
  // Reads the four header lines and scan 0's ODOM and ROBOTLASER1, answers scan 0, then exits: scan 1
  // fails whether hallway's write meets the closed socket or its read meets the end of the output.
  // (Answering before scan 0 was read raced hallway's first write: "at scan 0" or "at scan 1".)
  const std::string early = "read a; read b; read c; read d; read e; read f; echo 1 2 3; exit 0";
  // The scratch folders go to a temp folder of this test's own, so 'none left behind' is exact even
  // while other tests run beside this one.
  const fs::path tmp = dir.file("tmp");
  fs::create_directories(tmp);
  const char* old_tmpdir = std::getenv("TMPDIR");
  const std::string saved = old_tmpdir ? old_tmpdir : "";
  ::setenv("TMPDIR", tmp.c_str(), 1);
  // The hanging one writes its pid and sleeps far beyond the test's time: the run returns only if
  // hallway gives up on it, and it is gone afterwards only if hallway killed and reaped it.
  const std::string pid_file = dir.file("hang.pid");
  const auto [code, err] = test::cli({"run",
                                      short_run(dir),
                                      "--out",
                                      dir.file("out"),
                                      "--no-figures",
                                      "--variants",
                                      "csm",
                                      "--external-timeout-s",
                                      "0.5",
                                      "--external",
                                      "crash=exit 3",
                                      "--external",
                                      "hang=echo $$ > " + pid_file + "; exec sleep 100000",
                                      "--external",
                                      "garbage=" + garbage,
                                      "--external",
                                      "far=" + far,
                                      "--external",
                                      "missing=/no/such/program",
                                      "--external",
                                      "early=" + early,
                                      "--junit",
                                      dir.file("junit.xml")});
  if (old_tmpdir)
    ::setenv("TMPDIR", saved.c_str(), 1);
  else
    ::unsetenv("TMPDIR");
  INFO(err);
  CHECK(code == 1);
  const long hang_pid = std::stol(test::read_file(pid_file));
  REQUIRE(hang_pid > 1);
  CHECK(::kill(pid_t(hang_pid), 0) == -1);  // killed and reaped, not left sleeping
  CHECK(errno == ESRCH);
  const std::string metrics = test::read_file(dir.file("out/short/metrics.json"));
  CHECK(rmse_of(metrics, "csm") > 0.0);  // the built-in variant finished
  CHECK_THAT(metrics, Catch::Contains("\"external_failures\"") && Catch::Contains("\"passed\": false"));
  CHECK_THAT(metrics, Catch::Contains("external localizer crash (exit 3) closed its output before answering "
                                      "(exit status 3) at scan 0"));
  CHECK_THAT(metrics,
             Catch::Contains("external localizer hang (echo") && Catch::Contains("gave no answer within the timeout"));
  CHECK_THAT(metrics, Catch::Contains("answered '1 2 nope' at scan 0; expected one line 'X Y THETA'"));
  CHECK_THAT(metrics, Catch::Contains("answered '1e308 -1e308 1e308' at scan 0"));
  CHECK_THAT(metrics, Catch::Contains("exit status 127: command not found?"));
  CHECK_THAT(metrics, Catch::Contains("external localizer early") && Catch::Contains("at scan 1"));
  for (const char* name : {"crash", "hang", "garbage", "far", "missing", "early"}) {
    INFO(name);
    CHECK(rmse_of(metrics, name) < 0.0);  // left out of the scores
    CHECK_THAT(test::read_file(dir.file("junit.xml")), Catch::Contains(std::string(name) + " external localizer ran"));
  }
  CHECK(fs::is_empty(tmp));  // no scratch folder was left behind
}

TEST_CASE("bad external options are exit 2 naming the option and write nothing", "[external][cli]") {
  test::TempDir dir("external_args");
  const std::string sc = short_run(dir);
  for (const auto& [value, says] :
       std::vector<std::pair<std::string, std::string>>{{"csm=cat", "is a built-in variant"},
                                                        {"Ext=cat", "lower-case letters"},
                                                        {"9=cat", "starting with a letter"},
                                                        {"ext=", "the COMMAND is empty"},
                                                        {"noequals", "expected NAME=COMMAND"}}) {
    INFO(value);
    const auto [code, err] = test::cli({"run", sc, "--out", dir.file("out"), "--external", value});
    CHECK(code == 2);
    CHECK_THAT(err, Catch::Contains("option --external") && Catch::Contains(says));
  }
  const auto [code, err] =
      test::cli({"run", sc, "--out", dir.file("out"), "--external", "a=cat", "--external", "a=cat"});
  CHECK(code == 2);
  CHECK_THAT(err, Catch::Contains("given twice"));
  CHECK(test::cli({"run", sc, "--out", dir.file("out"), "--external-timeout-s", "0"}).first == 2);
  CHECK_FALSE(fs::exists(dir.file("out")));
}

}  // namespace hallway

namespace hallway {
namespace {

// Whether pid is a process that still runs (a zombie waiting for its reaper does not).
bool running(pid_t pid) {
  if (::kill(pid, 0) != 0) return false;
  const std::string stat = test::read_file("/proc/" + std::to_string(pid) + "/stat");
  const std::size_t paren = stat.rfind(')');
  return paren != std::string::npos && paren + 2 < stat.size() && stat[paren + 2] != 'Z';
}

// The pid the child wrote to file, waiting up to 30 s for it; 0 when none came.
pid_t pid_in(const std::string& file) {
  for (int i = 0; i < 1500; ++i) {
    std::error_code ec;
    if (fs::file_size(file, ec) > 0 && !ec) {
      const std::string text = test::read_file(file);
      if (text.find('\n') != std::string::npos) return pid_t(std::stol(text));
    }
    ::usleep(20000);
  }
  return 0;
}

bool gone_within_2s(pid_t pid) {
  for (int i = 0; i < 100 && running(pid); ++i) ::usleep(20000);
  return !running(pid);
}

}  // namespace

TEST_CASE("an external's descendants die with it: after end, and when hallway is interrupted", "[external]") {
  test::TempDir dir("external_group");
  // A client whose shell leaves a background job (a grandchild of hallway) and then answers.
  const std::string pid_file = dir.file("grandchild.pid");
  const std::string client = "sleep 300 & echo $! > " + pid_file + "; exec " + HALLWAY_EXTERNAL_CSM;
  const auto [code, err] = test::cli({"run", test::short_scenario(dir, "group"), "--out", dir.file("out"),
                                      "--no-figures", "--variants", "odometry", "--external", "ext=" + client});
  INFO(err);
  CHECK(code == 0);
  const pid_t after_end = pid_in(pid_file);
  REQUIRE(after_end > 0);
  CHECK(gone_within_2s(after_end));

  // The hallway binary (its main: a subreaper that ends its children) with a client whose job
  // left the process group (setsid): gone after the run, and after SIGINT to hallway while the
  // client never answers under a long timeout.
  for (const bool interrupt : {false, true}) {
    INFO("interrupt " << interrupt);
    fs::remove(pid_file);
    const std::string job = "setsid sleep 300 & echo $! > " + pid_file + "; ";
    const std::string external =
        "ext=" + job + (interrupt ? std::string("sleep 300") : std::string("exec ") + HALLWAY_EXTERNAL_CSM);
    const pid_t run = ::fork();
    if (run == 0) {
      if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr)) ::_exit(126);
      const std::string binary = HALLWAY_BINARY, scenario = test::short_scenario(dir, "group2");
      const std::string out = dir.file("out2");
      ::execl(binary.c_str(), binary.c_str(), "run", scenario.c_str(), "--out", out.c_str(), "--no-figures",
              "--variants", "odometry", "--external", external.c_str(), "--external-timeout-s", "300",
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    REQUIRE(run > 0);
    const pid_t grandchild = pid_in(pid_file);
    REQUIRE(grandchild > 0);
    if (interrupt) ::kill(run, SIGINT);
    int status = 0;
    REQUIRE(::waitpid(run, &status, 0) == run);
    CHECK((WIFEXITED(status) && WEXITSTATUS(status) == (interrupt ? 130 : 0)));
    CHECK(gone_within_2s(grandchild));
  }
}

}  // namespace hallway

// Output folders and files (harness/formats/staged_dir.h): interrupted runs leave nothing, stale staging
// folders of dead runs are removed, a folder that hallway did not write is never replaced, and a single
// file is written whole or not at all.
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "cli_support.h"
#include "harness/formats/staged_dir.h"
#include "harness/formats/trajectory_io.h"
#include "short_scenario.h"
#include "test_support.h"

using namespace hallway;
namespace fs = std::filesystem;

namespace {

bool any_staging(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename().string().find(".staging-") != std::string::npos) return true;
  return false;
}

// Starts the hallway binary with args (stdout/stderr to /dev/null); returns its pid.
pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    static const std::string binary = HALLWAY_BINARY;
    argv.push_back(const_cast<char*>(binary.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr)) ::_exit(126);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

}  // namespace

TEST_CASE("SIGINT and SIGTERM remove the staging folder and exit 130 and 143", "[outputs]") {
  // Each signal three times, the first sent the moment the staging folder appears (while the run
  // still writes its first files into it: the race a single remove_all lost under CI's load).
  for (const int sig : {SIGINT, SIGTERM, SIGINT, SIGTERM, SIGINT, SIGTERM}) {
    test::TempDir out("interrupt");
    const pid_t pid = spawn({"run", test::source_path("scenarios/corridor70.yaml"), "--out", out.path().string(),
                             "--no-figures", "--seeds", "1"});
    REQUIRE(pid > 0);
    // Wait until the run has its staging folder (it simulates for several seconds after that).
    const auto t0 = std::chrono::steady_clock::now();
    while (!any_staging(out.path()) && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30))
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    REQUIRE(any_staging(out.path()));
    ::kill(pid, sig);
    int status = 0;
    REQUIRE(::waitpid(pid, &status, 0) == pid);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 128 + sig);
    CHECK_FALSE(any_staging(out.path()));
    CHECK_FALSE(fs::exists(out.path() / "corridor70"));
  }
}

TEST_CASE("a stale staging folder of a dead run is removed, a live one's is kept", "[outputs]") {
  test::TempDir out("stale");
  // PID 4194303 is above Linux's default pid_max of 4194304 - 1 only when pid_max is raised; a
  // process that exited is as good: our own child, reaped.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  const fs::path dead = out.path() / (".corridor70_bare.staging-" + std::to_string(child));
  const fs::path live = out.path() / (".corridor70_bare.staging-" + std::to_string(::getppid()));
  fs::create_directories(dead);
  fs::create_directories(live);
  const auto [code, err] = test::cli({"run", test::source_path("scenarios/corridor70_bare.yaml"), "--out",
                                      out.path().string(), "--no-figures", "--seeds", "1", "--variants", "odometry"});
  INFO(err);
  CHECK(code == 0);
  CHECK_FALSE(fs::exists(dead));
  CHECK(fs::exists(live));
  CHECK(fs::exists(out.path() / "corridor70_bare" / ".hallway-results"));
}

TEST_CASE("a folder hallway did not write is not replaced: exit 2 naming it, nothing touched", "[outputs]") {
  test::TempDir out("foreign");
  const fs::path mine = out.path() / "corridor70_bare";
  fs::create_directories(mine);
  test::write_file((mine / "notes.txt").string(), "my notes\n");
  const std::vector<std::string> args{"run",
                                      test::source_path("scenarios/corridor70_bare.yaml"),
                                      "--out",
                                      out.path().string(),
                                      "--no-figures",
                                      "--seeds",
                                      "1",
                                      "--variants",
                                      "odometry"};
  auto [code, err] = test::cli(args);
  CHECK(code == 2);
  CHECK(err.find(mine.string()) != std::string::npos);
  CHECK(err.find("not a hallway results folder") != std::string::npos);
  CHECK(test::read_file((mine / "notes.txt").string()) == "my notes\n");
  CHECK_FALSE(any_staging(out.path()));
  // A file in the way is refused the same way.
  fs::remove_all(mine);
  test::write_file(mine.string(), "a file\n");
  std::tie(code, err) = test::cli(args);
  CHECK(code == 2);
  CHECK(test::read_file(mine.string()) == "a file\n");
  // A folder whose metrics.json looks like ours but that has no marker is the user's.
  fs::remove(mine);
  fs::create_directories(mine);
  test::write_file((mine / "metrics.json").string(), "my \"variants\" and whether they \"passed\"\n");
  test::write_file((mine / "data.csv").string(), "1,2\n");
  std::tie(code, err) = test::cli(args);
  CHECK(code == 2);
  CHECK(test::read_file((mine / "data.csv").string()) == "1,2\n");
  // ... and figures does not draw into it (a user's trajectory.png stays).
  test::write_file((mine / "trajectory.png").string(), "my figure\n");
  std::tie(code, err) = test::cli({"figures", mine.string()});
  CHECK(code == 2);
  CHECK(err.find("not a hallway results folder") != std::string::npos);
  CHECK(test::read_file((mine / "trajectory.png").string()) == "my figure\n");
  // Our own results folder is replaced.
  fs::remove_all(mine);
  CHECK(test::cli(args).first == 0);
  CHECK(test::cli(args).first == 0);
  CHECK(fs::exists(mine / "metrics.json"));
}

TEST_CASE("an --out that cannot be written is exit 3 (I/O), not 2 (bad input), and leaves nothing", "[outputs]") {
  test::TempDir out("io");
  const fs::path file = out.path() / "a_file";
  test::write_file(file.string(), "not a folder\n");
  const auto [code, err] =
      test::cli({"run", test::source_path("scenarios/corridor70_bare.yaml"), "--out", (file / "results").string(),
                 "--no-figures", "--seeds", "1", "--variants", "odometry"});
  CHECK(code == 3);
  CHECK(err.find("I/O failure") != std::string::npos);
  CHECK(err.find(file.string()) != std::string::npos);
  CHECK(test::read_file(file.string()) == "not a folder\n");
  CHECK_FALSE(any_staging(out.path()));
}

TEST_CASE("a write that fails for lack of space is an IoError naming the file", "[outputs]") {
  if (!fs::exists("/dev/full")) return;  // Linux only
  CHECK_THROWS_AS(harness::write_text_file("/dev/full", std::string(1 << 16, 'x')), harness::IoError);
  CHECK_THROWS_WITH(harness::write_text_file("/dev/full", std::string(1 << 16, 'x')), Catch::Contains("/dev/full"));
}

TEST_CASE("a single file is written whole or not at all: a write cut short keeps the old file, no partial",
          "[outputs]") {
  test::TempDir out("whole");
  const fs::path file = out.path() / "sweep.json";
  test::write_file(file.string(), "old\n");
  // The child may write at most 4 KiB per file (RLIMIT_FSIZE; SIGXFSZ ignored, so the write fails
  // with EFBIG as on a full disk); it reports 0 when the IoError names the file.
  const pid_t child = ::fork();
  if (child == 0) {
    const rlimit limit{4096, 4096};
    ::signal(SIGXFSZ, SIG_IGN);
    if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(3);
    try {
      harness::write_text_file(file, std::string(1 << 16, 'x'));
    } catch (const harness::IoError& e) {
      ::_exit(std::string(e.what()).find(file.string()) != std::string::npos ? 0 : 1);
    }
    ::_exit(2);
  }
  int status = -1;
  ::waitpid(child, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(test::read_file(file.string()) == "old\n");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(out.path())) names.push_back(e.path().filename().string());
  CHECK(names == std::vector<std::string>{"sweep.json"});

  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write);  // 0600: kept by the rename
  harness::write_text_file(file, "new\n");
  CHECK(test::read_file(file.string()) == "new\n");
  CHECK((fs::status(file).permissions() & fs::perms::all) == (fs::perms::owner_read | fs::perms::owner_write));
  CHECK_THROWS_WITH(harness::write_text_file(out.path(), "x"), Catch::Contains("it is a folder"));
  if (::geteuid() != 0) {  // root may write any file: the refusal is only seen by other users
    fs::permissions(file, fs::perms::owner_read);
    CHECK_THROWS_WITH(harness::write_text_file(file, "newer\n"), Catch::Contains(file.string()));
    CHECK(test::read_file(file.string()) == "new\n");
    fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write);
  }
}

TEST_CASE("a single file's partial copy of a dead process goes with the next write, a live one's stays, links stay",
          "[outputs]") {
  test::TempDir out("partial");
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  const fs::path dead = out.path() / (".junit.xml.partial-" + std::to_string(child) + "-0");
  const fs::path live = out.path() / (".junit.xml.partial-" + std::to_string(::getppid()) + "-0");
  const fs::path other = out.path() / (".other.xml.partial-" + std::to_string(child) + "-0");
  for (const auto& p : {dead, live, other}) test::write_file(p.string(), "half");
  harness::write_text_file(out.path() / "junit.xml", "<testsuites/>\n");
  CHECK_FALSE(fs::exists(dead));
  CHECK(fs::exists(live));
  CHECK(fs::exists(other));

  const fs::path link = out.path() / "latest.xml";
  fs::create_symlink("junit.xml", link);
  harness::write_text_file(link, "<testsuites></testsuites>\n");
  CHECK(fs::is_symlink(link));
  CHECK(test::read_file((out.path() / "junit.xml").string()) == "<testsuites></testsuites>\n");
}

TEST_CASE("the readers of per_scan.csv, TUM and keyframes.csv name the file, line and column of a bad cell",
          "[outputs][formats]") {
  test::TempDir dir("strict_readers");
  const std::string header =
      "index,stamp_s,csm.x,csm.y,csm.theta,csm.matching_rate,csm.long_straight,csm.env_measure,"
      "csm.env_distance,csm.state\n";
  const std::string good = "0,0.000000,1.0,2.0,0.1,0.9,0,0.1,0.2,tracking\n";
  test::write_file(dir.file("per_scan.csv"), header + good + "1,0.1,1.0,abc,0.1,0.9,0,0.1,0.2,tracking\n");
  CHECK_THROWS_WITH(harness::read_per_scan(dir.file("per_scan.csv")),
                    Catch::Contains("per_scan.csv:3: column 4 (csm.y): expected a number, got 'abc'"));
  test::write_file(dir.file("per_scan.csv"), header + good + "1,0.1,1.0,2.0x,0.1,0.9,0,0.1,0.2,tracking\n");
  CHECK_THROWS_WITH(harness::read_per_scan(dir.file("per_scan.csv")), Catch::Contains("got '2.0x'"));
  test::write_file(dir.file("per_scan.csv"), header + "0,0.0,1.0,2.0,0.1,0.9,0,0.1,tracking\n");
  CHECK_THROWS_WITH(harness::read_per_scan(dir.file("per_scan.csv")),
                    Catch::Contains("per_scan.csv:2: expected 10 cells (the header's), got 9"));
  std::string swapped = header;
  swapped.replace(swapped.find("csm.theta"), 9, "csm.thetq");
  test::write_file(dir.file("per_scan.csv"), swapped + good);
  CHECK_THROWS_WITH(harness::read_per_scan(dir.file("per_scan.csv")),
                    Catch::Contains("column 5 is 'csm.thetq', expected 'csm.theta'"));
  test::write_file(dir.file("per_scan.csv"), header + good + "1,0.1,1.0,2.0,0.1,0.9,0,0.1,0.2,lst\n");
  CHECK_THROWS_WITH(harness::read_per_scan(dir.file("per_scan.csv")),
                    Catch::Contains("per_scan.csv:3: column 10 (csm.state): expected tracking, odometry_suspect, "
                                    "rejected or lost, got 'lst'"));
  test::write_file(dir.file("per_scan.csv"), header + good + "1,0.1,1.0,2.0,0.1,0.9,0,0.1,0.2,lost\n");
  const harness::PerScan table = harness::read_per_scan(dir.file("per_scan.csv"));
  REQUIRE(table.variants == std::vector<std::string>{"csm"});
  CHECK_THAT(table.poses.at("csm").at(0), test::pose_near({1.0, 2.0, 0.1}, 0.0, 0.0));
  CHECK(table.lost.at("csm") == std::vector<std::uint8_t>{0, 1});  // agreement.png's gaps

  std::vector<double> stamps;
  std::vector<localizer::Pose2> poses;
  test::write_file(dir.file("a.tum"), "# t x y z qx qy qz qw\n0.5 1 2 0 0 0 0 1\n0.6 1 2 0 0 0 0 one\n");
  CHECK_THROWS_WITH(harness::read_tum(dir.file("a.tum"), stamps, poses),
                    Catch::Contains("a.tum:3: field 8 is 'one', not a number"));
  test::write_file(dir.file("a.tum"), "0.5 1 2 0 0 0 0 1 9\n");
  CHECK_THROWS_WITH(harness::read_tum(dir.file("a.tum"), stamps, poses),
                    Catch::Contains("a.tum:1: expected 8 numbers (t x y z qx qy qz qw), got 9"));

  test::write_file(dir.file("keyframes.csv"),
                   "keyframe,scan_index,stamp_s,x,y,theta,use\n0,10,1.0,1,2,0.5,map\n1,20,2.0,1,2,nan,score\n");
  CHECK_THROWS_WITH(harness::read_keyframes_csv(dir.file("keyframes.csv")),
                    Catch::Contains("keyframes.csv:3: column 6 (theta): expected a number, got 'nan'"));
}

TEST_CASE("an output that names an input, or lies in a results folder being replaced, is exit 2", "[outputs]") {
  test::TempDir dir("clash");
  const std::string s = test::short_scenario(dir, "s");
  const std::string before = test::read_file(s);
  const std::string out = dir.file("out");
  const std::vector<std::vector<std::string>> clashes = {
      {"run", s, "--out", out, "--junit", s},                        // the scenario itself
      {"run", s, "--out", out, "--junit", out + "/s/metrics.json"},  // inside its results folder
      {"sweep", s, "--set", "seed=1,2", "--out", s},                 // the sweep's own input
      {"sweep", s, "--set", "seed=1,2", "--out", dir.file("t.json"), "--figure", s},
      {"bench", "run", s, "--out", dir.file("x/../s.yaml")},  // the same file, by another name
  };
  for (const auto& args : clashes) {
    INFO(args[0] << " ... " << args[args.size() - 2] << " " << args.back());
    const auto [code, err] = test::cli(args);
    CHECK(code == 2);
    CHECK(err.find("choose another path") != std::string::npos);
    CHECK(test::read_file(s) == before);
  }
  // A scenario kept inside its own earlier results folder would be deleted by the run.
  const fs::path results = fs::path(out) / "kept";
  fs::create_directories(results);
  test::write_file((results / ".hallway-results").string(), "written by hallway\n");
  const std::string inside = (results / "kept.yaml").string();
  test::write_file(inside, before);
  auto [code, err] = test::cli({"run", inside, "--out", out});
  CHECK(code == 2);
  CHECK(err.find("lies inside") != std::string::npos);
  CHECK(fs::exists(inside));
  // A dataset given as "DIR/" has its results in <out>/DIR, not <out>: a --junit in <out> is fine.
  std::tie(code, err) = test::cli({"replay", dir.file("nodata") + "/", "--out", out, "--junit", out + "/j.xml"});
  CHECK(err.find("choose another path") == std::string::npos);
  // A scenario named "...yaml" has the stem "..": no folder of its own.
  const std::string dots = dir.file("...yaml");
  test::write_file(dots, before);
  std::tie(code, err) = test::cli({"run", dots, "--out", dir.file("a/b")});
  CHECK(code == 2);
  CHECK(err.find("names no folder of its own") != std::string::npos);
}

TEST_CASE("a results folder that changes during the run is a lost race, exit 3, never half replaced", "[outputs]") {
  test::TempDir out("race");
  const fs::path target = out.path() / "sc";
  {  // Another run's results appear during this one: replaced whole, the old ones moved aside first.
    harness::StagedDir staged(target);
    harness::write_text_file(staged.path() / "a.txt", "new\n");
    fs::create_directories(target);  // what another process's commit leaves: a marked folder
    test::write_file((target / ".hallway-results").string(), "written by hallway\n");
    test::write_file((target / "b.txt").string(), "other\n");
    staged.commit();
    CHECK(fs::exists(target / "a.txt"));
    CHECK_FALSE(fs::exists(target / "b.txt"));
  }
  {  // A folder that is not ours appears during the run: an IoError (exit 3), the folder untouched.
    harness::StagedDir staged(target);
    fs::remove_all(target);
    fs::create_directories(target);
    test::write_file((target / "mine.txt").string(), "user\n");
    CHECK_THROWS_AS(staged.commit(), harness::IoError);
    CHECK(test::read_file((target / "mine.txt").string()) == "user\n");
  }
  std::size_t leftovers = 0;
  for (const auto& e : fs::directory_iterator(out.path())) leftovers += e.path().filename() != "sc";
  CHECK(leftovers == 0);  // no staging or moved-aside folder stays behind
}

// Properties of SE(2) (localizer/pose2.h), each over 1,000 random cases of a fixed-seed generator:
// the group laws of operator* and inverse, between, transform, and wrap_angle's range (-pi, pi].
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "localizer/pose2.h"
#include "test_support.h"

namespace {

using hallway::localizer::between;
using hallway::localizer::kPi;
using hallway::localizer::Pose2;
using hallway::localizer::wrap_angle;
using hallway::test::pose_near;

constexpr int kCases = 1000;
constexpr double kTol = 1e-9;

// Poses within 50 m of the origin, headings over the whole circle; the seed is fixed, so a failing
// case is the same case on every run (INFO names it).
class PoseSource {
 public:
  explicit PoseSource(unsigned seed) : rng_(seed) {}
  Pose2 pose() { return {xy_(rng_), xy_(rng_), heading_(rng_)}; }
  Eigen::Vector2d point() { return {xy_(rng_), xy_(rng_)}; }
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

 private:
  std::mt19937 rng_;
  std::uniform_real_distribution<double> xy_{-50.0, 50.0};
  std::uniform_real_distribution<double> heading_{-kPi, kPi};
};

bool in_wrapped_range(double a) { return a > -kPi && a <= kPi; }

}  // namespace

TEST_CASE("pose2: a pose composed with its inverse either way is the identity", "[localizer][pose2]") {
  PoseSource src(1);
  for (int i = 0; i < kCases; ++i) {
    const Pose2 p = src.pose();
    INFO("case " << i << ": p = " << Catch::StringMaker<Pose2>::convert(p));
    CHECK_THAT(p * p.inverse(), pose_near(Pose2{}, kTol, kTol));
    CHECK_THAT(p.inverse() * p, pose_near(Pose2{}, kTol, kTol));
    CHECK(in_wrapped_range(p.inverse().theta));
  }
}

TEST_CASE("pose2: the inverse of the inverse is the pose", "[localizer][pose2]") {
  PoseSource src(2);
  for (int i = 0; i < kCases; ++i) {
    const Pose2 p = src.pose();
    INFO("case " << i);
    CHECK_THAT(p.inverse().inverse(), pose_near(p, kTol, kTol));
  }
}

TEST_CASE("pose2: composition is associative", "[localizer][pose2]") {
  PoseSource src(3);
  for (int i = 0; i < kCases; ++i) {
    const Pose2 a = src.pose(), b = src.pose(), c = src.pose();
    INFO("case " << i);
    const Pose2 left = (a * b) * c, right = a * (b * c);
    CHECK_THAT(left, pose_near(right, kTol, kTol));
    CHECK(in_wrapped_range(left.theta));
    CHECK(in_wrapped_range(right.theta));
  }
}

TEST_CASE("pose2: between a and a composed with b is b and a composed with between a and b is b",
          "[localizer][pose2]") {
  PoseSource src(4);
  for (int i = 0; i < kCases; ++i) {
    const Pose2 a = src.pose(), b = src.pose();
    INFO("case " << i);
    CHECK_THAT(between(a, a * b), pose_near(b, kTol, kTol));
    CHECK_THAT(a * between(a, b), pose_near(b, kTol, kTol));
    CHECK_THAT(between(a, a), pose_near(Pose2{}, kTol, kTol));
  }
}

TEST_CASE("pose2: transforming by a composed with b is transforming by b then by a and the inverse undoes it",
          "[localizer][pose2]") {
  PoseSource src(5);
  for (int i = 0; i < kCases; ++i) {
    const Pose2 a = src.pose(), b = src.pose();
    const Eigen::Vector2d v = src.point();
    INFO("case " << i);
    CHECK(((a * b).transform(v) - a.transform(b.transform(v))).norm() <= kTol);
    CHECK((a.inverse().transform(a.transform(v)) - v).norm() <= kTol);
    // The translation is where the pose maps its own origin.
    CHECK((a.transform(Eigen::Vector2d::Zero()) - a.translation()).norm() == 0.0);
  }
}

TEST_CASE(
    "pose2: wrap_angle lands in the range from -pi exclusive to pi inclusive and keeps the direction and is idempotent",
    "[localizer][pose2]") {
  PoseSource src(6);
  for (int i = 0; i < kCases; ++i) {
    // Angles up to 1000 rad (about 160 turns) either way, and exact multiples of pi among them.
    const double a = i % 10 == 0 ? double(i / 10 - 50) * kPi : src.uniform(-1000.0, 1000.0);
    const double w = wrap_angle(a);
    INFO("case " << i << ": a = " << a << ", wrap_angle(a) = " << w);
    CHECK(in_wrapped_range(w));
    CHECK(wrap_angle(w) == w);
    CHECK(std::abs(std::cos(w) - std::cos(a)) <= kTol);
    CHECK(std::abs(std::sin(w) - std::sin(a)) <= kTol);
    // a - w is a whole number of turns.
    const double turns = (a - w) / (2.0 * kPi);
    CHECK(std::abs(turns - std::round(turns)) <= kTol);
  }
}

TEST_CASE("pose2: wrap_angle at exactly plus and minus pi gives pi", "[localizer][pose2]") {
  CHECK(wrap_angle(kPi) == kPi);
  CHECK(wrap_angle(-kPi) == kPi);
  CHECK(wrap_angle(0.0) == 0.0);
  CHECK(wrap_angle(2.0 * kPi) == 0.0);
  CHECK(wrap_angle(-2.0 * kPi) == 0.0);
  // Just inside the ends stays; just outside goes to the other end.
  CHECK(wrap_angle(std::nextafter(kPi, 0.0)) == std::nextafter(kPi, 0.0));
  CHECK(wrap_angle(std::nextafter(-kPi, 0.0)) == std::nextafter(-kPi, 0.0));
  CHECK(wrap_angle(kPi + 1e-6) == Approx(-kPi + 1e-6).margin(kTol));
  CHECK(wrap_angle(-kPi - 1e-6) == Approx(kPi - 1e-6).margin(kTol));
  // A pose at -pi is the pose at pi: its inverse and its compositions say pi.
  const Pose2 at_pi{1.0, 2.0, kPi}, at_minus_pi{1.0, 2.0, -kPi};
  CHECK(at_pi.inverse().theta == kPi);
  CHECK(at_minus_pi.inverse().theta == kPi);
  CHECK((Pose2{} * at_minus_pi).theta == kPi);
  CHECK_THAT(at_minus_pi * at_minus_pi, pose_near(at_pi * at_pi, kTol, kTol));
  CHECK_THAT(at_pi * at_pi, pose_near(Pose2{0.0, 0.0, 0.0}, kTol, kTol));
}

TEST_CASE("pose2: headings near plus and minus pi compose across the cut", "[localizer][pose2]") {
  PoseSource src(7);
  for (int i = 0; i < kCases; ++i) {
    // a just below +pi (or just above -pi), b turning a little either way: the sum crosses the cut
    // about half the time.
    const double eps = src.uniform(0.0, 1e-3), turn = src.uniform(-2e-3, 2e-3);
    const double side = i % 2 == 0 ? 1.0 : -1.0;
    const Pose2 a{src.uniform(-50.0, 50.0), src.uniform(-50.0, 50.0), side * (kPi - eps)};
    const Pose2 b{src.uniform(-1.0, 1.0), src.uniform(-1.0, 1.0), turn};
    INFO("case " << i << ": a.theta = " << a.theta << ", b.theta = " << b.theta);
    const Pose2 ab = a * b;
    CHECK(in_wrapped_range(ab.theta));
    // The heading is a's plus b's, whichever side of the cut it falls on.
    CHECK(std::abs(wrap_angle(ab.theta - (a.theta + b.theta))) <= kTol);
    CHECK(std::abs(ab.theta) >= kPi - 3e-3);
    CHECK_THAT(between(a, ab), pose_near(b, kTol, kTol));
    CHECK_THAT(ab * b.inverse(), pose_near(a, kTol, kTol));
    CHECK_THAT(a.inverse().inverse(), pose_near(a, kTol, kTol));
    CHECK(((a * b).transform(b.translation()) - a.transform(b.transform(b.translation()))).norm() <= kTol);
  }
}

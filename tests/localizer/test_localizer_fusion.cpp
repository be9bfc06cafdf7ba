// Tests of the paper's line fitting, environment measure and fusion (Algorithms 2-3, eqs 6-10),
// the ICP + RANSAC comparison (Table 5) and our information-weighted fusion on synthetic scans with
// the LMS111 noise of eq 6; the same estimators on simulated scenes are test_simulated_scenes.cpp.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "localizer/environment_measure.h"
#include "localizer/icp_matcher.h"
#include "localizer/likelihood_field.h"
#include "localizer/pose_fusion.h"
#include "localizer/ransac_line_fit.h"
#include "localizer/scan_segmentation.h"
#include "localizer/weighted_line_fit.h"
#include "mapping/rasterize.h"
#include "test_support.h"

namespace {

using namespace hallway::localizer;

using hallway::test::pose_near;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double variance(const std::vector<double>& v) {
  double m = 0.0, s = 0.0;
  for (double x : v) m += x;
  m /= double(v.size());
  for (double x : v) s += (x - m) * (x - m);
  return s / double(v.size() - 1);
}

// ---------------------------------------------------------------------------------------------
// Synthetic scans: LMS111 geometry (270 deg, 0.5 deg, 541 beams) against straight walls.

struct Wall {
  Eigen::Vector2d a, b;
};

// Range along bearing from the origin to the nearest wall, or -1.
double cast(const std::vector<Wall>& walls, double bearing) {
  const Eigen::Vector2d d(std::cos(bearing), std::sin(bearing));
  double best = -1.0;
  for (const Wall& w : walls) {
    const Eigen::Vector2d e = w.b - w.a;
    const double den = d.x() * (-e.y()) - d.y() * (-e.x());
    if (std::abs(den) < 1e-12) continue;
    // Solve t d = a + u e.
    const double t = (w.a.x() * (-e.y()) - w.a.y() * (-e.x())) / den;
    const double u = (d.x() * w.a.y() - d.y() * w.a.x()) / den;
    if (t > 0.0 && u >= 0.0 && u <= 1.0 && (best < 0.0 || t < best)) best = t;
  }
  return best;
}

LaserScan lms111_scan(const std::vector<Wall>& walls, std::mt19937_64& rng, double range_sigma_m = 0.012,
                      double bearing_sigma_rad = deg_to_rad(0.01)) {
  LaserScan s;
  s.angle_min_rad = deg_to_rad(-135.0);
  s.angle_increment_rad = deg_to_rad(0.5);
  s.range_min_m = 0.5;
  s.range_max_m = 20.0;
  std::normal_distribution<double> n01(0.0, 1.0);
  for (int i = 0; i < 541; ++i) {
    // The simulator's model: the beam leaves at β + ε_β, the range is reported at β (eq 6).
    const double hit = cast(walls, s.bearing(std::size_t(i)) + bearing_sigma_rad * n01(rng));
    const double r = hit < 0.0 ? s.range_max_m : hit + range_sigma_m * n01(rng);
    s.ranges_m.push_back(float(r < s.range_min_m || r >= s.range_max_m ? s.range_max_m : r));
  }
  return s;
}

// Eq 6 literally, for points of one infinite line x cos α + y sin α = r seen between two bearings.
std::vector<ScanPoint> eq6_points(double alpha, double r, double b0, double b1, double step, double range_sigma,
                                  double bearing_sigma, std::mt19937_64& rng) {
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<ScanPoint> pts;
  int beam = 0;
  for (double b = b0; b <= b1 + 1e-12; b += step, ++beam) {
    const double rho = r / std::cos(b - alpha);  // true range along the nominal bearing
    const double rho_n = rho + range_sigma * n01(rng), b_n = b + bearing_sigma * n01(rng);
    ScanPoint q;
    q.p = rho_n * Eigen::Vector2d(std::cos(b_n), std::sin(b_n));
    q.range_m = rho_n;
    q.bearing_rad = b;
    q.beam = beam;
    pts.push_back(q);
  }
  return pts;
}

struct LineCase {
  const char* name;
  double alpha, r, b0, b1;
};

// A wall straight ahead (x = 1.5, a vertical line: infinite slope) and an oblique one seen at a
// grazing angle up to 8 m away.
const LineCase kLineCases[] = {
    {"vertical wall 1.5 m ahead", 0.0, 1.5, deg_to_rad(-50.0), deg_to_rad(50.0)},
    {"oblique wall at 60 deg, 3 m", deg_to_rad(60.0), 3.0, deg_to_rad(0.0), deg_to_rad(38.0)},
};

struct FitStats {
  std::vector<double> alpha_err, r_err;
  double mean_var_alpha = 0.0, mean_var_r = 0.0;
};

FitStats monte_carlo(const LineCase& c, const LineFitConfig& config, int draws, bool weighted, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  FitStats st;
  for (int k = 0; k < draws; ++k) {
    const auto pts =
        eq6_points(c.alpha, c.r, c.b0, c.b1, deg_to_rad(0.5), config.range_sigma_m, config.bearing_sigma_rad, rng);
    LineSegment line;
    if (weighted) {
      line = fit_weighted_line(pts, {0, int(pts.size()) - 1}, config);
    } else {
      std::vector<Eigen::Vector2d> xy;
      for (const auto& q : pts) xy.push_back(q.p);
      fit_normal_form(xy, std::vector<double>(xy.size(), 1.0), line.alpha_rad, line.r_m);
    }
    st.alpha_err.push_back(wrap_angle(line.alpha_rad - c.alpha));
    st.r_err.push_back(line.r_m - c.r);
    st.mean_var_alpha += line.covariance(0, 0) / draws;
    st.mean_var_r += line.covariance(1, 1) / draws;
  }
  return st;
}

std::vector<double> absolute(std::vector<double> v) {
  for (double& x : v) x = std::abs(x);
  return v;
}

TEST_CASE("weighted line fit recovers a known wall within 0.2 deg and 5 mm (median of 1000 LMS111 draws)") {
  const LineFitConfig config;  // LMS111: σ_ρ = 12 mm, σ_β = 0.01 deg
  for (const LineCase& c : kLineCases) {
    INFO(c.name);
    const FitStats st = monte_carlo(c, config, 1000, true, 7);
    CHECK(rad_to_deg(median(absolute(st.alpha_err))) < 0.2);
    CHECK(median(absolute(st.r_err)) < 0.005);
  }
}

TEST_CASE("weighted line fit covariance agrees with the Monte Carlo spread within 20 %") {
  LineFitConfig lms111;
  LineFitConfig noisy_bearing;  // bearing noise dominating the far points: weights matter
  noisy_bearing.bearing_sigma_rad = deg_to_rad(0.3);
  for (const LineFitConfig& config : {lms111, noisy_bearing}) {
    for (const LineCase& c : kLineCases) {
      INFO(c.name << ", bearing sigma " << rad_to_deg(config.bearing_sigma_rad) << " deg");
      const FitStats st = monte_carlo(c, config, 1000, true, 11);
      CHECK(variance(st.alpha_err) / st.mean_var_alpha == Approx(1.0).margin(0.2));
      CHECK(variance(st.r_err) / st.mean_var_r == Approx(1.0).margin(0.2));
    }
  }
}

TEST_CASE(
    "weighting by the eq 6 noise lowers the fit's variance by over 10 % when bearing noise dominates far points") {
  LineFitConfig config;
  config.bearing_sigma_rad = deg_to_rad(0.3);
  const LineCase& c = kLineCases[1];  // grazing: far points have a large normal variance
  const FitStats weighted = monte_carlo(c, config, 1000, true, 13);
  const FitStats plain = monte_carlo(c, config, 1000, false, 13);
  // Measured: about 17 % lower in both.
  CHECK(variance(weighted.alpha_err) < 0.9 * variance(plain.alpha_err));
  CHECK(variance(weighted.r_err) < 0.9 * variance(plain.r_err));
}

TEST_CASE("weighted line fit reports the segment's end points and length") {
  std::mt19937_64 rng(3);
  // Wall x = 2 from y = -1 to y = 1 (bearings ±26.6 deg).
  const auto pts =
      eq6_points(0.0, 2.0, std::atan2(-1.0, 2.0), std::atan2(1.0, 2.0), deg_to_rad(0.5), 0.012, deg_to_rad(0.01), rng);
  const LineSegment line = fit_weighted_line(pts, {0, int(pts.size()) - 1}, LineFitConfig{});
  CHECK(line.converged);
  CHECK(line.length_m() == Approx(2.0).margin(0.03));
  CHECK(line.start.y() == Approx(-1.0).margin(0.03));
  CHECK(line.end.y() == Approx(1.0).margin(0.03));
  CHECK(line.rms_residual_m < 0.02);
}

// ---------------------------------------------------------------------------------------------
// Segmentation.

TEST_CASE("segmentation splits a room corner into two lines and breaks at a range jump") {
  std::mt19937_64 rng(5);
  // A corner at (3, 2): wall x = 3 for y in [-1, 2], wall y = 2 for x in [0.5, 3]; a separate
  // panel farther out behind a gap (a range jump) at y = -1 ... -3, x = 6.
  const std::vector<Wall> walls{{{3.0, -1.0}, {3.0, 2.0}}, {{3.0, 2.0}, {0.5, 2.0}}, {{6.0, -3.0}, {6.0, -1.3}}};
  const LaserScan scan = lms111_scan(walls, rng);
  const auto pts = scan_points_in_laser(scan);
  const SegmentationResult seg = segment_scan(pts, SegmentationConfig{});
  const auto lines = fit_weighted_lines(pts, seg.segments, LineFitConfig{});
  REQUIRE(lines.size() == 3);
  CHECK(seg.clusters == 2);
  // In beam order: the far panel, the x = 3 wall, the y = 2 wall.
  CHECK(lines[0].r_m == Approx(6.0).margin(0.01));
  CHECK(lines[1].r_m == Approx(3.0).margin(0.01));
  CHECK(lines[2].r_m == Approx(2.0).margin(0.01));
  CHECK(sin_angle_between(lines[1], lines[2]) == Approx(1.0).margin(0.01));
  CHECK(lines[1].length_m() == Approx(3.0).margin(0.1));
}

// ---------------------------------------------------------------------------------------------
// Environment measure (eqs 7-9) and the decision.

LineSegment line_through(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int first_beam) {
  LineSegment l;
  const Eigen::Vector2d d = (b - a).normalized();
  l.alpha_rad = std::atan2(d.x(), -d.y());  // normal = direction rotated by -90 deg
  l.r_m = l.normal().dot(a);
  if (l.r_m < 0.0) {
    l.r_m = -l.r_m;
    l.alpha_rad = wrap_angle(l.alpha_rad + kPi);
  }
  l.start = a;
  l.end = b;
  l.first_beam = first_beam;
  l.last_beam = first_beam + 10;
  return l;
}

TEST_CASE("eq 7 from line directions equals the paper's slope formula and stays finite for vertical lines") {
  for (double a1 : {-80.0, -30.0, 0.0, 10.0, 45.0, 89.0}) {
    for (double a2 : {-60.0, 5.0, 20.0, 70.0}) {
      const double t1 = deg_to_rad(a1), t2 = deg_to_rad(a2);
      const LineSegment l1 = line_through({0, 0}, {std::cos(t1), std::sin(t1)}, 0);
      const LineSegment l2 = line_through({0, 0}, {std::cos(t2), std::sin(t2)}, 20);
      INFO(a1 << " deg vs " << a2 << " deg");
      CHECK(sin_angle_between(l1, l2) == Approx(eq7_from_slopes(std::tan(t1), std::tan(t2))).margin(1e-9));
      CHECK(sin_angle_between(l1, l2) == Approx(std::abs(std::sin(t1 - t2))).margin(1e-9));
    }
  }
  const LineSegment vertical = line_through({1, -1}, {1, 1}, 0), horizontal = line_through({0, 2}, {3, 2}, 20);
  CHECK(sin_angle_between(vertical, horizontal) == Approx(1.0));
  CHECK(sin_angle_between(vertical, line_through({2, -1}, {2, 5}, 40)) == Approx(0.0).margin(1e-12));
}

TEST_CASE("environment measure: D is the shorter arm times sin psi, and both thresholds must be exceeded") {
  const EnvironmentConfig config;  // ς = 0.5, d = 0.3 m
  // A long wall and a perpendicular 2 m wall: a corner.
  const std::vector<LineSegment> corner{line_through({-1, -1}, {5, -1}, 0), line_through({5, -1}, {5, 1}, 20)};
  const EnvironmentMeasure c = measure_environment(corner, config);
  CHECK(c.env_measure == Approx(1.0));
  CHECK(c.env_distance_m == Approx(2.0));
  CHECK_FALSE(c.long_straight);
  // A door jamb 0.15 m deep: angled (ℑ = 1) but D = 0.15 m < d.
  const std::vector<LineSegment> jamb{line_through({-1, -1}, {3, -1}, 0), line_through({3, -1}, {3, -1.15}, 20),
                                      line_through({3, -1.15}, {4, -1.15}, 40)};
  const EnvironmentMeasure j = measure_environment(jamb, config);
  CHECK(j.env_measure == Approx(1.0));
  CHECK(j.env_distance_m == Approx(0.15));
  CHECK(j.long_straight);
  // Two long walls 20 deg apart: D = 4 m · sin 20° > d but ℑ = 0.34 < ς.
  const double t = deg_to_rad(20.0);
  const std::vector<LineSegment> shallow{line_through({0, 0}, {4, 0}, 0),
                                         line_through({4, 0}, {4 + 4 * std::cos(t), 4 * std::sin(t)}, 20)};
  const EnvironmentMeasure s = measure_environment(shallow, config);
  CHECK(s.env_distance_m == Approx(4.0 * std::sin(t)));
  CHECK(s.long_straight);
  // Fewer than two lines: nothing is angled.
  CHECK(measure_environment({corner[0]}, config).long_straight);
  // A corner away from the longest line counts for all adjacent pairs, not for the longest line's
  // neighbours alone.
  const std::vector<LineSegment> far_corner{line_through({-1, -1}, {9, -1}, 0), line_through({-1, 1}, {3, 1}, 20),
                                            line_through({3, 1}, {3, 2}, 40)};
  CHECK_FALSE(measure_environment(far_corner, config).long_straight);
  EnvironmentConfig longest = config;
  longest.pairing = LinePairing::kLongestAndNeighbours;
  const EnvironmentMeasure l = measure_environment(far_corner, longest);
  CHECK(l.long_straight);
  CHECK(l.longest == 0);
  CHECK(l.pairs == 1);
}

TEST_CASE("a synthetic corridor is long straight until an end wall enters the horizon") {
  std::mt19937_64 rng(9);
  const std::vector<Wall> corridor{{{-5, -1}, {30, -1}}, {{-5, 1}, {30, 1}}};
  std::vector<Wall> closed = corridor;
  closed.push_back({{15, -1}, {15, 1}});  // end wall 15 m ahead
  const EnvironmentConfig near_horizon;   // 6 m
  EnvironmentConfig full_range = near_horizon;
  full_range.max_range_m = 20.0;
  const SegmentationConfig seg;
  const LineFitConfig fit;
  CHECK(evaluate_scene_weighted(lms111_scan(corridor, rng), seg, fit, near_horizon).long_straight);
  CHECK(evaluate_scene_weighted(lms111_scan(corridor, rng), seg, fit, full_range).long_straight);
  CHECK(evaluate_scene_weighted(lms111_scan(closed, rng), seg, fit, near_horizon).long_straight);
  const EnvironmentMeasure seen = evaluate_scene_weighted(lms111_scan(closed, rng), seg, fit, full_range);
  CHECK_FALSE(seen.long_straight);
  CHECK(seen.env_distance_m == Approx(2.0).margin(0.2));
}

// ---------------------------------------------------------------------------------------------
// Fusion.

TEST_CASE("eq 10 interpolates positions and averages headings on the circle across 180 deg") {
  const Pose2 csm{1.0, 2.0, deg_to_rad(179.0)}, pred{3.0, 0.0, deg_to_rad(-179.0)};
  const Pose2 half = fuse_eq10(csm, pred, 0.5);
  CHECK(half.x == Approx(2.0));
  CHECK(half.y == Approx(1.0));
  CHECK(std::abs(wrap_angle(half.theta - kPi)) < 1e-9);  // not 0, which a linear mean gives
  const Pose2 quarter = fuse_eq10(csm, pred, 0.25);
  CHECK(rad_to_deg(wrap_angle(quarter.theta - pred.theta)) == Approx(-0.5).margin(0.01));
  CHECK_THAT(fuse_eq10(csm, pred, 1.0), pose_near(csm, 1e-12, 1e-12));
  CHECK_THAT(fuse_eq10(csm, pred, 0.0), pose_near(pred, 1e-12, 1e-12));
}

TEST_CASE("information-weighted fusion takes CSM across a bare corridor and odometry along it") {
  GaussianPose predicted;
  predicted.pose = {10.0, 0.0, 0.0};
  predicted.covariance = Eigen::Vector3d(0.02 * 0.02, 0.02 * 0.02, 0.01 * 0.01).asDiagonal();
  // CSM: flat along x (σ about the window), sharp across and in heading.
  const Eigen::Matrix3d R = Eigen::Vector3d(0.17 * 0.17, 0.01 * 0.01, 0.002 * 0.002).asDiagonal();
  const Pose2 csm{10.25, 0.03, 0.01};
  const InformationFusionResult f = fuse_information(predicted, csm, R);
  CHECK(std::abs(f.fused.pose.x - 10.0) < 0.01 * 0.25 * 2);   // gain along x below 2 %
  CHECK(f.fused.pose.y == Approx(0.03 * 0.8).margin(0.001));  // 4/(4+1) of the innovation
  CHECK(f.fused.pose.theta == Approx(0.01 * 100.0 / 104.0).margin(1e-4));
  CHECK(f.fused.covariance(1, 1) < predicted.covariance(1, 1));
  CHECK(f.fused.covariance(0, 0) <= predicted.covariance(0, 0));
}

TEST_CASE("odometry covariance grows with distance and the propagation rotates it into the map frame") {
  const OdometryNoiseModel model;
  const Pose2 step{0.02, 0.0, 0.0};
  const Eigen::Matrix3d Q = odometry_increment_covariance(step, model);
  CHECK(Q(0, 0) == Approx(model.translation_sigma_per_sqrt_m * model.translation_sigma_per_sqrt_m * 0.02 +
                          model.translation_floor_m * model.translation_floor_m));
  GaussianPose from;
  from.pose = {0.0, 0.0, kPi / 2};  // facing +y
  from.covariance = Eigen::Vector3d(0.0, 0.0, 0.01 * 0.01).asDiagonal();
  const GaussianPose to = propagate(from, {1.0, 0.0, 0.0}, Eigen::Matrix3d::Zero());
  CHECK(to.pose.y == Approx(1.0));
  // A heading error of σ moves the end point sideways (along map x) by σ · 1 m.
  CHECK(to.covariance(0, 0) == Approx(0.01 * 0.01).epsilon(1e-6));
  CHECK(to.covariance(1, 1) == Approx(0.0).margin(1e-12));
}

// ---------------------------------------------------------------------------------------------
// RANSAC.

TEST_CASE("ransac extracts the walls of a corner, the same lines for the same seed") {
  std::mt19937_64 noise(21);
  const std::vector<Wall> walls{{{3.0, -2.0}, {3.0, 2.0}}, {{3.0, 2.0}, {-1.0, 2.0}}};
  const auto pts = scan_points_in_laser(lms111_scan(walls, noise));
  const RansacLineConfig config;
  std::mt19937 a(5), b(5);
  const RansacResult ra = extract_lines_ransac(pts, config, a);
  const RansacResult rb = extract_lines_ransac(pts, config, b);
  REQUIRE(ra.lines.size() == 2);
  REQUIRE(rb.lines.size() == ra.lines.size());
  for (std::size_t i = 0; i < ra.lines.size(); ++i) {
    CHECK(ra.lines[i].alpha_rad == rb.lines[i].alpha_rad);
    CHECK(ra.lines[i].r_m == rb.lines[i].r_m);
  }
  CHECK(ra.lines[0].r_m == Approx(3.0).margin(0.01));
  CHECK(ra.lines[1].r_m == Approx(2.0).margin(0.01));
  CHECK(sin_angle_between(ra.lines[0], ra.lines[1]) == Approx(1.0).margin(0.01));
  CHECK(ra.unexplained < 10);
}

// ---------------------------------------------------------------------------------------------
// ICP.

LikelihoodField field_of(const Geometry& g) {
  return make_likelihood_field(hallway::mapping::rasterize(g, 0.05), LikelihoodFieldConfig{});
}

TEST_CASE("nearest-occupied lookup finds the wall's surface cell and its normal towards free space") {
  Geometry g;
  g.polygons.push_back(make_box({5.0, -1.1}, {10.0, 0.2}, 0.0));  // face at y = -1
  const LikelihoodField field = field_of(g);
  const NearestOccupiedLookup map = make_nearest_occupied_lookup(field, 0.10, 0.1);
  const int idx = map.nearest_to({4.02, -0.3});
  REQUIRE(idx >= 0);
  CHECK(map.center_of(idx).x() == Approx(4.025).margin(0.051));
  CHECK(map.surface_point(idx).y() == Approx(-1.0).margin(1e-6));
  CHECK(map.normal[std::size_t(idx)].y() == Approx(1.0).margin(1e-6));
}

}  // namespace

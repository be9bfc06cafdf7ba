#include "localizer/icp_matcher.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace hallway::localizer {

int NearestOccupiedLookup::nearest_to(const Eigen::Vector2d& q) const {
  if (empty()) return -1;
  const int ix = int(std::floor((q.x() - origin_m.x()) / resolution_m));
  const int iy = int(std::floor((q.y() - origin_m.y()) / resolution_m));
  if (ix < 0 || iy < 0 || ix >= width || iy >= height) return -1;
  return nearest[std::size_t(iy) * width + ix];
}

namespace {

std::vector<char> surface_mask(const LikelihoodField& field) {
  const int w = field.width, h = field.height;
  auto occupied = [&](int x, int y) { return field.inside(x, y) && field.distance_at(x, y) <= 0.0f; };
  std::vector<char> surface(std::size_t(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!occupied(x, y)) continue;
      const bool free_neighbour =
          (field.inside(x - 1, y) && !occupied(x - 1, y)) || (field.inside(x + 1, y) && !occupied(x + 1, y)) ||
          (field.inside(x, y - 1) && !occupied(x, y - 1)) || (field.inside(x, y + 1) && !occupied(x, y + 1));
      surface[std::size_t(y) * w + x] = free_neighbour;
    }
  return surface;
}

// Least-variance direction of the surface cell centres within radius cells of (x, y); zero when
// the neighbourhood is a single cell.
Eigen::Vector2f surface_normal(const std::vector<char>& surface, int w, int h, int x, int y, int radius,
                               double max_flatness) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  int n = 0;
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const int u = x + dx, v = y + dy;
      if (u < 0 || v < 0 || u >= w || v >= h || dx * dx + dy * dy > radius * radius) continue;
      if (!surface[std::size_t(v) * w + u]) continue;
      const Eigen::Vector2d p(dx, dy);
      sum += p;
      second += p * p.transpose();
      ++n;
    }
  if (n < 2) return Eigen::Vector2f::Zero();
  const Eigen::Vector2d mean = sum / n;
  const Eigen::Matrix2d scatter = second / n - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);
  // A corner or a blob has no single normal: the correspondence is then point-to-point.
  if (eig.eigenvalues()(0) > max_flatness * eig.eigenvalues()(1)) return Eigen::Vector2f::Zero();
  return eig.eigenvectors().col(0).cast<float>();
}

// Sum of the offsets to the free 8-neighbours of (x, y): points from the surface into free space.
Eigen::Vector2d free_direction(const LikelihoodField& field, int x, int y) {
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (field.inside(x + dx, y + dy) && field.distance_at(x + dx, y + dy) > 0.0f) f += Eigen::Vector2d(dx, dy);
  return f;
}

struct NormalEquations {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  int inliers = 0;
  double squared_error = 0.0;
};

// Point-to-line residuals and their Jacobian at pose.
NormalEquations linearise(const NearestOccupiedLookup& map, const std::vector<Eigen::Vector2d>& points,
                          const Pose2& pose, double max_correspondence_m) {
  NormalEquations ne;
  for (const auto& p : points) {
    const Eigen::Vector2d q = pose.transform(p);
    const int idx = map.nearest_to(q);
    if (idx < 0) continue;
    Eigen::Vector2d n = map.normal[std::size_t(idx)].cast<double>();
    const Eigen::Vector2d d = q - map.surface_point(idx);
    const double dist = d.norm();
    if (dist > max_correspondence_m) continue;
    if (n.squaredNorm() < 0.5) n = dist > 1e-9 ? Eigen::Vector2d(d / dist) : Eigen::Vector2d::UnitX();
    const double e = n.dot(d);
    const Eigen::Vector2d rp = q - pose.translation();  // R(θ) p
    const Eigen::Vector3d J(n.x(), n.y(), n.dot(Eigen::Vector2d(-rp.y(), rp.x())));
    ne.H += J * J.transpose();
    ne.g += J * e;
    ne.squared_error += e * e;
    ++ne.inliers;
  }
  return ne;
}

// Gauss-Newton step, leaving unobservable directions unchanged. Rotation is scaled by the RMS
// range so that translation and rotation eigenvalues are comparable (metres at the scan).
Eigen::Vector3d solve_step(const NormalEquations& ne, double length_m, double degenerate_ratio, int& degenerate) {
  const Eigen::Vector3d s(1.0, 1.0, 1.0 / length_m);
  const Eigen::Matrix3d Hs = s.asDiagonal() * ne.H * s.asDiagonal();
  const Eigen::Vector3d gs = s.cwiseProduct(ne.g);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(Hs);
  const double top = eig.eigenvalues().maxCoeff();
  Eigen::Vector3d step = Eigen::Vector3d::Zero();
  degenerate = 0;
  for (int i = 0; i < 3; ++i) {
    const double lambda = eig.eigenvalues()(i);
    if (lambda <= degenerate_ratio * top || lambda <= 0.0) {
      ++degenerate;
      continue;
    }
    const Eigen::Vector3d v = eig.eigenvectors().col(i);
    step -= v * (v.dot(gs) / lambda);
  }
  return s.cwiseProduct(step);
}

}  // namespace

NearestOccupiedLookup make_nearest_occupied_lookup(const LikelihoodField& field, double normal_radius_m,
                                                   double max_flatness) {
  NearestOccupiedLookup map;
  map.width = field.width;
  map.height = field.height;
  map.resolution_m = field.resolution_m;
  map.origin_m = field.origin_m;
  const std::size_t n = std::size_t(field.width) * field.height;
  map.nearest.assign(n, -1);
  map.normal.assign(n, Eigen::Vector2f::Zero());
  map.surface.assign(n, Eigen::Vector2f::Zero());
  if (n == 0) return map;
  const std::vector<char> surface = surface_mask(field);
  cv::Mat src(field.height, field.width, CV_8UC1);
  for (int y = 0; y < field.height; ++y)
    for (int x = 0; x < field.width; ++x) {
      const bool s = surface[std::size_t(y) * field.width + x];
      src.at<std::uint8_t>(y, x) = s ? 0 : 255;
      map.surface_cells += s;
    }
  if (map.surface_cells == 0) return map;
  cv::Mat dist, labels;
  cv::distanceTransform(src, dist, labels, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
  // Every zero pixel has a label of its own: map labels back to cell indices.
  std::vector<int> cell_of_label(std::size_t(map.surface_cells) + 1, -1);
  for (int y = 0; y < field.height; ++y)
    for (int x = 0; x < field.width; ++x) {
      if (!surface[std::size_t(y) * field.width + x]) continue;
      const int label = labels.at<int>(y, x);
      if (label >= int(cell_of_label.size())) cell_of_label.resize(std::size_t(label) + 1, -1);
      cell_of_label[std::size_t(label)] = y * field.width + x;
    }
  const int radius = std::max(1, int(std::lround(normal_radius_m / field.resolution_m)));
  for (int y = 0; y < field.height; ++y)
    for (int x = 0; x < field.width; ++x) {
      const std::size_t i = std::size_t(y) * field.width + x;
      const int label = labels.at<int>(y, x);
      map.nearest[i] = label >= 0 && label < int(cell_of_label.size()) ? cell_of_label[std::size_t(label)] : -1;
      if (!surface[i]) continue;
      Eigen::Vector2f normal = surface_normal(surface, field.width, field.height, x, y, radius, max_flatness);
      const double towards_free = normal.cast<double>().dot(free_direction(field, x, y));
      if (towards_free < 0.0) normal = -normal;
      map.normal[i] = normal;
      // The half-cell shift only where the free side is clear (not in a wall one cell thin).
      const double shift = std::abs(towards_free) >= 1.0 ? 0.5 * field.resolution_m : 0.0;
      map.surface[i] = (map.center_of(int(i)) + shift * normal.cast<double>()).cast<float>();
    }
  return map;
}

IcpMatcher::IcpMatcher(const LikelihoodField& field, const IcpConfig& config)
    : config_(config), lookup_(make_nearest_occupied_lookup(field, config.normal_radius_m, config.max_flatness)) {}

IcpResult IcpMatcher::match(const LaserScan& scan, const Pose2& T_map_base_initial,
                            const Eigen::Matrix3d* prior_covariance) const {
  IcpResult result;
  result.pose = T_map_base_initial;
  const std::vector<Eigen::Vector2d> points = scan_points_in_base(scan);
  result.points = int(points.size());
  double sq = 0.0;
  for (const auto& p : points) sq += p.squaredNorm();
  const double length_m = std::max(1.0, std::sqrt(sq / std::max<std::size_t>(1, points.size())));
  Pose2 pose = T_map_base_initial;
  for (int it = 1; it <= config_.max_iterations; ++it) {
    NormalEquations ne = linearise(lookup_, points, pose, config_.max_correspondence_m);
    if (ne.inliers < config_.min_inliers) break;
    if (prior_covariance && prior_covariance->allFinite()) {
      // σ² Σ⁻¹ puts the prior in the units of the squared point-to-line residuals.
      const Eigen::Matrix3d L = config_.prior_point_sigma_m * config_.prior_point_sigma_m * prior_covariance->inverse();
      const Eigen::Vector3d d(pose.x - T_map_base_initial.x, pose.y - T_map_base_initial.y,
                              wrap_angle(pose.theta - T_map_base_initial.theta));
      ne.H += L;
      ne.g += L * d;
    }
    result.iterations = it;
    const Eigen::Vector3d step = solve_step(ne, length_m, config_.degenerate_ratio, result.degenerate_directions);
    pose = {pose.x + step.x(), pose.y + step.y(), wrap_angle(pose.theta + step.z())};
    if (step.head<2>().norm() < config_.translation_tolerance_m &&
        std::abs(step.z()) < config_.rotation_tolerance_rad) {
      result.converged = true;
      break;
    }
  }
  const NormalEquations final_ne = linearise(lookup_, points, pose, config_.max_correspondence_m);
  result.inliers = final_ne.inliers;
  result.ok = final_ne.inliers >= config_.min_inliers;
  if (result.ok) result.pose = pose;
  result.inlier_rate = points.empty() ? 0.0 : double(final_ne.inliers) / double(points.size());
  {
    const Eigen::Vector3d s(1.0, 1.0, 1.0 / length_m);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(s.asDiagonal() * final_ne.H * s.asDiagonal());
    const double sigma2 = config_.prior_point_sigma_m * config_.prior_point_sigma_m;
    Eigen::Vector3d var;
    for (int i = 0; i < 3; ++i) var(i) = std::min(1.0, sigma2 / std::max(eig.eigenvalues()(i), 1e-12));
    const Eigen::Matrix3d scaled = eig.eigenvectors() * var.asDiagonal() * eig.eigenvectors().transpose();
    result.covariance = s.asDiagonal() * scaled * s.asDiagonal();
    result.covariance += Eigen::Vector3d(config_.measurement_sigma_m * config_.measurement_sigma_m,
                                         config_.measurement_sigma_m * config_.measurement_sigma_m,
                                         config_.measurement_sigma_rad * config_.measurement_sigma_rad)
                             .asDiagonal();
  }
  result.rmse_m = final_ne.inliers > 0 ? std::sqrt(final_ne.squared_error / final_ne.inliers) : 0.0;
  return result;
}

}  // namespace hallway::localizer

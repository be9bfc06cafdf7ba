#include "sim/ray_caster.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/kobuki.h"

namespace hallway::sim {
namespace {

// Cells are at least this wide, and there are at most kMaxCells of them (a large world gets
// wider cells): a corridor wall is then a few items per cell, and the grid a few MB at most.
constexpr double kMinCellM = 0.5;
constexpr double kMaxCells = double(1 << 21);
// Items are listed in every cell that a box this much wider than the cell touches, so a ray that
// grazes a cell's corner finds the edge in whichever of the cells it walks through.
constexpr double kCellSlackM = 1e-6;
// An edge is hit this far beyond its ends too, so a ray through a shared corner is not let through.
constexpr double kEndSlack = 1e-12;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

Eigen::Vector2d to_eigen(const b2Vec2& v) { return {double(v.x), double(v.y)}; }

// Clips the part [t0, t1] of the line p + t·d to the box [lo, hi] (Liang-Barsky); false when
// none of it is inside.
bool clip_to_box(const Eigen::Vector2d& p, const Eigen::Vector2d& d, const Eigen::Vector2d& lo,
                 const Eigen::Vector2d& hi, double& t0, double& t1) {
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (p[k] < lo[k] || p[k] > hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - p[k]) / d[k], tb = (hi[k] - p[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

bool segment_meets_box(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& lo,
                       const Eigen::Vector2d& hi) {
  double t0 = 0.0, t1 = 1.0;
  return clip_to_box(a, b - a, lo, hi, t0, t1);
}

}  // namespace

RayCaster::RayCaster(const b2World& world) {
  for (const b2Body* body = world.GetBodyList(); body != nullptr; body = body->GetNext()) {
    if (body->GetType() != b2_staticBody) {
      for (const b2Fixture* f = body->GetFixtureList(); f != nullptr; f = f->GetNext())
        if (!(f->GetFilterData().categoryBits & kRobotCategory)) {
          moving_.push_back(body);
          break;
        }
      continue;
    }
    const b2Transform& xf = body->GetTransform();
    for (const b2Fixture* f = body->GetFixtureList(); f != nullptr; f = f->GetNext()) {
      if (f->GetFilterData().categoryBits & kRobotCategory) continue;
      if (f->GetType() == b2Shape::e_polygon) {
        const auto* p = static_cast<const b2PolygonShape*>(f->GetShape());
        for (int i = 0; i < p->m_count; ++i) {
          const b2Vec2 a = b2Mul(xf, p->m_vertices[i]), b = b2Mul(xf, p->m_vertices[(i + 1) % p->m_count]);
          edges_.push_back({to_eigen(a), to_eigen(b), to_eigen(b2Mul(xf.q, p->m_normals[i]))});
        }
      } else if (f->GetType() == b2Shape::e_circle) {
        const auto* c = static_cast<const b2CircleShape*>(f->GetShape());
        circles_.push_back({to_eigen(b2Mul(xf, c->m_p)), double(c->m_radius)});
      }
      // hallway makes static bodies of polygons and circles only (add_static_geometry).
    }
  }
  build_grid();
}

void RayCaster::build_grid() {
  const std::size_t n_items = edges_.size() + circles_.size();
  if (n_items == 0) return;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Edge& e : edges_) lo = lo.cwiseMin(e.a).cwiseMin(e.b), hi = hi.cwiseMax(e.a).cwiseMax(e.b);
  for (const Circle& c : circles_) {
    const Eigen::Vector2d r = Eigen::Vector2d::Constant(c.radius);
    lo = lo.cwiseMin(c.center - r), hi = hi.cwiseMax(c.center + r);
  }
  lo.array() -= 1e-3;
  hi.array() += 1e-3;
  const Eigen::Vector2d size = hi - lo;
  cell_m_ = std::max(kMinCellM, std::sqrt(size.x() * size.y() / kMaxCells));
  nx_ = std::max(1, int(std::ceil(size.x() / cell_m_)));
  ny_ = std::max(1, int(std::ceil(size.y() / cell_m_)));
  origin_ = lo;
  auto cell_box = [&](int ix, int iy, Eigen::Vector2d& b_lo, Eigen::Vector2d& b_hi) {
    b_lo = origin_ + cell_m_ * Eigen::Vector2d(ix, iy) - Eigen::Vector2d::Constant(kCellSlackM);
    b_hi = b_lo + Eigen::Vector2d::Constant(cell_m_ + 2.0 * kCellSlackM);
  };
  // Calls add(cell) for every cell item i is listed in.
  auto for_cells_of = [&](std::size_t i, auto add) {
    Eigen::Vector2d a_lo, a_hi;
    if (i < edges_.size()) {
      a_lo = edges_[i].a.cwiseMin(edges_[i].b), a_hi = edges_[i].a.cwiseMax(edges_[i].b);
    } else {
      const Circle& c = circles_[i - edges_.size()];
      a_lo = c.center - Eigen::Vector2d::Constant(c.radius), a_hi = c.center + Eigen::Vector2d::Constant(c.radius);
    }
    const auto first = ((a_lo - origin_).array() - kCellSlackM) / cell_m_;
    const auto last = ((a_hi - origin_).array() + kCellSlackM) / cell_m_;
    for (int iy = std::max(0, int(std::floor(first.y()))); iy <= std::min(ny_ - 1, int(std::floor(last.y()))); ++iy)
      for (int ix = std::max(0, int(std::floor(first.x()))); ix <= std::min(nx_ - 1, int(std::floor(last.x()))); ++ix) {
        Eigen::Vector2d b_lo, b_hi;
        cell_box(ix, iy, b_lo, b_hi);
        if (i >= edges_.size() || segment_meets_box(edges_[i].a, edges_[i].b, b_lo, b_hi))
          add(std::size_t(iy) * std::size_t(nx_) + std::size_t(ix));
      }
  };
  // Two passes: count each cell's items, then fill them in (compressed rows).
  begin_.assign(std::size_t(nx_) * std::size_t(ny_) + 1, 0);
  for (std::size_t i = 0; i < n_items; ++i) for_cells_of(i, [&](std::size_t c) { ++begin_[c + 1]; });
  for (std::size_t c = 1; c < begin_.size(); ++c) begin_[c] += begin_[c - 1];
  items_.resize(begin_.back());
  std::vector<std::uint32_t> fill(begin_.begin(), begin_.end() - 1);
  for (std::size_t i = 0; i < n_items; ++i)
    for_cells_of(i, [&](std::size_t c) { items_[fill[c]++] = std::uint32_t(i); });
  tested_.assign(n_items, 0);
}

double RayCaster::cast(const Eigen::Vector2d& from, const Eigen::Vector2d& direction, double max_m,
                       Eigen::Vector2d* normal) {
  Eigen::Vector2d n_static(0.0, 0.0);
  const double t_static = cast_static(from, direction, max_m, &n_static);
  if (t_static >= 0.0 && normal) *normal = n_static;
  if (moving_.empty()) return t_static;
  const double t_moving = cast_moving(from, direction, t_static >= 0.0 ? t_static : max_m, normal);
  return t_moving >= 0.0 ? t_moving : t_static;
}

double RayCaster::cast_static(const Eigen::Vector2d& from, const Eigen::Vector2d& d, double max_m,
                              Eigen::Vector2d* normal) {
  if (begin_.empty()) return -1.0;
  // The part of the ray inside the grid.
  double t0 = 0.0, t1 = max_m;
  if (!clip_to_box(from, d, origin_, origin_ + cell_m_ * Eigen::Vector2d(nx_, ny_), t0, t1)) return -1.0;
  const Eigen::Vector2d p = from + t0 * d;
  int ix = std::clamp(int(std::floor((p.x() - origin_.x()) / cell_m_)), 0, nx_ - 1);
  int iy = std::clamp(int(std::floor((p.y() - origin_.y()) / cell_m_)), 0, ny_ - 1);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int sx = d.x() > 0.0 ? 1 : -1, sy = d.y() > 0.0 ? 1 : -1;
  // The ray parameter at which it leaves the current column (row), and the step from one to the next.
  double tx = d.x() == 0.0 ? kInf : (origin_.x() + cell_m_ * (ix + (sx > 0)) - from.x()) / d.x();
  double ty = d.y() == 0.0 ? kInf : (origin_.y() + cell_m_ * (iy + (sy > 0)) - from.y()) / d.y();
  const double dtx = d.x() == 0.0 ? kInf : cell_m_ / std::abs(d.x());
  const double dty = d.y() == 0.0 ? kInf : cell_m_ / std::abs(d.y());
  if (++cast_id_ == 0) {  // the marks wrapped: clear them
    std::fill(tested_.begin(), tested_.end(), 0u);
    cast_id_ = 1;
  }
  double best = kInf;
  Eigen::Vector2d n(0.0, 0.0);
  for (;;) {
    const std::size_t c = std::size_t(iy) * std::size_t(nx_) + std::size_t(ix);
    for (std::uint32_t k = begin_[c]; k < begin_[c + 1]; ++k) {
      const std::uint32_t i = items_[k];
      if (tested_[i] == cast_id_) continue;
      tested_[i] = cast_id_;
      test_item(i, from, d, best, n);
    }
    const double t_exit = std::min(tx, ty);
    if (best <= t_exit || t_exit >= t1) break;
    if (tx < ty) {
      ix += sx;
      tx += dtx;
      if (ix < 0 || ix >= nx_) break;
    } else {
      iy += sy;
      ty += dty;
      if (iy < 0 || iy >= ny_) break;
    }
  }
  if (best > max_m) return -1.0;
  if (normal) *normal = n;
  return best;
}

void RayCaster::test_item(std::uint32_t i, const Eigen::Vector2d& from, const Eigen::Vector2d& d, double& best,
                          Eigen::Vector2d& normal) const {
  if (i < edges_.size()) {
    const Edge& e = edges_[i];
    if (d.dot(e.outward) >= 0.0) return;  // leaving or along the edge: only an entry is a hit
    const Eigen::Vector2d s = e.b - e.a, w = e.a - from;
    const double den = cross(d, s);
    if (den == 0.0) return;
    const double t = cross(w, s) / den, u = cross(w, d) / den;
    if (t < 0.0 || t >= best || u < -kEndSlack || u > 1.0 + kEndSlack) return;
    best = t;
    normal = e.outward;
    return;
  }
  const Circle& c = circles_[i - edges_.size()];
  const Eigen::Vector2d s = from - c.center;
  const double b = s.squaredNorm() - c.radius * c.radius;
  if (b <= 0.0) return;  // starts inside or on it
  const double sd = s.dot(d), sigma = sd * sd - b;
  if (sigma < 0.0) return;
  const double t = -(sd + std::sqrt(sigma));
  if (t < 0.0 || t >= best) return;
  best = t;
  normal = (s + t * d) / c.radius;
}

double RayCaster::cast_moving(const Eigen::Vector2d& from, const Eigen::Vector2d& d, double max_m,
                              Eigen::Vector2d* normal) const {
  b2RayCastInput in;
  in.p1.Set(float(from.x()), float(from.y()));
  in.p2.Set(float(from.x() + max_m * d.x()), float(from.y() + max_m * d.y()));
  in.maxFraction = 1.0f;
  float best = 2.0f;
  b2Vec2 best_normal(0.0f, 0.0f);
  for (const b2Body* body : moving_)
    for (const b2Fixture* f = body->GetFixtureList(); f != nullptr; f = f->GetNext()) {
      if (f->GetFilterData().categoryBits & kRobotCategory) continue;
      for (int child = 0; child < f->GetShape()->GetChildCount(); ++child) {
        b2RayCastOutput out;
        if (f->RayCast(&out, in, child) && out.fraction < best) best = out.fraction, best_normal = out.normal;
      }
    }
  if (best > 1.0f) return -1.0;
  if (normal) *normal = to_eigen(best_normal);
  // The distance in double from the float end points Box2D used.
  const double dx = double(in.p2.x) - double(in.p1.x), dy = double(in.p2.y) - double(in.p1.y);
  return double(best) * std::sqrt(dx * dx + dy * dy);
}

}  // namespace hallway::sim

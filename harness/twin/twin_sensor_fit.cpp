// The beam model of the twin (twin_fit.h SensorFit): the even keyframes' scans at their corrected
// poses against noiseless ray casts in the twin world.
#include <box2d/box2d.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "harness/formats/errors.h"
#include "harness/twin/least_squares.h"
#include "harness/twin/twin_fit.h"
#include "sim/simulation.h"
#include "sim/world.h"

namespace hallway::harness {
namespace {

// Range bins of r* for σ(r): edges in metres, the last one open.
constexpr std::array<double, 8> kBinEdges = {0.0, 1.0, 2.0, 3.0, 5.0, 8.0, 13.0, 21.0};
constexpr std::size_t kBins = kBinEdges.size();
constexpr double kFirstGateM = 0.5;  // the first pass's hit gate, before σ per bin is known
constexpr double kMinGateM = 0.1;
constexpr double kGateSigmas = 4.0;
constexpr double kMinBinHits = 30.0;

std::size_t bin_of(double r) {
  std::size_t b = 0;
  while (b + 1 < kBins && r >= kBinEdges[b + 1]) ++b;
  return b;
}

// One scan's sums; estimates read them summed over scans.
struct ScanStats {
  std::array<double, kBins> hits{}, sum_sq{}, sum_r{};
  double readings = 0.0, expected = 0.0, shorts = 0.0, randoms = 0.0, no_returns = 0.0;
  std::vector<std::pair<float, float>> short_returns;  // (reading, r*) of each short return
  double residual_sum = 0.0;
  NormalEquations<3> dropout;  // no-return (0/1) on (1, r*/range_max, 1 − cos incidence)

  ScanStats& operator+=(const ScanStats& o) {
    for (std::size_t b = 0; b < kBins; ++b) {
      hits[b] += o.hits[b];
      sum_sq[b] += o.sum_sq[b];
      sum_r[b] += o.sum_r[b];
    }
    readings += o.readings;
    expected += o.expected;
    shorts += o.shorts;
    randoms += o.randoms;
    no_returns += o.no_returns;
    residual_sum += o.residual_sum;
    dropout += o.dropout;
    short_returns.insert(short_returns.end(), o.short_returns.begin(), o.short_returns.end());
    return *this;
  }
  double total_hits() const {
    double n = 0.0;
    for (const double h : hits) n += h;
    return n;
  }
};

// The maximum-likelihood λ of an exponential truncated at each reading's r*: the root of
// n/λ − Σ r − Σ r* e^(−λ r*) / (1 − e^(−λ r*)), which decreases in λ, by bisection in log λ.
double truncated_exponential_lambda(const std::vector<std::pair<float, float>>& samples) {
  if (samples.empty()) return 1.0;
  const auto score = [&](double lambda) {
    double g = double(samples.size()) / lambda;
    for (const auto& [r, r_star] : samples) {
      const double e = std::exp(-lambda * double(r_star));
      g -= double(r) + double(r_star) * e / (1.0 - e);
    }
    return g;
  };
  double lo = 1e-3, hi = 100.0;
  if (score(lo) <= 0.0) return lo;  // as flat as a uniform: the smallest λ allowed
  if (score(hi) >= 0.0) return hi;
  for (int i = 0; i < 60; ++i) {
    const double mid = std::sqrt(lo * hi);
    (score(mid) > 0.0 ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

// {σ₀, σ₁, z_short, λ_short, z_rand, dropout, per range, per incidence}
std::vector<double> estimate_beam_model(const ScanStats& s) {
  NormalEquations<2> sigma;
  for (std::size_t b = 0; b < kBins; ++b)
    if (s.hits[b] >= kMinBinHits)
      sigma.add(Eigen::Vector2d(1.0, s.sum_r[b] / s.hits[b]), std::sqrt(s.sum_sq[b] / s.hits[b]), s.hits[b]);
  const Eigen::Vector2d sg = sigma.nonnegative();
  const Eigen::Vector3d d = s.dropout.nonnegative();
  return {sg(0),
          sg(1),
          s.expected > 0.0 ? s.shorts / s.expected : 0.0,
          truncated_exponential_lambda(s.short_returns),
          s.readings > 0.0 ? s.randoms / s.readings : 0.0,
          d(0),
          d(1),
          d(2)};
}

// A noiseless cast of every beam of every fitting scan: r* (negative: nothing within range_max)
// and the cosine of the incidence.
struct Cast {
  float reading = 0.0f;
  float expected = -1.0f;
  float cos_incidence = 1.0f;
};

std::vector<std::vector<Cast>> cast_scans(const Dataset& dataset, const std::vector<Keyframe>& fitting,
                                          const localizer::OccupancyGrid& world) {
  b2World b2(b2Vec2(0.0f, 0.0f));
  sim::add_static_geometry(b2, sim::geometry_from_grid(world));
  sim::RayCaster caster(b2);
  std::vector<std::vector<Cast>> out;
  for (const Keyframe& k : fitting) {
    const localizer::LaserScan& scan = dataset.log.scans[k.scan_index].scan;
    const localizer::Pose2 laser = k.pose * scan.T_base_laser;
    const double r_max = std::min(scan.range_max_m, 1e4);
    std::vector<Cast> beams(scan.ranges_m.size());
    for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
      const double angle = laser.theta + scan.angle_min_rad + double(i) * scan.angle_increment_rad;
      const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
      Eigen::Vector2d normal(0.0, 0.0);
      const double hit = caster.cast(laser.translation(), direction, r_max, &normal);
      beams[i].reading = scan.valid(i) ? scan.ranges_m[i] : -1.0f;
      beams[i].expected = hit >= 0.0 && hit < r_max ? float(hit) : -1.0f;
      beams[i].cos_incidence = float(std::abs(direction.dot(normal)));
    }
    out.push_back(std::move(beams));
  }
  return out;
}

// The second pass's gate per bin from the first pass's σ.
std::array<double, kBins> gates_of(const std::vector<std::vector<Cast>>& casts) {
  std::array<double, kBins> n{}, sq{};
  for (const auto& scan : casts)
    for (const Cast& c : scan)
      if (c.reading >= 0.0f && c.expected >= 0.0f && std::abs(c.reading - c.expected) < kFirstGateM) {
        const std::size_t b = bin_of(c.expected);
        n[b] += 1.0;
        sq[b] += double(c.reading - c.expected) * double(c.reading - c.expected);
      }
  std::array<double, kBins> gate{};
  for (std::size_t b = 0; b < kBins; ++b)
    gate[b] = n[b] >= kMinBinHits ? std::max(kMinGateM, kGateSigmas * std::sqrt(sq[b] / n[b])) : kFirstGateM;
  return gate;
}

ScanStats classify(const std::vector<Cast>& scan, const std::array<double, kBins>& gate, double range_max) {
  ScanStats s;
  for (const Cast& c : scan) {
    s.readings += 1.0;
    const bool no_return = c.reading < 0.0f;
    if (c.expected < 0.0f) {
      if (!no_return) s.randoms += 1.0;
      continue;
    }
    const double r_star = c.expected, r = c.reading;
    s.expected += 1.0;
    s.dropout.add(Eigen::Vector3d(1.0, r_star / range_max, 1.0 - double(c.cos_incidence)), no_return ? 1.0 : 0.0);
    const std::size_t b = bin_of(r_star);
    if (no_return) {
      s.no_returns += 1.0;
    } else if (std::abs(r - r_star) <= gate[b]) {
      s.hits[b] += 1.0;
      s.sum_sq[b] += (r - r_star) * (r - r_star);
      s.sum_r[b] += r_star;
      s.residual_sum += r - r_star;
    } else if (r < r_star) {
      s.shorts += 1.0;
      s.short_returns.emplace_back(float(r), float(r_star));
    } else {
      s.randoms += 1.0;
    }
  }
  return s;
}

// The first scan's geometry, the median scan interval as the rate, the no-return value as the
// maximum range (the largest reading when there is none).
void read_geometry(const Dataset& dataset, SensorFit& fit) {
  const auto& scans = dataset.log.scans;
  const localizer::LaserScan& first = scans.front().scan;
  fit.beams = int(first.ranges_m.size());
  fit.first_angle_rad = first.angle_min_rad;
  fit.resolution_rad = first.angle_increment_rad;
  fit.T_base_laser = first.T_base_laser;
  std::vector<double> dt;
  float largest = 0.0f, smallest = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < scans.size(); ++i) {
    if (i > 0 && scans[i].ipc_stamp_s > scans[i - 1].ipc_stamp_s)
      dt.push_back(scans[i].ipc_stamp_s - scans[i - 1].ipc_stamp_s);
    for (const float r : scans[i].scan.ranges_m)
      if (std::isfinite(r) && r > 0.0f) {
        largest = std::max(largest, r);
        smallest = std::min(smallest, r);
      }
  }
  std::sort(dt.begin(), dt.end());
  fit.rate_hz = dt.empty() ? 10.0 : std::clamp(1.0 / dt[dt.size() / 2], 1.0, 100.0);
  // Every scan's range_max_m is its no-return value (stated in the line, or detected by the reader).
  const double no_return = first.range_max_m;
  fit.range_max_m = std::isfinite(no_return) && no_return > 0.0 ? no_return : double(largest) + 0.01;
  fit.range_min_m = smallest < largest ? std::max(0.0, double(smallest) - 0.005) : 0.0;
}

}  // namespace

SensorFit fit_sensor(const Dataset& dataset, const localizer::OccupancyGrid& world, const TwinConfig& config) {
  SensorFit fit;
  if (dataset.log.scans.empty()) throw LogError(dataset.folder + ": the log has no scans");
  read_geometry(dataset, fit);
  const std::vector<Keyframe> even = split_keyframes(dataset.keyframes).map;
  std::vector<Keyframe> fitting;
  const std::size_t every = std::max<std::size_t>(1, (even.size() + config.max_fit_scans - 1) / config.max_fit_scans);
  for (std::size_t k = 0; k < even.size(); k += every) fitting.push_back(even[k]);
  const auto casts = cast_scans(dataset, fitting, world);
  const auto gate = gates_of(casts);
  std::vector<ScanStats> stats;
  for (const auto& scan : casts) stats.push_back(classify(scan, gate, fit.range_max_m));
  const auto r = bootstrap<ScanStats>(stats, config.bootstrap, estimate_beam_model);
  Fitted* out[] = {&fit.range_sigma_m, &fit.range_sigma_per_m, &fit.short_rate,        &fit.short_lambda_per_m,
                   &fit.random_rate,   &fit.dropout,           &fit.dropout_per_range, &fit.dropout_per_incidence};
  for (std::size_t k = 0; k < r.size(); ++k) *out[k] = {r[k].first, r[k].second};
  ScanStats all;
  for (const ScanStats& s : stats) all += s;
  fit.scans = stats.size();
  fit.readings = std::size_t(all.readings);
  fit.hits = std::size_t(all.total_hits());
  fit.shorts = std::size_t(all.shorts);
  fit.randoms = std::size_t(all.randoms);
  fit.no_returns = std::size_t(all.no_returns);
  fit.mean_hit_residual_m = all.total_hits() > 0.0 ? all.residual_sum / all.total_hits() : 0.0;
  return fit;
}

}  // namespace hallway::harness

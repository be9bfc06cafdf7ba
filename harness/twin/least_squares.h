// The twin's fitting tools. Non-negative least squares: normal equations accumulated point by point
// (so bootstrap resamples add up per-scan sums), solved with every coefficient ≥ 0 by trying each
// subset of free coefficients (2^N for N ≤ 3) and keeping the feasible one of least residual.
// The bootstrap: estimates from the sum of resampled per-item statistics, a fixed seed, so a fit is
// deterministic.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <vector>

namespace hallway::harness {

template <int N>
struct NormalEquations {
  Eigen::Matrix<double, N, N> xtx = Eigen::Matrix<double, N, N>::Zero();
  Eigen::Matrix<double, N, 1> xty = Eigen::Matrix<double, N, 1>::Zero();
  double yty = 0.0;
  double weight = 0.0;

  void add(const Eigen::Matrix<double, N, 1>& x, double y, double w = 1.0) {
    xtx += w * x * x.transpose();
    xty += w * y * x;
    yty += w * y * y;
    weight += w;
  }
  NormalEquations& operator+=(const NormalEquations& o) {
    xtx += o.xtx;
    xty += o.xty;
    yty += o.yty;
    weight += o.weight;
    return *this;
  }

  // The coefficients ≥ 0 of least squared residual (all 0 without data).
  Eigen::Matrix<double, N, 1> nonnegative() const {
    Eigen::Matrix<double, N, 1> best = Eigen::Matrix<double, N, 1>::Zero();
    double best_residual = yty;
    for (int mask = 1; mask < (1 << N); ++mask) {
      std::array<int, N> free{};
      int k = 0;
      for (int j = 0; j < N; ++j)
        if (mask & (1 << j)) free[std::size_t(k++)] = j;
      Eigen::MatrixXd a(k, k);
      Eigen::VectorXd b(k);
      for (int r = 0; r < k; ++r) {
        b(r) = xty(free[std::size_t(r)]);
        for (int c = 0; c < k; ++c) a(r, c) = xtx(free[std::size_t(r)], free[std::size_t(c)]);
      }
      if (std::abs(a.determinant()) < 1e-12 * std::max(1.0, a.norm())) continue;
      const Eigen::VectorXd s = a.ldlt().solve(b);
      if ((s.array() < 0.0).any() || !s.allFinite()) continue;
      Eigen::Matrix<double, N, 1> beta = Eigen::Matrix<double, N, 1>::Zero();
      for (int r = 0; r < k; ++r) beta(free[std::size_t(r)]) = s(r);
      const double residual = yty - 2.0 * beta.dot(xty) + beta.dot(xtx * beta);
      if (residual < best_residual - 1e-15 * std::max(1.0, yty)) {
        best_residual = residual;
        best = beta;
      }
    }
    return best;
  }
};

// value: estimate(sum of all items); spread: the standard deviation of estimate(sum of a resample)
// over `resamples` resamples with replacement (0 without items or resamples).
template <class Stat>
std::vector<std::pair<double, double>> bootstrap(const std::vector<Stat>& items, int resamples,
                                                 const std::function<std::vector<double>(const Stat&)>& estimate) {
  Stat all{};
  for (const Stat& s : items) all += s;
  const std::vector<double> value = estimate(all);
  std::vector<double> sum(value.size(), 0.0), sum2(value.size(), 0.0);
  std::mt19937_64 rng(1);
  std::uniform_int_distribution<std::size_t> pick(0, items.empty() ? 0 : items.size() - 1);
  const int runs = items.empty() ? 0 : resamples;
  for (int b = 0; b < runs; ++b) {
    Stat s{};
    for (std::size_t i = 0; i < items.size(); ++i) s += items[pick(rng)];
    const std::vector<double> e = estimate(s);
    for (std::size_t k = 0; k < e.size(); ++k) {
      sum[k] += e[k];
      sum2[k] += e[k] * e[k];
    }
  }
  std::vector<std::pair<double, double>> out;
  for (std::size_t k = 0; k < value.size(); ++k) {
    const double mean = runs ? sum[k] / runs : 0.0;
    const double var = runs > 1 ? std::max(0.0, (sum2[k] - runs * mean * mean) / (runs - 1)) : 0.0;
    out.emplace_back(value[k], std::sqrt(var));
  }
  return out;
}

}  // namespace hallway::harness

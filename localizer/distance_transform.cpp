#include "localizer/distance_transform.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hallway::localizer {
namespace {

constexpr std::int32_t kNoSource = -1;

// Phase 1 (Meijster et al. 2002): per column, the distance in cells to the nearest source in that
// column, by one pass down and one up; the rows are walked in memory order.
std::vector<std::int32_t> column_distances(const std::vector<std::uint8_t>& source, int width, int height) {
  const std::size_t w = std::size_t(width);
  std::vector<std::int32_t> g(w * std::size_t(height));
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (source[i]) {
      g[i] = 0;
    } else {
      g[i] = i >= w && g[i - w] != kNoSource ? g[i - w] + 1 : kNoSource;
    }
  }
  for (std::size_t i = g.size() - w; i-- > 0;) {
    const std::int32_t below = g[i + w];
    if (below != kNoSource && (g[i] == kNoSource || below + 1 < g[i])) g[i] = below + 1;
  }
  return g;
}

std::int64_t floor_div(std::int64_t a, std::int64_t b) {  // b > 0
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

}  // namespace

std::vector<float> euclidean_distance_transform(const std::vector<std::uint8_t>& source, int width, int height) {
  const std::size_t n = std::size_t(std::max(width, 0)) * std::size_t(std::max(height, 0));
  std::vector<float> out(n, std::numeric_limits<float>::infinity());
  if (n == 0 || std::none_of(source.begin(), source.begin() + std::ptrdiff_t(n), [](std::uint8_t c) { return c != 0; }))
    return out;
  const std::vector<std::int32_t> g = column_distances(source, width, height);
  // Phase 2 (Meijster et al. 2002): along each row, the lower envelope of the parabolas
  // f_q(x) = (x − q)² + g(q)², sampled at the integer x only, so the separators are whole numbers
  // (floor division) and all arithmetic is in 64-bit integers: exact on any grid that fits in
  // memory. A column without a source has g = width + height, above every real distance.
  const std::int64_t none = std::int64_t(width) + height;
  const auto cols = std::size_t(width);
  std::vector<std::int64_t> g2(cols);
  std::vector<int> s(cols), t(cols);  // the envelope: its parabolas and the first x of each
  for (int row = 0; row < height; ++row) {
    const std::int32_t* gr = g.data() + std::size_t(row) * std::size_t(width);
    for (int q = 0; q < width; ++q) g2[std::size_t(q)] = gr[q] == kNoSource ? none * none : std::int64_t(gr[q]) * gr[q];
    auto f = [&](std::int64_t x, int q) { return (x - q) * (x - q) + g2[std::size_t(q)]; };
    auto separator = [&](int i, int u) {  // the last x where f_i ≤ f_u (i < u)
      return floor_div(std::int64_t(u) * u - std::int64_t(i) * i + g2[std::size_t(u)] - g2[std::size_t(i)],
                       2 * std::int64_t(u - i));
    };
    int k = 0;
    s[0] = 0;
    t[0] = 0;
    for (int u = 1; u < width; ++u) {
      while (k >= 0 && f(t[std::size_t(k)], s[std::size_t(k)]) > f(t[std::size_t(k)], u)) --k;
      if (k < 0) {
        k = 0;
        s[0] = u;
      } else {
        const std::int64_t w = 1 + separator(s[std::size_t(k)], u);
        if (w < width) {
          ++k;
          s[std::size_t(k)] = u;
          t[std::size_t(k)] = int(w);
        }
      }
    }
    float* o = out.data() + std::size_t(row) * std::size_t(width);
    for (int x = width - 1; x >= 0; --x) {
      o[x] = float(std::sqrt(double(f(x, s[std::size_t(k)]))));
      if (x == t[std::size_t(k)]) --k;
    }
  }
  return out;
}

}  // namespace hallway::localizer

// The score tables of Algorithm 1's multi-resolution search (declared in correlative_scan_matcher.h):
// the likelihood field quantized to 16 bits, and its max-pooled low-resolution levels.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "localizer/correlative_scan_matcher.h"

namespace hallway::localizer {

ScoreTable quantize(const std::vector<float>& likelihood) {
  ScoreTable out(likelihood.size());
  for (std::size_t i = 0; i < likelihood.size(); ++i)
    out[i] = std::uint16_t(std::lround(std::clamp(double(likelihood[i]), 0.0, 1.0) * kScoreScale));
  return out;
}

ScoreTable max_pool_forward(const ScoreTable& fine, int width, int height, int k) {
  ScoreTable out(fine.size(), 0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint16_t m = 0;
      for (int b = 0; b < k && y + b < height; ++b)
        for (int a = 0; a < k && x + a < width; ++a) m = std::max(m, fine[std::size_t(y + b) * width + x + a]);
      out[std::size_t(y) * width + x] = m;
    }
  }
  return out;
}

ScoreTable max_pool_step(const ScoreTable& table, int width, int height, int half) {
  ScoreTable rows(table.size()), out(table.size());
  auto at = [&](const ScoreTable& t, int x, int y) -> std::uint16_t {
    return x < width && y < height ? t[std::size_t(y) * width + x] : 0;
  };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      rows[std::size_t(y) * width + x] = std::max(at(table, x, y), at(table, x + half, y));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) out[std::size_t(y) * width + x] = std::max(at(rows, x, y), at(rows, x, y + half));
  return out;
}

}  // namespace hallway::localizer

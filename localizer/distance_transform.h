// The exact Euclidean distance transform under the likelihood field (Algorithm 1, line 3).
//
// Why not OpenCV's. cv::distanceTransform(DIST_L2, DIST_MASK_PRECISE) is exact only on small
// images: it holds squared column indices in float and int, so beyond about 33,000 cells on a side
// its distances are off and beyond 46,341 (√2³¹) they are NaN. A 2.8 km corridor at 0.05 m is
// 56,000 cells long: OpenCV's would make its whole likelihood field NaN. This is the two-pass
// algorithm of Meijster, Roerdink and Hesselink (2002): column distances, then along each row the
// lower envelope of parabolas sampled at whole cells, all in 64-bit integers (squared distances,
// separators by floor division), so it is exact on any grid that fits in memory and linear in its
// cells. Where OpenCV's is exact the two give the same floats (tests/harness/test_scaling.cpp).
#pragma once

#include <cstdint>
#include <vector>

namespace hallway::localizer {

// For every cell of a width x height row-major grid, the Euclidean distance in cells from its
// centre to the nearest source cell's centre (source[i] != 0); +infinity when there is none.
std::vector<float> euclidean_distance_transform(const std::vector<std::uint8_t>& source, int width, int height);

}  // namespace hallway::localizer

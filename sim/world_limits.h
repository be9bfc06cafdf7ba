// The limits every world is checked against when it is loaded: coordinates within ±10000 m, no
// feature shorter than Box2D keeps, a map image of at most 10^8 cells. A world outside them is an
// error naming its file and key, not a Box2D assertion or an allocation of gigabytes.
#pragma once

#include <box2d/b2_settings.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace hallway::sim {

inline constexpr double kMaxExtent = 10000.0;   // metres; keeps a typo from allocating a huge map
inline constexpr double kMaxMountOffset = 2.0;  // metres: a lidar mounted on the robot, not beside it
// The smallest edge Box2D keeps: polygon vertices closer than about 2 · b2_linearSlop (5 mm) are
// welded, and a polygon left with fewer than three vertices fails Box2D's assertions. Every wall,
// box, polygon edge and map cell is checked against this before it reaches Box2D.
inline constexpr double kMinFeature = 4.0 * b2_linearSlop;  // 0.02 m
inline const std::string kMinFeatureText = "0.02 m (Box2D welds shorter edges)";
// A map_server image may hold at most this many cells (10000 x 10000): its header is read first,
// so a header that claims 100000 x 100000 is refused by name before OpenCV allocates.
inline constexpr std::uint64_t kMaxMapCells = 100000000;
// A map's occupied cells become Box2D boxes, one per run of occupied cells along a row (about
// 0.5 kB each in Box2D): a fragmented map (a checkerboard) would make one per cell, 4.4 GB for
// 4000 x 4000. At most this many.
inline constexpr std::size_t kMaxMapBoxes = 500000;

}  // namespace hallway::sim

#include "sim/world_keys.h"

#include <box2d/b2_settings.h>

#include <string>

#include "sim/map_server.h"
#include "sim/world.h"
#include "sim/world_limits.h"

namespace hallway::sim {
namespace {

using K = config::KeySpec;

// A wall of a ±10000 m world is at most this long (its diagonal), m.
constexpr double kMaxWallLength = 28285.0;
const char* const kMinFeatureNote = "at least 0.02 m (Box2D welds shorter edges)";

const config::KeyBlock& opening_keys() {
  static const OpeningDef d;
  static const config::KeyBlock b{
      "walls.openings",
      "A door or gap in the wall, placed along it",
      {
          K::number("at", "m", 0.0)
              .must()
              .in(0.0, kMaxWallLength)
              .within("at most the wall's length; the opening must lie within the wall")
              .about("distance of the opening's centre from the wall's `from` end")
              .eg("1.5"),
          K::number("width", "m", d.width_m)
              .in(kMinFeature, kMaxWallLength)
              .within("at most the wall's length")
              .about("width of the opening along the wall")
              .eg("1.2"),
          K::number("recess", "m", d.recess_m)
              .in(0.0, 5.0)
              .also(std::string("0 or ") + kMinFeatureNote + "; needs the wall's side")
              .about("> 0: a closed door set back this far behind the wall face; 0: an open gap")
              .eg("0.15"),
          K::number("leaf_thickness", "m", d.leaf_thickness_m)
              .in(kMinFeature, 1.0)
              .about("thickness of the door leaf of a recessed door")
              .eg("0.04"),
      }};
  return b;
}

const config::KeyBlock& wall_keys() {
  static const WallDef w;
  static const config::KeyBlock b{
      "walls",
      "A straight wall (a world's, or a scenario's clutter): its face runs from `from` to `to`, its body on `side`",
      {
          K::numbers("from", 2, "m")
              .must()
              .in(-kMaxExtent, kMaxExtent)
              .about("start of the wall face [x, y]")
              .eg("[0, 1.1]"),
          K::numbers("to", 2, "m")
              .must()
              .in(-kMaxExtent, kMaxExtent)
              .also(std::string("the wall ") + kMinFeatureNote + " long")
              .about("end of the wall face [x, y]")
              .eg("[70, 1.1]"),
          K::number("thickness", "m", w.thickness_m)
              .in(kMinFeature, 5.0)
              .about("thickness of the wall's body behind its face")
              .eg("0.1"),
          K::choice("side", "center", {"left", "right", "center"})
              .about("where the body lies, walking from -> to (center: on both sides of the line)")
              .eg("left"),
          K::maps("openings", opening_keys()).about("doors and gaps; they must not overlap").eg("[{at: 5, width: 1}]"),
      }};
  return b;
}

const config::KeyBlock& box_keys() {
  static const config::KeyBlock b{
      "boxes",
      "A rectangular obstacle (a world's, or a scenario's clutter)",
      {
          K::numbers("center", 2, "m").must().in(-kMaxExtent, kMaxExtent).about("centre [x, y]").eg("[12.5, -0.65]"),
          K::numbers("size", 2, "m").must().in(kMinFeature, 2.0 * kMaxExtent).about("[length, width]").eg("[0.5, 0.5]"),
          K::number("yaw_deg", "deg", 0.0).in(-360.0, 360.0).about("rotation counter-clockwise").eg("8"),
      }};
  return b;
}

const config::KeyBlock& cylinder_keys() {
  static const config::KeyBlock b{
      "cylinders",
      "A round obstacle, a pillar or a bin (a world's, or a scenario's clutter)",
      {
          K::numbers("center", 2, "m").must().in(-kMaxExtent, kMaxExtent).about("centre [x, y]").eg("[27.5, 0.8]"),
          K::number("radius", "m", 0.0).must().above(0.0, 100.0).about("radius").eg("0.15"),
      }};
  return b;
}

const config::KeyBlock& polygon_keys() {
  static const config::KeyBlock b{
      "polygons",
      "A convex polygon obstacle (a world's, or a scenario's clutter); split a concave one into several",
      {
          K::points("points", "m")
              .must()
              .in(-kMaxExtent, kMaxExtent)
              .also("3 to " + std::to_string(b2_maxPolygonVertices) + " points, convex, every edge " + kMinFeatureNote)
              .about("the corners [[x, y], ...], in either turning direction")
              .eg("[[0, 0], [1, 0], [0.5, 1]]"),
      }};
  return b;
}

std::vector<config::KeySpec> primitive_rows() {
  return {
      K::maps("walls", wall_keys()).about("straight walls").eg("[{from: [0, 1], to: [10, 1]}]"),
      K::maps("boxes", box_keys()).about("rectangular obstacles").eg("[{center: [2, 0], size: [0.5, 0.5]}]"),
      K::maps("cylinders", cylinder_keys()).about("round obstacles").eg("[{center: [3, 0.5], radius: 0.2}]"),
      K::maps("polygons", polygon_keys()).about("convex obstacles").eg("[{points: [[0, 0], [1, 0], [0.5, 1]]}]"),
  };
}

config::KeySpec name_row() {
  return K::text("name", "")
      .no_default()
      .about("the world's name in reports (default: the file name without .yaml)")
      .eg("corridor70");
}

// map_server's own keys (http://wiki.ros.org/map_server, "YAML format"); its defaults for the
// thresholds, since a map_server YAML may leave them out.
std::vector<config::KeySpec> map_server_rows() {
  return {
      K::text("image", "").must().about("the PGM or PNG image, relative to the YAML's folder").eg("office_map.pgm"),
      K::number("resolution", "m", 0.0)
          .must()
          .in(kMinFeature, 10.0)
          .also("the image within ±10000 m and 10^8 cells")
          .about("size of one pixel (cell)")
          .eg("0.05"),
      K::numbers("origin", 3, "m, m, rad")
          .must()
          .also("x and y within ±10000 m; yaw must be 0 (a rotated origin is not supported)")
          .about("pose of the lower-left pixel [x, y, yaw]")
          .eg("[-10, -10, 0]"),
      K::number("occupied_thresh", "", kMapOccupiedThresh)
          .in(0.0, 1.0)
          .about("occupancy above this: occupied")
          .eg("0.7"),
      K::number("free_thresh", "", kMapFreeThresh)
          .in(0.0, 1.0)
          .also("at most occupied_thresh")
          .about("occupancy below this: free (between the thresholds: unknown)")
          .eg("0.25"),
      K::integer("negate", 0).in(0, 1).about("1: white is occupied (occupancy = value / 255)").eg("1"),
      K::choice("mode", "trinary", {"trinary"})
          .about("map_server's interpretation: trinary (occupied, free, unknown) is the one hallway reads; scale "
                 "and raw are refused rather than read as trinary")
          .eg("trinary"),
  };
}

}  // namespace

const config::KeyBlock& primitive_keys() {
  static const config::KeyBlock b{"clutter", "Static shapes as in a world file", primitive_rows()};
  return b;
}

const config::KeyBlock& world_keys() {
  static const config::KeyBlock b = [] {
    config::KeyBlock w{
        "world", "A world of primitives (give walls, boxes, cylinders or polygons, at least one)", {name_row()}};
    for (auto& k : primitive_rows()) w.keys.push_back(k);
    return w;
  }();
  return b;
}

const config::KeyBlock& world_map_server_keys() {
  static const config::KeyBlock b = [] {
    config::KeyBlock w{
        "world (map_server)", "A world given as a ROS map_server map (a world with `image:`)", {name_row()}};
    for (auto& k : map_server_rows()) w.keys.push_back(k);
    return w;
  }();
  return b;
}

const config::KeyBlock& map_server_keys() {
  static const config::KeyBlock b{"map_server", "A ROS map_server YAML", map_server_rows()};
  return b;
}

}  // namespace hallway::sim

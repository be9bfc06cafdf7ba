// World and map files as input (sim/world_loader.h, sim/map_server.h): geometry Box2D would assert
// on, and a map_server image whose header claims too many cells, are refused by the loader naming
// file and key, before Box2D or the image reader sees them.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "config/config_error.h"
#include "sim/world_loader.h"
#include "test_support.h"

using namespace hallway;

TEST_CASE("geometry Box2D would assert on is rejected by the world loader, naming file and key", "[sim][world]") {
  test::TempDir dir("tiny_geometry");
  auto error_of = [&](const std::string& text) {
    const std::string path = dir.file("w.yaml");
    test::write_file(path, text);
    try {
      sim::load_world(path);
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string walls = "walls:\n  - {from: [0, 0], to: [5, 0]}\n";
  struct Case {
    std::string text, key;
  };
  const Case cases[] = {
      {"walls:\n  - {from: [0, 0], to: [0.0000011, 0]}\n", "to"},
      {"walls:\n  - {from: [0, 0], to: [5, 0], thickness: 0.000001}\n", "thickness"},
      {walls + "boxes:\n  - {center: [1, 1], size: [0.000000001, 1]}\n", "size"},
      {walls + "polygons:\n  - {points: [[0, 0], [1, 0], [1, 0.001]]}\n", "points"},
      // Edges of at least 2 cm but 1e-7 m high (Box2D's b2PolygonShape::Set aborted), and a star
      // whose every turn is to the left (it passed as convex).
      {walls + "polygons:\n  - {points: [[5, 2], [6, 2], [5.5, 2.0000001]]}\n", "wide in every direction"},
      {walls +
           "polygons:\n  - {points: [[1, 0], [-0.809, 0.588], [0.309, -0.951], [0.309, 0.951], [-0.809, -0.588]]}\n",
       "cross each other"},
      {"walls:\n  - {from: [0, 0], to: [5, 0], openings: [{at: 2.4995, width: 4.999}]}\n", "openings"},
      {"image: m.pgm\nresolution: 0.001\norigin: [0, 0, 0]\n", "resolution"},
      {"image: m.pgm\nresolution: 0.05\norigin: [1e300, 0, 0]\n", "origin"},
  };
  for (const Case& c : cases) {
    const std::string message = error_of(c.text);
    INFO(c.text << " -> " << message);
    CHECK(message.find(dir.file("w.yaml")) != std::string::npos);
    CHECK(message.find(c.key) != std::string::npos);
  }
}

TEST_CASE("a map_server image whose header claims too many cells is refused by name before it is read",
          "[sim][world]") {
  test::TempDir dir("huge_map");
  const std::string yaml = "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  test::write_file(dir.file("w.yaml"), yaml);
  auto error_of = [&]() {
    try {
      sim::load_world(dir.file("w.yaml"));
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  test::write_file(dir.file("m.pgm"), "P5\n# a comment\n100000 100000\n255\n");
  std::string message = error_of();
  INFO(message);
  CHECK(message.find("w.yaml") != std::string::npos);
  CHECK(message.find("'image'") != std::string::npos);
  CHECK(message.find("100000 x 100000") != std::string::npos);
  // A PNG header is read the same way (IHDR width and height).
  std::string png("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\x01\x86\xa0\0\x01\x86\xa0", 24);
  test::write_file(dir.file("m.pgm"), png);
  CHECK(error_of().find("100000 x 100000") != std::string::npos);
  // 8000 x 8000 at 5 m per cell is within the cell limit but 40 km wide.
  test::write_file(dir.file("w.yaml"), "image: m.pgm\nresolution: 5\norigin: [0, 0, 0]\n");
  test::write_file(dir.file("m.pgm"), "P5 8000 8000 255\n");
  CHECK(error_of().find("beyond the ±10000 m") != std::string::npos);
}

#include <random>
#include <string>

#include "port_posix/maps/grid_map.h"
#include "tests/support/catch.h"

using namespace safepath::posix;

TEST_CASE("MovingAI maps: '.', 'G', 'S' free, everything else blocked", "[posix][maps]") {
  const auto r = parse_map_text("type octile\nheight 2\nwidth 4\nmap\n.GS@\nTWO.\n", MapLoadOptions{});
  REQUIRE(r.ok);
  CHECK(r.map.width == 4);
  CHECK(r.map.height == 2);
  CHECK_FALSE(r.map.is_blocked(0, 0));
  CHECK_FALSE(r.map.is_blocked(1, 0));
  CHECK_FALSE(r.map.is_blocked(2, 0));
  CHECK(r.map.is_blocked(3, 0));
  CHECK(r.map.is_blocked(0, 1));
  CHECK(r.map.is_blocked(1, 1));
  CHECK(r.map.is_blocked(2, 1));
  CHECK_FALSE(r.map.is_blocked(3, 1));
  const auto crlf = parse_map_text("type octile\r\nheight 1\r\nwidth 2\r\nmap\r\n.@\r\n", MapLoadOptions{});
  REQUIRE(crlf.ok);
  CHECK(crlf.map.is_blocked(1, 0));
}

TEST_CASE("Malformed MovingAI maps are refused with a reason", "[posix][maps]") {
  const MapLoadOptions o;
  const char* bad[] = {
      "type octile\nheight 2\nwidth 2\nmap\n..\n",          // missing row
      "type octile\nheight 2\nwidth 2\nmap\n..\n...\n",     // long row
      "type octile\nheight x\nwidth 2\nmap\n..\n..\n",      // bad number
      "type octile\nheight 0\nwidth 2\nmap\n",              // zero size
      "type octile\nwidth 2\nheight 2\nmap\n..\n..\n",      // header order
      "type octile\nheight 2\nwidth 2\n..\n..\n",           // no 'map'
      "type octile\nheight 1\nwidth 1\nmap\n.\ngarbage\n",  // trailing text
      "hello",                                              // unknown format
      "",
  };
  for (const char* text : bad) {
    INFO(text);
    const auto r = parse_map_text(text, o);
    CHECK_FALSE(r.ok);
    CHECK_FALSE(r.error.empty());
    CHECK(r.error.find('\n') == std::string::npos);
  }
}

TEST_CASE("Maps larger than the compiled capacity are refused, not truncated", "[posix][maps]") {
  MapLoadOptions o;
  o.max_width = 8;
  o.max_height = 8;
  const auto r = parse_map_text("type octile\nheight 9\nwidth 2\nmap\n", o);
  REQUIRE_FALSE(r.ok);
  CHECK(r.error.find("largest compiled planner capacity is 8x8") != std::string::npos);
  const auto huge = parse_map_text("type octile\nheight 999999999\nwidth 2\nmap\n", o);
  CHECK_FALSE(huge.ok);
  const auto pgm = parse_map_text("P5 100 3 255\n", o);
  CHECK_FALSE(pgm.ok);
}

TEST_CASE("PGM maps, ASCII and binary, dark pixels blocked by a threshold", "[posix][maps]") {
  MapLoadOptions o;
  const auto ascii = parse_map_text("P2\n# comment\n3 2\n255\n0 128 255\n127 200 10\n", o);
  REQUIRE(ascii.ok);
  CHECK(ascii.map.is_blocked(0, 0));
  CHECK_FALSE(ascii.map.is_blocked(1, 0));
  CHECK_FALSE(ascii.map.is_blocked(2, 0));
  CHECK(ascii.map.is_blocked(0, 1));
  CHECK(ascii.map.is_blocked(2, 1));
  std::string binary = "P5\n2 2\n255\n";
  binary += std::string("\x00\xff\x80\x10", 4);
  const auto b = parse_map_text(binary, o);
  REQUIRE(b.ok);
  CHECK(b.map.is_blocked(0, 0));
  CHECK_FALSE(b.map.is_blocked(1, 0));
  CHECK_FALSE(b.map.is_blocked(0, 1));
  CHECK(b.map.is_blocked(1, 1));
  o.pgm_threshold = 0.9;
  const auto strict = parse_map_text(binary, o);
  CHECK(strict.map.is_blocked(0, 1));
  std::string wide = "P5 1 1 65535\n";
  wide += std::string("\xff\x00", 2);
  const auto w = parse_map_text(wide, MapLoadOptions{});
  REQUIRE(w.ok);
  CHECK_FALSE(w.map.is_blocked(0, 0));
  CHECK_FALSE(parse_map_text("P5 2 2 255\n\x01", o).ok);     // truncated raster
  CHECK_FALSE(parse_map_text("P2 2 1 255\n0 300\n", o).ok);  // above maxval
  CHECK_FALSE(parse_map_text("P2 2 1 255\n0\n", o).ok);      // missing pixel
}

TEST_CASE("Random and mutated map files never crash the loader", "[posix][maps][fuzz]") {
  std::mt19937 rng(99);
  const std::string seeds[] = {"type octile\nheight 3\nwidth 3\nmap\n...\n.@.\n...\n", "P2 3 2 255\n0 1 2\n3 4 5\n",
                               std::string("P5 2 2 255\n\x00\x01\x02\x03", 15)};
  for (int i = 0; i < 3000; ++i) {
    std::string text = seeds[i % 3];
    const int edits = 1 + static_cast<int>(rng() % 6);
    for (int e = 0; e < edits && !text.empty(); ++e) {
      const std::size_t at = rng() % text.size();
      switch (rng() % 3) {
        case 0:
          text[at] = static_cast<char>(rng() % 256);
          break;
        case 1:
          text.erase(at, 1 + rng() % 3);
          break;
        default:
          text.insert(at, 1, static_cast<char>("0123456789 \n.@P#-"[rng() % 18]));
          break;
      }
    }
    const auto r = parse_map_text(text, MapLoadOptions{});
    if (r.ok) {
      REQUIRE(r.map.width >= 1);
      REQUIRE(r.map.blocked.size() == static_cast<std::size_t>(r.map.width) * r.map.height);
    } else {
      REQUIRE_FALSE(r.error.empty());
    }
  }
}

TEST_CASE("to_map_text writes a MovingAI map that reads back to the same cells", "[posix][map]") {
  const auto r = parse_map_text("type octile\nheight 2\nwidth 4\nmap\n.GS@\nTWO.\n", MapLoadOptions{});
  REQUIRE(r.ok);
  const std::string text = to_map_text(r.map);
  CHECK(text == "type octile\nheight 2\nwidth 4\nmap\n...@\n@@@.\n");
  const auto back = parse_map_text(text, MapLoadOptions{});
  REQUIRE(back.ok);
  CHECK(back.map.width == r.map.width);
  CHECK(back.map.height == r.map.height);
  CHECK(back.map.blocked == r.map.blocked);
}

#include <catch2/catch.hpp>

#include <memory>

#include "core/planner.h"
#include "port_posix/cli/planner_capacity.h"
#include "port_posix/maps/map_generators.h"
#include "tests/support/oracle.h"

using namespace safepath;

TEST_CASE("EDT equals brute force on random maps, border counting as obstacle", "[core][edt]") {
  auto planner = std::make_unique<Planner<40, 30>>();
  for (std::uint32_t seed = 1; seed <= 60; ++seed) {
    const int w = 1 + static_cast<int>(seed * 7 % 40);
    const int h = 1 + static_cast<int>(seed * 11 % 30);
    const double density = (seed % 5) * 0.08;
    const auto map = posix::random_blocks_map(w, h, density, seed);
    posix::load_obstacles(*planner, map);
    planner->update_map();
    const auto expected = test::brute_force_edt(map);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        INFO("seed " << seed << " cell " << x << "," << y);
        REQUIRE(planner->clearance(Cell{x, y}) * planner->clearance(Cell{x, y}) ==
                Approx(expected[static_cast<std::size_t>(y) * w + x]).margin(1e-9));
      }
    }
  }
}

TEST_CASE("EDT of an empty map is the distance to the map edge", "[core][edt]") {
  auto planner = std::make_unique<Planner<9, 5>>();
  planner->update_map();
  CHECK(planner->clearance(Cell{0, 0}) == Approx(1.0));
  CHECK(planner->clearance(Cell{4, 2}) == Approx(3.0));  // 3 rows to the top or bottom border
  CHECK(planner->clearance(Cell{1, 2}) == Approx(2.0));
}

TEST_CASE("C-space growth blocks cells closer than the robot radius", "[core][edt]") {
  auto planner = std::make_unique<Planner<21, 21>>();
  HnnParams params;
  params.robot_radius_cells = 2.5;
  REQUIRE(planner->set_params(params) == ParamCheck::ok);
  planner->set_obstacle(Cell{10, 10}, true);
  planner->update_map();
  CHECK(planner->blocked(Cell{10, 12}));   // d = 2
  CHECK(planner->blocked(Cell{12, 11}));   // d = sqrt(5) = 2.24
  CHECK_FALSE(planner->blocked(Cell{12, 12}));  // d = 2.83
  CHECK_FALSE(planner->blocked(Cell{13, 10}));  // d = 3
  CHECK(planner->blocked(Cell{0, 5}));     // d = 1 to the border
  CHECK_FALSE(planner->obstacle(Cell{10, 12}));
}

TEST_CASE("EDT is exact on open maps too (lower-envelope rows)", "[core][edt]") {
  // Few obstacles: rows have large vertical distances, so the envelope
  // path runs instead of the windowed search.
  auto planner = std::make_unique<Planner<120, 90>>();
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    const auto map = posix::random_blocks_map(120, 90, 0.002 * seed, seed);
    posix::load_obstacles(*planner, map);
    planner->update_map();
    const auto expected = test::brute_force_edt(map);
    for (int y = 0; y < 90; ++y) {
      for (int x = 0; x < 120; ++x) {
        INFO("seed " << seed << " cell " << x << "," << y);
        REQUIRE(planner->clearance(Cell{x, y}) * planner->clearance(Cell{x, y}) ==
                Approx(expected[static_cast<std::size_t>(y) * 120 + x]).margin(1e-9));
      }
    }
  }
}

#include <catch2/catch.hpp>

#include "core/occupancy_grid.h"

using safepath::HimmGrid;

namespace {
auto ignore = [](int, int) {};
}

TEST_CASE("HIMM: +3 at the range cell on the axis, -1 along the axis before it", "[core][himm]") {
  HimmGrid<30, 10> g;
  for (int x = 2; x < 10; ++x) {
    for (int k = 0; k < 2; ++k) g.update(0.5, 5.5, 0.0, 20.0, 25.0, ignore);  // pre-load the axis: nothing
  }
  // Raise cells 3..8 on the axis once by hand through an echo each.
  g.update(0.5, 5.5, 0.0, 9.5, 15.0, ignore);  // echo at 9.5 cells: the hit lies in cell 10 (half a cell beyond)
  CHECK(g.certainty(10, 5) == 3);
  CHECK(g.certainty(9, 5) == 0);
  g.update(0.5, 5.5, 0.0, 9.5, 15.0, ignore);
  CHECK(g.certainty(10, 5) == 6);
  // An echo further away lowers the cell it passes through.
  g.update(0.5, 5.5, 0.0, 14.5, 15.0, ignore);
  CHECK(g.certainty(10, 5) == 5);
  CHECK(g.certainty(15, 5) == 3);
}

TEST_CASE("HIMM growth-rate operator adds half of each neighbour and clips at 15", "[core][himm]") {
  HimmGrid<20, 20> g;
  for (int k = 0; k < 3; ++k) g.update(0.5, 10.5, 0.0, 9.5, 15.0, ignore);  // cell (10,10) -> 3, 3+3, ...
  const int centre = g.certainty(10, 10);
  // A hit next to it: 0 + 3 + centre / 2.
  g.update(0.5, 11.5, 0.0, 9.5, 15.0, ignore);
  CHECK(g.certainty(10, 11) == 3 + centre / 2);
  for (int k = 0; k < 20; ++k) g.update(0.5, 10.5, 0.0, 9.5, 15.0, ignore);
  CHECK(g.certainty(10, 10) == 15);
}

TEST_CASE("HIMM: readings at or beyond the limit clear but mark nothing, the robot's cells stay free", "[core][himm]") {
  HimmGrid<30, 10> g;
  int flips = 0;
  auto count = [&flips](int, int) { ++flips; };
  for (int k = 0; k < 4; ++k) g.update(0.5, 5.5, 0.0, 9.5, 15.0, count);
  CHECK(g.occupied(10, 5));
  CHECK(flips == 1);
  g.update(0.5, 5.5, 0.0, 15.0, 15.0, count);  // at the limit: no mark at 15, and 10 is lowered
  CHECK(g.certainty(15, 5) == 0);
  CHECK(g.certainty(10, 5) == 11);
  g.clear_disc(10.5, 5.5, 2.5, count);  // the robot drove there
  CHECK(g.certainty(10, 5) == 0);
  CHECK_FALSE(g.occupied(10, 5));
  CHECK(flips == 2);
}

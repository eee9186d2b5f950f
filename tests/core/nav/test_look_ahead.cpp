// The follower's aim point (core/nav/look_ahead.h): the chord from the
// robot to the chosen path cell keeps to free C-space and, inside the
// keep-out zone, comes no nearer an obstacle than the path itself does.
// Measured in the closed-loop campaign: most approaches below the 50 mm
// margin came from chords that cut the bend round a wall end.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "core/nav/look_ahead.h"
#include "core/plan/planner.h"
#include "tests/support/catch.h"

using namespace safepath;

namespace {

// A map of lone obstacle cells with the planner's reading of it: C-space
// by the centre rule (squared distance to an obstacle centre below
// radius_sq blocked), distances by brute force, and a given path.
struct FakePlanner {
  struct Path {
    std::size_t cells;
    std::size_t size() const { return cells; }
  };
  std::vector<Cell> obstacles;
  std::vector<Cell> route;
  std::uint32_t radius_sq = 9;  // 3 cells: 0.3 m at 0.1 m
  std::uint32_t keepout_sq = 0;

  std::uint32_t clearance_sq(Cell c) const {
    std::uint32_t best = 1u << 20;
    for (const Cell& o : obstacles) {
      const auto dx = static_cast<std::uint32_t>(c.x > o.x ? c.x - o.x : o.x - c.x);
      const auto dy = static_cast<std::uint32_t>(c.y > o.y ? c.y - o.y : o.y - c.y);
      if (dx * dx + dy * dy < best) best = dx * dx + dy * dy;
    }
    return best;
  }
  bool blocked(Cell c) const { return c.x < 0 || c.y < 0 || c.x >= 40 || c.y >= 40 || clearance_sq(c) < radius_sq; }
  std::uint32_t keepout_below_sq() const { return keepout_sq; }
  Path path() const { return Path{route.size()}; }
  Cell path_cell(std::size_t i) const { return route[i]; }
};

GridPose centre_of(Cell c) { return GridPose{(c.x + 0.5) * 0.1, (c.y + 0.5) * 0.1, 0.0}; }

// Round a post at (10, 10), every cell at least 4 cells from it (squared
// 16 to 20): outside the keep-out zone (below 14) all the way.
FakePlanner round_the_post() {
  FakePlanner p;
  p.obstacles = {{10, 10}};
  p.route = {{14, 10}, {14, 11}, {14, 12}, {13, 13}, {12, 14}, {11, 14}, {10, 14}};
  return p;
}

}  // namespace

TEST_CASE("Look-ahead: a straight path is aimed at the full look-ahead", "[core][navigator][look_ahead]") {
  FakePlanner p;
  p.obstacles = {{0, 0}};
  p.keepout_sq = 14;
  for (int x = 10; x < 20; ++x) p.route.push_back(Cell{x, 20});
  CHECK(look_ahead_index(p, centre_of(Cell{10, 20}), 0.1, 4) == 4);
  CHECK(look_ahead_index(p, centre_of(Cell{10, 20}), 0.1, 20) == 9);  // the path's end
  p.route.resize(1);
  CHECK(look_ahead_index(p, centre_of(Cell{10, 20}), 0.1, 4) == 0);
}

TEST_CASE("Look-ahead: the chord round a wall end keeps the path's margin", "[core][navigator][look_ahead]") {
  FakePlanner p = round_the_post();
  const GridPose robot = centre_of(p.route[0]);
  // Without a zone only C-space counts: the chord to (12, 14) passes
  // (13, 11) and (13, 12), 3.2 and 3.6 cells from the post, legal by the
  // centre rule.
  CHECK(look_ahead_index(p, robot, 0.1, 4) == 4);
  // With the zone those cells are nearer the post than the path comes:
  // the robot aims at (14, 12), straight down its column.
  p.keepout_sq = 14;
  CHECK(look_ahead_index(p, robot, 0.1, 4) == 2);
}

TEST_CASE("Look-ahead: inside the zone the chord comes no nearer than the path", "[core][navigator][look_ahead]") {
  FakePlanner p;
  p.obstacles = {{10, 10}};
  p.keepout_sq = 14;
  // A new obstacle put the robot's cell (13, 9) in the zone (squared 10);
  // the path leaves it to the right, 4 cells and more from the post. Every
  // chord beyond the first cell crosses (13, 10), squared 9: the robot
  // aims at the first cell, away from the post.
  p.route = {{13, 9}, {14, 10}, {14, 11}, {14, 12}, {13, 13}};
  CHECK(look_ahead_index(p, centre_of(p.route[0]), 0.1, 4) == 1);
  // A passage the path itself takes through the zone, at (13, 8) (squared
  // 13): the chord may come that near. The chord to (14, 10) crosses (13, 8)
  // and (14, 8), (14, 9), all at 13 or more.
  p.route = {{13, 6}, {13, 7}, {13, 8}, {14, 9}, {14, 10}, {14, 11}};
  CHECK(look_ahead_index(p, centre_of(p.route[0]), 0.1, 4) == 4);
}

TEST_CASE("Look-ahead: a chord through a blocked cell is never taken", "[core][navigator][look_ahead]") {
  FakePlanner p;
  p.obstacles = {{10, 10}};
  // Round the post at the C-space bound (squared 9 to 13); the chord to
  // (12, 13) clips (12, 11), squared 5: blocked. The robot aims at (13, 12).
  p.route = {{13, 9}, {13, 10}, {13, 11}, {13, 12}, {12, 13}, {11, 13}, {10, 13}};
  REQUIRE(p.blocked(Cell{12, 11}));
  CHECK(look_ahead_index(p, centre_of(p.route[0]), 0.1, 4) == 3);
}

// The real planner on random posts, with the navigator's parameters
// (C-space 3 cells, the surface rule's zone): wherever the robot stands on
// the path, every half-cell sample of the chosen chord is free C-space and,
// past the robot's own cell, no nearer an obstacle than the path up to the
// chosen cell inside the zone.
TEST_CASE("Look-ahead: on planned paths the chosen chord keeps to C-space and the path's floor",
          "[core][navigator][look_ahead]") {
  using P = Planner<48, 48>;
  auto planner = std::make_unique<P>();
  HnnParams params;
  params.robot_radius_cells = 3.0;
  params.keepout_radius_cells = surface_clearance_radius_cells(3.0);
  params.keepout_strength = 10.0;
  REQUIRE(planner->set_params(params) == ParamCheck::ok);
  REQUIRE(planner->keepout_below_sq() == 14);
  std::mt19937 rng(5);
  int chords = 0, shortened = 0;
  for (int map = 0; map < 30; ++map) {
    planner->resize(48, 48);
    std::uniform_int_distribution<int> cell(8, 39);
    for (int k = 0; k < 6; ++k) planner->set_obstacle(Cell{cell(rng), cell(rng)}, true);
    const Cell start{2 + map % 4, 3}, goal{44, 44 - map % 5};
    SweepBudget budget;
    budget.until_converged = true;
    if (planner->plan(start, goal, budget) != PlanStatus::ok) continue;
    const std::size_t cells = planner->path().size();
    // Stand on every path cell in turn (a fresh plan from there has the same path onwards).
    std::vector<Cell> route;
    for (std::size_t i = 0; i < cells; ++i) route.push_back(planner->path_cell(i));
    for (std::size_t from = 0; from + 2 < route.size(); ++from) {
      if (planner->plan(route[from], goal, budget) != PlanStatus::ok) continue;
      const GridPose robot = centre_of(route[from]);
      const std::size_t ahead = look_ahead_index(*planner, robot, 0.1, 4);
      REQUIRE(ahead >= 1);
      ++chords;
      if (ahead < std::min<std::size_t>(4, planner->path().size() - 1)) ++shortened;
      std::uint32_t floor_sq = planner->keepout_below_sq();
      for (std::size_t k = 1; k <= ahead; ++k) {
        const std::uint32_t sq = planner->clearance_sq(planner->path_cell(k));
        if (sq < floor_sq) floor_sq = sq;
      }
      // The chord's half-cell samples, as look_ahead.h walks them.
      const Cell to = planner->path_cell(ahead);
      const float x0 = static_cast<float>(robot.x_m) / 0.1f, y0 = static_cast<float>(robot.y_m) / 0.1f;
      const float dx = static_cast<float>(to.x) + 0.5f - x0, dy = static_cast<float>(to.y) + 0.5f - y0;
      const int steps = static_cast<int>(std::fmax(std::fabs(dx), std::fabs(dy)) * 2.0f) + 1;
      for (int s = 1; s <= steps; ++s) {
        const Cell c{static_cast<int>(x0 + dx / static_cast<float>(steps) * static_cast<float>(s)),
                     static_cast<int>(y0 + dy / static_cast<float>(steps) * static_cast<float>(s))};
        if (c.x == route[from].x && c.y == route[from].y) continue;
        CHECK(!planner->blocked(c));
        CHECK(planner->clearance_sq(c) >= floor_sq);
      }
    }
  }
  CHECK(chords > 200);
  CHECK(shortened > 0);  // the rule did something on these maps
}

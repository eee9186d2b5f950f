#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

#include "core/plan/planner.h"
#include "port_posix/cli/planner_capacity.h"
#include "port_posix/maps/map_generators.h"
#include "tests/support/catch.h"
#include "tests/support/oracle.h"

using namespace safepath;

namespace {

// Every cell's squared clearance equals the oracle's (row-major,
// map-sized), saturated at `top` (a value that large means "at least").
template <typename P>
void require_clearances(const P& planner, const posix::GridMap& map, const std::vector<double>& expected,
                        std::uint32_t seed, double top = HUGE_VAL) {
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      INFO("seed " << seed << " cell " << x << "," << y << " saturation " << top);
      REQUIRE(planner.clearance(Cell{x, y}) * planner.clearance(Cell{x, y}) ==
              Approx(std::min(top, expected[static_cast<std::size_t>(y) * map.width + x])).margin(1e-9));
    }
  }
}

// The fast layout's distances as a planner with these parameters keeps
// them: exact (keep_exact_distances), or saturated just beyond what the
// parameters read (the default). Returns the saturation.
template <typename P>
double set_distances(P& planner, bool exact, double radius_cells = 0.0, double dsafe_cells = 5.0) {
  HnnParams params;
  params.robot_radius_cells = radius_cells;
  params.dsafe_cells = dsafe_cells;
  REQUIRE(planner.set_params(params) == ParamCheck::ok);
  planner.keep_exact_distances(exact);
  return exact ? HUGE_VAL : static_cast<double>(P::needed_saturation(params, 65535.0));
}

}  // namespace

TEST_CASE("EDT equals brute force on random maps, border counting as obstacle", "[core][edt]") {
  auto planner = std::make_unique<Planner<40, 30>>();
  // Exact, and saturated at 25 (the defaults), 64 (r 3.2, Dsafe 8) and 9.
  const auto [exact, radius, dsafe] = GENERATE(std::make_tuple(true, 0.0, 5.0), std::make_tuple(false, 0.0, 5.0),
                                               std::make_tuple(false, 3.2, 8.0), std::make_tuple(false, 0.0, 3.0));
  const double top = set_distances(*planner, exact, radius, dsafe);
  for (std::uint32_t seed = 1; seed <= 60; ++seed) {
    const int w = 1 + static_cast<int>(seed * 7 % 40);
    const int h = 1 + static_cast<int>(seed * 11 % 30);
    const double density = (seed % 5) * 0.08;
    const auto map = posix::random_blocks_map(w, h, density, seed);
    posix::load_obstacles(*planner, map);
    planner->commit_map_edits();
    require_clearances(*planner, map, test::brute_force_edt(map), seed, top);
  }
}

TEST_CASE("EDT of an empty map is the distance to the map edge", "[core][edt]") {
  auto planner = std::make_unique<Planner<9, 5>>();
  planner->commit_map_edits();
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
  planner->commit_map_edits();
  CHECK(planner->blocked(Cell{10, 12}));        // d = 2
  CHECK(planner->blocked(Cell{12, 11}));        // d = sqrt(5) = 2.24
  CHECK_FALSE(planner->blocked(Cell{12, 12}));  // d = 2.83
  CHECK_FALSE(planner->blocked(Cell{13, 10}));  // d = 3
  CHECK(planner->blocked(Cell{0, 5}));          // d = 1 to the border
  CHECK_FALSE(planner->obstacle(Cell{10, 12}));
}

TEST_CASE("EDT is exact on open maps too (lower-envelope rows)", "[core][edt]") {
  // Few obstacles: rows have large vertical distances, so the envelope
  // path runs instead of the windowed search.
  // Saturated (the default), every row is finished by the lanes within a
  // few steps instead; both must be exact where they say so.
  auto planner = std::make_unique<Planner<120, 90>>();
  const bool exact = GENERATE(true, false);
  const double top = set_distances(*planner, exact);
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    const auto map = posix::random_blocks_map(120, 90, 0.002 * seed, seed);
    posix::load_obstacles(*planner, map);
    planner->commit_map_edits();
    require_clearances(*planner, map, test::brute_force_edt(map), seed, top);
  }
}

namespace {

// Squared distance from every cell to the nearest obstacle cell or the
// border ring, by brute force over the obstacles only (fast on sparse maps).
std::vector<double> sparse_brute_force_edt(const posix::GridMap& map) {
  std::vector<std::pair<int, int>> obstacles;
  for (int y = -1; y <= map.height; ++y) {
    for (int x = -1; x <= map.width; ++x) {
      const bool ring = x < 0 || y < 0 || x >= map.width || y >= map.height;
      if (ring || map.is_blocked(x, y)) obstacles.emplace_back(x, y);
    }
  }
  std::vector<double> out(static_cast<std::size_t>(map.width) * map.height);
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      double best = 1e18;
      for (const auto& o : obstacles) {
        const double dx = o.first - x, dy = o.second - y;
        best = std::min(best, dx * dx + dy * dy);
      }
      out[static_cast<std::size_t>(y) * map.width + x] = best;
    }
  }
  return out;
}

}  // namespace

TEST_CASE("EDT is exact where the nearest obstacle is more than 100 cells away (rows the host's lanes leave)",
          "[core][edt]") {
  // The fast layout finishes a row in 16-bit lanes only when no cell is
  // further than 100 cells from its nearest obstacle, and tries only rows
  // with at most 100 columns further than that. These maps hold cells up to
  // 111 cells away, in rows of both kinds: they must fall back and be exact.
  // Saturated, the same maps check the clamped column distances: far
  // columns read as reach() and every row finishes in the lanes.
  constexpr int kW = 260, kH = 221;
  auto planner = std::make_unique<Planner<kW, kH>>();
  const auto [exact, dsafe] =
      GENERATE(std::make_pair(true, 5.0), std::make_pair(false, 5.0), std::make_pair(false, 32.0));
  const double top = set_distances(*planner, exact, 0.0, dsafe);
  std::mt19937 rng(7);
  for (std::uint32_t seed = 0; seed <= 4; ++seed) {
    posix::GridMap map{kW, kH, std::vector<std::uint8_t>(kW * kH, 0)};
    const auto block = [&map](int x, int y) { map.blocked[static_cast<std::size_t>(y) * kW + x] = 1; };
    if (seed == 4) {
      // Row 110: columns 100-199 open (111 cells from the edge), column 49
      // blocked there, every other column blocked 100 rows above and below.
      // Only 100 columns are far, yet cell (150, 110)'s nearest obstacle
      // (column 49, 101 cells) lies beyond the lanes' 100 steps.
      for (int x = 0; x < kW; ++x) {
        if (x >= 100 && x < 200) continue;
        block(x, 10);
        block(x, 210);
      }
      block(49, 110);
    }
    // Seeds 1-3: 6 * seed obstacles within 8 cells of the map's edge.
    for (std::uint32_t k = 0; seed < 4 && k < 6 * seed; ++k) {
      const bool vertical_edge = rng() % 2 == 0;
      const int along = static_cast<int>(rng() % (vertical_edge ? kH : kW));
      const int depth = static_cast<int>(rng() % 8);
      const bool far_side = rng() % 2 == 0;
      if (vertical_edge) block(far_side ? kW - 1 - depth : depth, along);
      if (!vertical_edge) block(along, far_side ? kH - 1 - depth : depth);
    }
    posix::load_obstacles(*planner, map);
    planner->commit_map_edits();
    const auto expected = sparse_brute_force_edt(map);
    REQUIRE(*std::max_element(expected.begin(), expected.end()) > 100.0 * 100.0);
    require_clearances(*planner, map, expected, seed, top);
  }
}

TEST_CASE("The fast layout's 16-bit distances are exact to 255 cells and saturate beyond", "[core][edt]") {
  // 600 x 600 cells: the centre lies 300 cells from the edge, whose square
  // does not fit 16 bits.
  auto planner = std::make_unique<Planner<600, 600>>();
  set_distances(*planner, true);
  planner->commit_map_edits();
  CHECK(planner->clearance(Cell{299, 299}) == Approx(std::sqrt(65535.0)));
  CHECK(planner->clearance(Cell{254, 299}) == Approx(255.0));  // 255^2 = 65025, exact
  CHECK(planner->clearance(Cell{100, 299}) == Approx(101.0));
  planner->set_obstacle(Cell{299, 299}, true);
  planner->commit_map_edits();
  CHECK(planner->clearance(Cell{299, 419}) == Approx(120.0));
  CHECK(planner->clearance(Cell{299, 299}) == 0.0);
}

TEST_CASE("Compact planners' windowed map updates equal a full recompute after every edit", "[core][edt]") {
  constexpr int kW = 120, kH = 90;
  using Compact = Planner<kW, kH, kW * kH, 15, PlannerMemory::compact>;
  auto incremental = std::make_unique<Compact>();
  auto full = std::make_unique<Compact>();
  auto exact = std::make_unique<Planner<kW, kH>>();
  exact->keep_exact_distances(true);  // unsaturated distances
  // Saturation follows the parameters (max of ceil(r^2), ceil(Dsafe^2)):
  // 25 (reach 5), 1 (reach 1), 225 (reach 15) and 241 (reach 16).
  const auto [radius, dsafe] = GENERATE(std::make_pair(2.5, 5.0), std::make_pair(0.0, 0.0), std::make_pair(3.2, 15.0),
                                        std::make_pair(15.5, 15.0));
  HnnParams params;
  params.robot_radius_cells = radius;
  params.dsafe_cells = dsafe;
  REQUIRE(incremental->set_params(params) == ParamCheck::ok);
  REQUIRE(full->set_params(params) == ParamCheck::ok);
  REQUIRE(exact->set_params(params) == ParamCheck::ok);
  const double saturated_clearance = std::sqrt(static_cast<double>(Compact::needed_saturation(params)));
  INFO("radius " << radius << " dsafe " << dsafe << " saturation " << Compact::needed_saturation(params));
  std::mt19937 rng(11);
  std::size_t windowed_edits = 0;
  const int rounds = radius == 2.5 ? 300 : 100;
  for (int round = 0; round < rounds; ++round) {
    // A burst of edits close together (a sonar sweep), sometimes spread out.
    const int cx = static_cast<int>(rng() % kW), cy = static_cast<int>(rng() % kH);
    const int spread = round % 7 == 0 ? 40 : 3;
    const int edits = 1 + static_cast<int>(rng() % 6);
    for (int k = 0; k < edits; ++k) {
      const Cell c{cx + static_cast<int>(rng() % (2 * spread + 1)) - spread,
                   cy + static_cast<int>(rng() % (2 * spread + 1)) - spread};
      const bool obstacle = rng() % 3 != 0;
      incremental->set_obstacle(c, obstacle);
      full->set_obstacle(c, obstacle);
      exact->set_obstacle(c, obstacle);
    }
    exact->commit_map_edits();
    incremental->commit_map_edits();
    windowed_edits += incremental->last_map_update_cells() < static_cast<std::size_t>((kW + 2) * (kH + 2)) ? 1 : 0;
    full->force_full_replan();
    full->commit_map_edits();
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        const Cell c{x, y};
        INFO("round " << round << " cell " << x << "," << y);
        REQUIRE(incremental->clearance(c) == full->clearance(c));
        REQUIRE(incremental->blocked(c) == full->blocked(c));
        for (int d = 0; d < 8; ++d) REQUIRE(incremental->move_legal(c, d) == full->move_legal(c, d));
        // Saturation changes no C-space cell and no clearance below it.
        REQUIRE(full->blocked(c) == exact->blocked(c));
        REQUIRE(full->clearance(c) == std::min(exact->clearance(c), saturated_clearance));
      }
    }
  }
  CHECK(windowed_edits > static_cast<std::size_t>(rounds * 2 / 3));
}

TEST_CASE("Saturated distances give the fast layout the same fields, paths and path clearances as exact ones",
          "[core][edt][planner]") {
  // The weights, C-space and keep-out zone read squared distances only
  // below the saturation (needed_saturation), so every decision must be
  // the same bit for bit; path_min_clearance stays exact by searching when
  // the whole path lies beyond the saturation.
  constexpr int kW = 90, kH = 70;
  auto exact = std::make_unique<Planner<kW, kH>>();
  auto saturated = std::make_unique<Planner<kW, kH>>();
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    HnnParams params;
    params.robot_radius_cells = (seed % 4) * 0.9;
    params.dsafe_cells = 2.0 + static_cast<double>(seed % 7);
    params.keepout_radius_cells = seed % 3 == 0 ? params.robot_radius_cells + 0.8 : 0.0;
    REQUIRE(exact->set_params(params) == ParamCheck::ok);
    REQUIRE(saturated->set_params(params) == ParamCheck::ok);
    exact->keep_exact_distances(true);
    posix::GridMap map = seed % 4 == 0   ? posix::maze_map(kW, kH, 4, seed)
                         : seed % 4 == 1 ? posix::rooms_map(kW, kH, 20, 5, seed)
                         : seed % 4 == 2 ? posix::random_blocks_map(kW, kH, 0.01 * (seed % 9), seed)
                                         : posix::random_rectangles_map(kW, kH, 3, 8, seed);
    posix::load_obstacles(*exact, map);
    posix::load_obstacles(*saturated, map);
    // Start and goal: the free cells farthest apart along the diagonal.
    Cell start{-1, -1}, goal{-1, -1};
    for (int k = 0; k < kW && start.x < 0; ++k)
      for (int y = 0; y < kH && start.x < 0; ++y)
        if (!map.is_blocked(k, y)) start = Cell{k, y};
    for (int k = kW - 1; k >= 0 && goal.x < 0; --k)
      for (int y = kH - 1; y >= 0 && goal.x < 0; --y)
        if (!map.is_blocked(k, y)) goal = Cell{k, y};
    INFO("seed " << seed);
    const PlanStatus a = exact->plan(start, goal, SweepBudget{});
    const PlanStatus b = saturated->plan(start, goal, SweepBudget{});
    REQUIRE(a == b);
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        const Cell c{x, y};
        REQUIRE(exact->blocked(c) == saturated->blocked(c));
        REQUIRE(exact->potential(c).mantissa == saturated->potential(c).mantissa);
        REQUIRE(exact->potential(c).exponent == saturated->potential(c).exponent);
      }
    }
    REQUIRE(exact->path().size() == saturated->path().size());
    for (std::size_t i = 0; i < exact->path().size(); ++i) REQUIRE(exact->path_cell(i) == saturated->path_cell(i));
    if (a != PlanStatus::ok) continue;
    CHECK(exact->path_min_clearance() == saturated->path_min_clearance());
  }
  // An open map: start and goal far from every wall, so the whole path
  // lies beyond the saturation and its clearance needs the search.
  posix::GridMap open{kW, kH, std::vector<std::uint8_t>(kW * kH, 0)};
  REQUIRE(exact->set_params(HnnParams{}) == ParamCheck::ok);
  REQUIRE(saturated->set_params(HnnParams{}) == ParamCheck::ok);
  exact->keep_exact_distances(true);
  posix::load_obstacles(*exact, open);
  posix::load_obstacles(*saturated, open);
  REQUIRE(exact->plan(Cell{30, 35}, Cell{60, 35}, SweepBudget{}) == PlanStatus::ok);
  REQUIRE(saturated->plan(Cell{30, 35}, Cell{60, 35}, SweepBudget{}) == PlanStatus::ok);
  CHECK(saturated->clearance(Cell{45, 35}) == Approx(5.0));  // saturated at Dsafe = 5
  CHECK(saturated->path_min_clearance() == exact->path_min_clearance());
  CHECK(saturated->path_min_clearance() > 20.0);
}

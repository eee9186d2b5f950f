#include <algorithm>
#include <cmath>
#include <memory>
#include <type_traits>

#include "core/plan/planner.h"
#include "port_posix/cli/planner_capacity.h"
#include "port_posix/maps/map_generators.h"
#include "tests/support/catch.h"
#include "tests/support/oracle.h"

using namespace safepath;

namespace {

using FastSmall = Planner<18, 14>;
using CompactSmall = Planner<18, 14, 18 * 14, 15, PlannerMemory::compact>;
using CompactFpuSmall = Planner<18, 14, 18 * 14, 15, PlannerMemory::compact_fpu>;

// The fast field's float mantissas agree with the reference to float
// precision; the compact field truncates to 16 bits per update, so its
// error in ln x grows with the number of updates between a cell and the
// target (about 2^-15 each), hence a margin per BFS class. The paged
// field rounds as the fast one does; across a page seam it drops terms
// below 2^-25 of the largest, at most once per class.
template <typename P>
double log_margin(int bfs_class) {
  if constexpr (std::is_same_v<P, FastSmall>) return 2e-5;
  if constexpr (std::is_same_v<P, CompactFpuSmall>) return 2e-5 + 1e-6 * (1 + bfs_class);
  return 2e-5 + 1.5e-4 * (1 + bfs_class);
}

// Returns the widest span of log2 x seen on a map (binary orders).
template <typename P>
double compare_with_reference(double ks, double dsafe, double A, int sweeps, bool converge) {
  auto planner = std::make_unique<P>();
  double widest_span = 0.0;
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    const auto map = posix::random_blocks_map(18, 14, 0.12 + 0.02 * (seed % 6), seed);
    const Cell goal = posix::nearest_free(map, static_cast<int>(seed % 18), static_cast<int>(seed * 3 % 14));
    const Cell start = posix::nearest_free(map, 17 - goal.x, 13 - goal.y);
    posix::load_obstacles(*planner, map);
    HnnParams p;
    p.ks = ks;
    p.dsafe_cells = dsafe;
    p.A = A;
    REQUIRE(planner->set_params(p) == ParamCheck::ok);
    SweepBudget budget;
    budget.sweeps = static_cast<std::uint32_t>(sweeps);
    budget.until_converged = converge;
    budget.tolerance = 1e-7f;
    const PlanStatus status = planner->plan(start, goal, budget);
    REQUIRE(status != PlanStatus::bad_params);
    if (status != PlanStatus::ok) continue;  // no sweeps run without a path
    // The reference sweeps in the planner's order, after checking that it
    // is a CDT order: every reachable cell once, by non-decreasing BFS class.
    std::vector<int> bfs_order;
    const auto dist = test::bfs4(map, goal.x, goal.y, &bfs_order);
    REQUIRE(planner->reachable_count() == bfs_order.size());
    std::vector<int> order;
    std::vector<char> seen(dist.size(), 0);
    for (std::size_t q = 0; q < planner->reachable_count(); ++q) {
      const Cell c = planner->sweep_order_cell(q);
      const int i = c.y * 18 + c.x;
      REQUIRE(dist[static_cast<std::size_t>(i)] >= 0);
      REQUIRE_FALSE(seen[static_cast<std::size_t>(i)]);
      seen[static_cast<std::size_t>(i)] = 1;
      if (!order.empty()) REQUIRE(dist[static_cast<std::size_t>(order.back())] <= dist[static_cast<std::size_t>(i)]);
      order.push_back(i);
    }
    test::ReferenceParams rp;
    rp.ks = ks;
    rp.dsafe = dsafe;
    rp.A = A;
    const auto x = test::reference_field(map, goal.x, goal.y, rp, order, converge ? 400 : sweeps);
    double lowest = 0.0;
    for (int y = 0; y < 14; ++y) {
      for (int cx = 0; cx < 18; ++cx) {
        const double ref = x[static_cast<std::size_t>(y) * 18 + cx];
        const double got = planner->log_potential(Cell{cx, y});
        INFO("seed " << seed << " cell " << cx << "," << y << " ref " << ref);
        if (ref == 0.0) {
          REQUIRE(got == -HUGE_VAL);
        } else {
          REQUIRE(ref > 1e-300);  // the reference itself must not have underflowed
          REQUIRE(got == Approx(std::log(ref)).margin(log_margin<P>(dist[static_cast<std::size_t>(y) * 18 + cx])));
          lowest = std::min(lowest, std::log2(ref));
        }
      }
    }
    widest_span = std::max(widest_span, planner->potential(goal).log2() - lowest);
  }
  return widest_span;
}

}  // namespace

TEMPLATE_TEST_CASE("Field after 1 and 2 sweeps equals a double-precision Gauss-Seidel reference", "[core][hnn]",
                   FastSmall, CompactSmall, CompactFpuSmall) {
  compare_with_reference<TestType>(5.0, 5.0, 32.0, 1, false);
  compare_with_reference<TestType>(5.0, 5.0, 32.0, 2, false);
  compare_with_reference<TestType>(0.0, 5.0, 16.0, 2, false);
  // A steep decay: x spans more than page 0's 218 binary orders below the
  // target (hnn_field_paged.h), so the paged field crosses page seams.
  CHECK(compare_with_reference<TestType>(5.0, 5.0, 256.0, 2, false) > 218.0);
}

TEMPLATE_TEST_CASE("Converged field equals the double-precision equilibrium", "[core][hnn]", FastSmall, CompactSmall,
                   CompactFpuSmall) {
  compare_with_reference<TestType>(5.0, 5.0, 32.0, 0, true);
  compare_with_reference<TestType>(10.0, 4.0, 12.0, 0, true);
  compare_with_reference<TestType>(0.0, 0.0, 32.0, 0, true);
  CHECK(compare_with_reference<TestType>(5.0, 5.0, 256.0, 0, true) > 218.0);
}

TEST_CASE("The steep-decay reference case spans more than one page of the paged field", "[core][hnn]") {
  // Page 0 holds 218 binary orders below the target (hnn_field_paged.h).
  auto planner = std::make_unique<CompactFpuSmall>();
  HnnParams params;
  params.A = 4096.0;
  REQUIRE(planner->set_params(params) == ParamCheck::ok);
  REQUIRE(planner->plan(Cell{0, 0}, Cell{17, 13}, SweepBudget{}) == PlanStatus::ok);
  const ExtFloat near = planner->potential(Cell{17, 13});
  const ExtFloat far = planner->potential(Cell{0, 0});
  REQUIRE_FALSE(far.is_zero());
  CHECK(near.log2() - far.log2() > 218.0);
}

TEST_CASE("The potential never underflows: a 385x385 maze with a 20,000-step path", "[core][hnn][underflow]") {
  auto map = posix::maze_map(385, 385, 1, 3);
  // The farthest cell from a corner by BFS gives a long unique path.
  const Cell corner = posix::nearest_free(map, 1, 1);
  const auto dist = test::bfs4(map, corner.x, corner.y);
  int far = 0;
  for (std::size_t i = 0; i < dist.size(); ++i) {
    if (dist[i] > dist[static_cast<std::size_t>(far)]) far = static_cast<int>(i);
  }
  REQUIRE(dist[static_cast<std::size_t>(far)] >= 20000);
  const Cell goal{far % 385, far / 385};
  auto planner = std::make_unique<Planner<385, 385>>();
  posix::load_obstacles(*planner, map);
  SweepBudget budget;  // 2 sweeps
  REQUIRE(planner->plan(corner, goal, budget) == PlanStatus::ok);
  CHECK(planner->path().size() == static_cast<std::size_t>(dist[static_cast<std::size_t>(far)]) + 1);
  // Every reached cell has a positive potential and an ascending neighbour.
  CHECK(planner->count_cells_without_ascent() == 0);
  CHECK(std::isfinite(planner->log_potential(corner)));
  CHECK(planner->log_potential(corner) < -20000.0);  // far below double's range, still exact
}

// The three layouts provide what the planner uses of a field; a type that
// lacks an operation is not taken for one.
namespace {
struct FieldWithoutSweep {
  using Index = std::uint16_t;
  static constexpr double kExponentRangeBits = 1.0;
  void set_params(const HnnParams&) {}
  void clear() {}
  void reset(std::size_t, std::size_t) {}
  void map_changed(std::int32_t, std::int32_t, std::int32_t, std::int32_t) {}
  ExtFloat potential(std::size_t) const { return ExtFloat{}; }
  ExtFloat contribution(std::size_t, int) const { return ExtFloat{}; }
};
}  // namespace
static_assert(is_potential_field<HnnField<16, 16, 8>, std::uint16_t>::value, "fast layout");
static_assert(is_potential_field<FixedHnnField<16, 16, 8>, std::uint8_t>::value, "fixed-point layout");
static_assert(is_potential_field<PagedHnnField<16, 16, 8>, std::uint8_t>::value, "paged-float layout");
static_assert(!is_potential_field<FieldWithoutSweep, std::uint8_t>::value, "no sweep: not a field");

// Two sweeps in one pass (HnnField::sweep_pair, which the planner runs for
// every pair of budgeted sweeps) leave every cell's potential bit for bit as
// one sweep per decision does, twice: the second decision keeps the field and
// the order (same map, start and goal). On every kind of generated map, 2 and
// 3 sweeps, whole-map and bounded orders, with and without the safety and
// unknown-space weights.
TEST_CASE("two sweeps in one pass equal two sweeps one after the other, bit for bit") {
  constexpr int kSize = 48;
  using P = Planner<kSize, kSize>;
  auto paired = std::make_unique<P>();
  auto single = std::make_unique<P>();
  int compared = 0;
  for (std::uint32_t seed = 1; seed <= 60; ++seed) {
    const auto map = seed % 3 == 0   ? posix::maze_map(kSize, kSize, 1 + seed % 3, seed)
                     : seed % 3 == 1 ? posix::random_blocks_map(kSize, kSize, 0.1 + 0.02 * (seed % 10), seed)
                                     : posix::rooms_map(kSize, kSize, 11, 3, seed);
    const Cell goal = posix::nearest_free(map, static_cast<int>(seed * 7 % kSize), static_cast<int>(seed * 3 % kSize));
    const Cell start = posix::nearest_free(map, kSize - 1 - goal.x, kSize - 1 - goal.y);
    HnnParams params;
    params.ks = seed % 2 == 0 ? 5.0 : 0.0;
    params.ku = seed % 4 == 1 ? 1.0 : 0.0;
    for (P* planner : {paired.get(), single.get()}) {
      posix::load_obstacles(*planner, map);
      REQUIRE(planner->set_params(params) == ParamCheck::ok);
      for (int x = 0; x < kSize; x += 3) {  // a trail, so that ku matters
        if (!map.is_blocked(x, kSize / 2)) planner->set_proven(Cell{x, kSize / 2});
      }
    }
    const std::uint32_t sweeps = 2 + seed % 2;
    SweepBudget budget;
    budget.sweeps = sweeps;
    budget.classes_beyond_start = seed % 5 == 0 ? 4 : SweepBudget::kWholeMap;
    const PlanStatus status = paired->plan(start, goal, budget);
    SweepBudget one = budget;
    one.sweeps = 1;
    PlanStatus single_status = PlanStatus::no_path;
    for (std::uint32_t s = 0; s < sweeps; ++s) single_status = single->plan(start, goal, one);
    REQUIRE(status == single_status);
    if (status != PlanStatus::ok) continue;
    REQUIRE(paired->reachable_count() == single->reachable_count());
    for (int y = 0; y < kSize; ++y) {
      for (int x = 0; x < kSize; ++x) {
        const ExtFloat a = paired->potential(Cell{x, y});
        const ExtFloat b = single->potential(Cell{x, y});
        REQUIRE(a.exponent == b.exponent);
        REQUIRE(a.mantissa == b.mantissa);
      }
    }
    REQUIRE(paired->path().size() == single->path().size());
    ++compared;
  }
  CHECK(compared >= 50);
}

// The lag is what makes the pass exact: with the second sweep one place
// behind the first, the first reads cells the second has already raised,
// and the field comes out different (here, on an open map).
TEST_CASE("two sweeps in one pass: a lag below three classes changes the field") {
  constexpr int kSize = 24;
  using Shape = GridShape<kSize, kSize>;
  auto flags = std::make_unique<std::uint8_t[]>(Shape::kPaddedCells);
  auto dist_sq = std::make_unique<std::uint16_t[]>(Shape::kPaddedCells);
  // Open map: the border blocked, every inner cell with all four diagonals legal.
  for (std::size_t i = 0; i < Shape::kPaddedCells; ++i) {
    const Cell c = Shape::cell(i);
    const bool inside = c.x >= 0 && c.y >= 0 && c.x < kSize && c.y < kSize;
    flags[i] = inside ? static_cast<std::uint8_t>(0xF0u | cell_flag::kProven) : cell_flag::kObstacle;
    dist_sq[i] = inside ? 65535 : 0;
  }
  // A CDT order from the centre (4-connected BFS) and its largest class.
  std::vector<Shape::Index> order{Shape::index(Cell{kSize / 2, kSize / 2})};
  std::vector<int> class_of(Shape::kPaddedCells, -1);
  class_of[order[0]] = 0;
  for (std::size_t head = 0; head < order.size(); ++head) {
    for (int k = 0; k < kOrthogonalCount; ++k) {
      const std::size_t j = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(order[head]) + Shape::kOffset[k]);
      if ((flags[j] & cell_flag::kObstacle) || class_of[j] >= 0) continue;
      class_of[j] = class_of[order[head]] + 1;
      order.push_back(static_cast<Shape::Index>(j));
    }
  }
  std::vector<std::size_t> class_size(static_cast<std::size_t>(class_of[order.back()]) + 1, 0);
  for (const auto i : order) ++class_size[static_cast<std::size_t>(class_of[i])];
  const std::size_t largest = *std::max_element(class_size.begin(), class_size.end());
  auto sequential = std::make_unique<HnnField<kSize, kSize, 8>>();
  auto paired = std::make_unique<HnnField<kSize, kSize, 8>>();
  HnnParams params;
  params.ks = 0.0;
  for (auto* field : {sequential.get(), paired.get()}) {
    field->set_params(params);
    field->clear();
  }
  for (int s = 0; s < 2; ++s) (void)sequential->sweep<false>(order.data(), order.size(), flags.get(), dist_sq.get());
  const auto differing = [&]() {
    std::size_t n = 0;
    for (const auto i : order) {
      const ExtFloat a = sequential->potential(i), b = paired->potential(i);
      if (a.exponent != b.exponent || a.mantissa != b.mantissa) ++n;
    }
    return n;
  };
  paired->sweep_pair(order.data(), order.size(), flags.get(), dist_sq.get(), 3 * largest);
  CHECK(differing() == 0);
  paired->clear();
  paired->sweep_pair(order.data(), order.size(), flags.get(), dist_sq.get(), 1);
  CHECK(differing() > 0);
}

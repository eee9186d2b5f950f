#include <cstdint>
#include <random>
#include <vector>

#include "core/plan/path.h"
#include "core/plan/step_path.h"
#include "tests/support/catch.h"

using namespace safepath;

namespace {

// Two grids: 16-bit indices (small) and 32-bit ones (the host's).
template <typename Shape>
void check_random_walks() {
  constexpr std::size_t kCapacity = 200;  // not a multiple of the checkpoint spacing
  StepPath<Shape, kCapacity> steps;
  PathBuffer<typename Shape::Index, kCapacity> indices;
  std::mt19937 rng(7);
  for (int walk = 0; walk < 50; ++walk) {
    steps.clear();
    indices.clear();
    Cell at{static_cast<std::int32_t>(rng() % Shape::kWidth), static_cast<std::int32_t>(rng() % Shape::kHeight)};
    const std::size_t length = 1 + rng() % kCapacity;
    for (std::size_t i = 0; i < length; ++i) {
      REQUIRE(steps.push(Shape::index(at)));
      REQUIRE(indices.push(Shape::index(at)));
      // Any of the 8 directions that stays on the grid (revisits allowed).
      for (;;) {
        const int k = static_cast<int>(rng() % kNeighbourCount);
        const std::int32_t offset = Shape::kOffset[k];
        const std::int32_t dx = offset == 1 || offset == Shape::kStride + 1 || offset == -Shape::kStride + 1    ? 1
                                : offset == -1 || offset == Shape::kStride - 1 || offset == -Shape::kStride - 1 ? -1
                                                                                                                : 0;
        const std::int32_t dy = (offset - dx) / Shape::kStride;
        const Cell next{at.x + dx, at.y + dy};
        if (next.x < 0 || next.y < 0 || next.x >= Shape::kWidth || next.y >= Shape::kHeight) continue;
        at = next;
        break;
      }
    }
    REQUIRE(steps.size() == length);
    for (std::size_t i = 0; i < length; ++i) REQUIRE(steps[i] == indices[i]);
  }
}

}  // namespace

TEST_CASE("step path: any 8-connected walk reads back cell for cell, on 16- and 32-bit grids") {
  check_random_walks<GridShape<40, 30>>();
  check_random_walks<GridShape<600, 500>>();
}

TEST_CASE("step path: refuses a cell that is not a neighbour of the last, and any cell when full") {
  using Shape = GridShape<20, 20>;
  StepPath<Shape, 3> path;
  REQUIRE(path.push(Shape::index(Cell{5, 5})));
  CHECK_FALSE(path.push(Shape::index(Cell{7, 5})));  // two cells away
  CHECK_FALSE(path.push(Shape::index(Cell{5, 7})));  // two rows down
  CHECK_FALSE(path.push(Shape::index(Cell{7, 6})));  // a knight's move
  CHECK_FALSE(path.push(Shape::index(Cell{3, 4})));
  CHECK_FALSE(path.push(Shape::index(Cell{5, 5})));  // the same cell is no step
  CHECK(path.size() == 1);
  REQUIRE(path.push(Shape::index(Cell{6, 6})));
  REQUIRE(path.push(Shape::index(Cell{6, 7})));
  CHECK_FALSE(path.push(Shape::index(Cell{6, 8})));  // full
  CHECK(path.size() == 3);
  CHECK(path[0] == Shape::index(Cell{5, 5}));
  CHECK(path[1] == Shape::index(Cell{6, 6}));
  CHECK(path[2] == Shape::index(Cell{6, 7}));
  path.clear();
  CHECK(path.empty());
  REQUIRE(path.push(Shape::index(Cell{0, 0})));  // a new start anywhere
  CHECK(path[0] == Shape::index(Cell{0, 0}));
}

TEST_CASE("step path: the host planner's path costs under a byte per cell of capacity") {
  using Shape = GridShape<512, 512>;
  constexpr std::size_t kCells = 512u * 512u;
  CHECK(sizeof(StepPath<Shape, kCells>) < kCells);
  CHECK(sizeof(PathBuffer<Shape::Index, kCells>) >= 4 * kCells);
}

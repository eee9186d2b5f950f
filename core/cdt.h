// Constrained distance transform (paper, Section V, step 1): a 4-connected
// breadth-first search from the target over free cells. Its queue is the
// sweep order of CDTGSIM (cells by non-decreasing distance class); cells it
// never reaches have no feasible path to the target.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/grid.h"

namespace safepath {

template <int W, int H>
class ConstrainedDistance {
 public:
  using Shape = GridShape<W, H>;
  using Index = typename Shape::Index;
  static constexpr Index kUnreached = Shape::kNoIndex;
  static constexpr Index kWall = static_cast<Index>(Shape::kNoIndex - 1);  // blocked: never enters the search

  ConstrainedDistance() {
    for (std::size_t i = 0; i < Shape::kPaddedCells; ++i) class_[i] = kWall;
  }

  // flags: padded cell flags; cells with any cell_flag::kBlocked bit are walls.
  // Only the top-left `columns` x `rows` of the padded grid are searched (a
  // smaller map is walled in at its own edge). Returns the number of
  // reachable cells (0 if the target itself is blocked).
  std::size_t compute(const std::uint8_t* flags, Index target, std::size_t columns = Shape::kStride,
                      std::size_t rows = H + 2) {
    // Walls are marked in class_ itself so the search tests one array.
    for (std::size_t y = 0; y < rows; ++y) {
      const std::size_t row = y * static_cast<std::size_t>(Shape::kStride);
      for (std::size_t i = row; i < row + columns; ++i) class_[i] = (flags[i] & cell_flag::kBlocked) ? kWall : kUnreached;
    }
    order_count_ = 0;
    max_class_ = 0;
    if (class_[target] == kWall) return 0;
    class_[target] = 0;
    order_[order_count_++] = target;
    // Every free cell enters the queue at most once: the loop is bounded by W*H.
    std::size_t class_end = 1;  // the queue holds all of the next class once head reaches this
    for (std::size_t head = 0; head < order_count_; ++head) {
      if (head == class_end) {
        interleave(head, order_count_);
        class_end = order_count_;
      }
      const Index cell = order_[head];
      const Index next_class = static_cast<Index>(class_[cell] + 1);
      for (int direction = 0; direction < kOrthogonalCount; ++direction) {
        const Index neighbour = static_cast<Index>(cell + Shape::kOffset[direction]);
        if (class_[neighbour] != kUnreached) continue;
        class_[neighbour] = next_class;
        order_[order_count_++] = neighbour;
      }
    }
    max_class_ = class_[order_[order_count_ - 1]];
    return order_count_;
  }

  std::size_t reachable_count() const { return order_count_; }
  const Index* order() const { return order_; }
  // BFS distance to the target; kUnreached for unreachable or blocked cells.
  Index class_of(Index padded_index) const { return reachable(padded_index) ? class_[padded_index] : kUnreached; }
  bool reachable(Index padded_index) const { return class_[padded_index] < kWall; }
  Index max_class() const { return max_class_; }

 private:
  // Within a class the order is free (all its cells lie at one distance from
  // the target). The BFS lists neighbouring cells one after the other, so
  // each sweep update would read the value the previous update just wrote
  // (a store-forwarding stall). Taking every other cell first keeps
  // consecutive updates apart; it is done as each class becomes complete in
  // the queue. Classes larger than the scratch keep the BFS order; the sweep
  // is correct either way.
  void interleave(std::size_t begin, std::size_t end) {
    const std::size_t size = end - begin;
    if (size <= 2 || size > kScratch) return;
    std::size_t n = 0;
    for (std::size_t q = begin; q < end; q += 2) scratch_[n++] = order_[q];
    for (std::size_t q = begin + 1; q < end; q += 2) scratch_[n++] = order_[q];
    for (std::size_t q = 0; q < size; ++q) order_[begin + q] = scratch_[q];
  }

  static constexpr std::size_t kScratch = 4 * static_cast<std::size_t>(W + H);
  Index scratch_[kScratch] = {};
  Index order_[Shape::kCells] = {};
  Index class_[Shape::kPaddedCells] = {};
  std::size_t order_count_ = 0;
  Index max_class_ = 0;
};

}  // namespace safepath

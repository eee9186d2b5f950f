// Constrained distance transform (paper, Section V, step 1): a 4-connected
// breadth-first search from the target over free cells. Its queue is the
// sweep order of CDTGSIM (cells by non-decreasing distance class); cells it
// never reaches have no feasible path to the target.
//
// The search marks reached cells with a bit in the planner's flag bytes
// instead of keeping a class per cell: the sweep needs only the order, and
// a byte per cell it already has costs no memory (2 bytes per cell less
// than a class array, which matters on a microcontroller) and less cache.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "core/plan/grid.h"

namespace safepath {

// A class bound meaning "search the whole map" (ConstrainedDistance and
// SweepBudget::classes_beyond_start).
inline constexpr std::uint32_t kWholeMapClasses = 0xFFFFFFFFu;

// The largest class's size, kept by host searches only: a member more in
// a microcontroller's planner moves the offsets its loops address and cost
// the M4F about 5,000 instructions a tick.
struct LargestClassMemo {
  std::size_t largest_class_ = 0;
};
struct NoLargestClassMemo {};

// ForHost: tuned for a host CPU. Each class is reordered (see interleave())
// and neighbours are visited without branches: on random walls the branch
// on "closed" is mispredicted about once per cell, which cost a host about
// 60% of the search (1.9 against 0.7 ms on a 500 x 500 map of 20% random
// obstacles, same order). A microcontroller has no store forwarding to
// stall and no deep pipeline to flush, so there both only cost
// instructions and flash.
template <int W, int H, bool ForHost = true>
class ConstrainedDistance : private std::conditional_t<ForHost, LargestClassMemo, NoLargestClassMemo> {
 public:
  using Shape = GridShape<W, H>;
  using Index = typename Shape::Index;

  static constexpr std::uint32_t kWholeMap = kWholeMapClasses;

  // flags: padded cell flags; cells with any cell_flag::kBlocked bit are
  // walls. Sets cell_flag::kReached on exactly the cells the search reaches
  // (the bit is cleared everywhere else in the searched area). Only the
  // top-left `columns` x `rows` of the padded grid are searched (a smaller
  // map is walled in at its own edge). Returns the number of cells reached
  // (0 if the target itself is blocked).
  //
  // With classes_beyond_start = K < kWholeMap the search stops once it holds
  // every cell of class <= class(start) + K: the sweeps then update only
  // those (planner.h, "bounded sweeps"). When start is unreachable the
  // search runs to the end and start stays unreached.
  std::size_t compute(std::uint8_t* flags, Index target, std::size_t columns = Shape::kStride, std::size_t rows = H + 2,
                      Index start = Shape::kNoIndex, std::uint32_t classes_beyond_start = kWholeMap) {
    // A map as wide as the grid is one run of rows.
    if (columns == static_cast<std::size_t>(Shape::kStride)) {
      clear_reached(flags, rows * columns);
    } else {
      for (std::size_t y = 0; y < rows; ++y)
        clear_reached(flags + y * static_cast<std::size_t>(Shape::kStride), columns);
    }
    order_count_ = 0;
    bounded_ = false;
    if constexpr (ForHost) this->largest_class_ = 0;
    if (flags[target] & cell_flag::kBlocked) return 0;
    if constexpr (ForHost) this->largest_class_ = 1;
    flags[target] = static_cast<std::uint8_t>(flags[target] | cell_flag::kReached);
    order_[order_count_++] = target;
    constexpr std::uint8_t kClosed = cell_flag::kBlocked | cell_flag::kReached;
    constexpr std::size_t kStride = static_cast<std::size_t>(Shape::kStride);
    const bool bounded = classes_beyond_start != kWholeMap && start != Shape::kNoIndex;
    // The class being expanded, and once start is found the last class to
    // keep: class(start) + classes_beyond_start.
    std::uint32_t head_class = 0;
    std::uint32_t last_class = bounded && start == target ? classes_beyond_start : kWholeMap;
    if (last_class == 0) {
      bounded_ = true;
      return order_count_;
    }
    // Every free cell enters the queue at most once: the loop is bounded by W*H.
    std::size_t class_end = 1;  // the queue holds all of the next class once head reaches this
    std::size_t count = 1;      // a local: stores to flags may alias members
    for (std::size_t head = 0; head < count; ++head) {
      if (head == class_end) {
        if (ForHost) interleave(head, count);
        if constexpr (ForHost) {
          if (count - head > this->largest_class_) this->largest_class_ = count - head;
        }
        class_end = count;
        ++head_class;  // the queue now holds all of class head_class
        if (bounded && last_class == kWholeMap && (flags[start] & cell_flag::kReached)) {
          // First seen now, so start is in this class.
          const std::uint32_t room = kWholeMap - 1 - head_class;
          last_class = head_class + (classes_beyond_start < room ? classes_beyond_start : room);
        }
        // This class stays queued (swept); the next one is not searched.
        if (last_class != kWholeMap && head_class >= last_class) {
          bounded_ = true;
          break;
        }
      }
      // The four orthogonal neighbours, unrolled, through a pointer to the
      // cell's flags: constant offsets and a moving tail keep it to a few
      // instructions per neighbour on small cores.
      const Index here_index = order_[head];
      std::uint8_t* const here = flags + here_index;
      Index* tail = order_ + count;
      const auto visit_neighbours = [](const auto& visit) {
        visit(1);
        visit(-1);
        visit(static_cast<std::ptrdiff_t>(kStride));
        visit(-static_cast<std::ptrdiff_t>(kStride));
      };
      if constexpr (ForHost) {
        // Always store the index and the flag byte; advance the tail only
        // for an open cell (the slot past the last cell is kSlack).
        const auto visit = [here, here_index, &tail](std::ptrdiff_t offset) {
          const std::uint8_t f = here[offset];
          const std::uint8_t open = (f & kClosed) == 0 ? 1u : 0u;
          here[offset] = static_cast<std::uint8_t>(f | (open * cell_flag::kReached));
          *tail = static_cast<Index>(static_cast<std::ptrdiff_t>(here_index) + offset);
          tail += open;
        };
        visit_neighbours(visit);
      } else {
        const auto visit = [flags, here, &tail](std::ptrdiff_t offset) {
          std::uint8_t& f = here[offset];
          if (f & kClosed) return;
          f = static_cast<std::uint8_t>(f | cell_flag::kReached);
          *tail++ = static_cast<Index>(&f - flags);
        };
        visit_neighbours(visit);
      }
      count = static_cast<std::size_t>(tail - order_);
    }
    order_count_ = count;
    return order_count_;
  }

  // Clears the reached bit of `count` flag bytes, eight at a time (this
  // runs over every cell of the map).
  static void clear_reached(std::uint8_t* flags, std::size_t count) {
    constexpr std::uint32_t kNotReachedWord = ~(0x01010101u * cell_flag::kReached);
    std::size_t x = 0;
    for (; x + 8 <= count; x += 8) {
      std::uint32_t low, high;
      std::memcpy(&low, flags + x, sizeof low);
      std::memcpy(&high, flags + x + 4, sizeof high);
      low &= kNotReachedWord;
      high &= kNotReachedWord;
      std::memcpy(flags + x, &low, sizeof low);
      std::memcpy(flags + x + 4, &high, sizeof high);
    }
    for (; x < count; ++x) flags[x] = static_cast<std::uint8_t>(flags[x] & ~cell_flag::kReached);
  }

  // Cells in the sweep order: every reachable cell, or with a bounded
  // search those up to the bound.
  std::size_t reachable_count() const { return order_count_; }
  // The last search stopped at its class bound (cells beyond it are
  // unmarked but may be reachable).
  bool bounded() const { return bounded_; }
  const Index* order() const { return order_; }
  // Cells in the largest class of the last search (0 when it reached
  // nothing; host searches only, 1 on a microcontroller's): any two cells
  // of the order at least 3 times this many places apart lie at least 3
  // classes apart (HnnField::sweep_pair).
  std::size_t largest_class() const {
    if constexpr (ForHost) {
      return this->largest_class_;
    } else {
      return 1;
    }
  }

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

  static constexpr std::size_t kScratch = ForHost ? 4 * static_cast<std::size_t>(W + H) : 1;
  // The branch-free visit stores one index past the queue's end.
  static constexpr std::size_t kSlack = ForHost ? 1 : 0;
  Index scratch_[kScratch] = {};
  Index order_[Shape::kCells + kSlack] = {};
  std::size_t order_count_ = 0;
  bool bounded_ = false;
};

}  // namespace safepath

// The planner's storage is fixed at compile time, so the host CLI carries a
// few compiled capacities and picks the smallest that holds the map.
#pragma once

#include <sys/mman.h>

#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>

#include "core/plan/planner.h"
#include "port_posix/cli/planner_capacity.h"
#include "port_posix/maps/grid_map.h"

namespace safepath::posix {

constexpr int kLargestCapacity = 1024;

// A compiled capacity: N x N cells.
template <int N>
using Capacity = std::integral_constant<int, N>;

// Calls fn(Capacity<N>{}) with the smallest compiled capacity N (128, 512,
// 1024, at most MaxCapacity) that holds a width x height map; the caller
// checked that it fits MaxCapacity. The one place the capacities are chosen.
template <int MaxCapacity = kLargestCapacity, typename Fn>
auto with_capacity_for(int width, int height, Fn&& fn) {
  static_assert(MaxCapacity == 128 || MaxCapacity == 512 || MaxCapacity == 1024, "compiled capacities: 128, 512, 1024");
  if constexpr (MaxCapacity == 128) {
    return fn(Capacity<128>{});
  } else {
    if (width <= 128 && height <= 128) return fn(Capacity<128>{});
    if constexpr (MaxCapacity == 512) {
      return fn(Capacity<512>{});
    } else {
      if (width <= 512 && height <= 512) return fn(Capacity<512>{});
      return fn(Capacity<1024>{});
    }
  }
}

// Loads the map's obstacles into a planner of any capacity.
template <typename P>
void load_obstacles(P& planner, const GridMap& map) {
  planner.resize(map.width, map.height);
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      if (map.is_blocked(x, y)) planner.set_obstacle(Cell{x, y}, true);
    }
  }
}

// Heap storage for one large object, aligned to 2 MiB and offered to the
// kernel for transparent huge pages (madvise; the kernel may decline): a
// 512 x 512 planner spans 5.5 MB, which 4 KiB pages map with about 1,400
// TLB entries and huge pages with 3, and a 2 MiB-aligned start makes the
// placement, and so the timing, the same in every process.
template <typename T>
class HugePageBox {
 public:
  HugePageBox() {
    constexpr std::size_t kHuge = std::size_t{2} << 20;
    bytes_ = (sizeof(T) + kHuge - 1) / kHuge * kHuge;
    memory_ = std::aligned_alloc(kHuge, bytes_);
    if (!memory_) throw std::bad_alloc();
    (void)::madvise(memory_, bytes_, MADV_HUGEPAGE);
    object_ = new (memory_) T();
  }
  HugePageBox(const HugePageBox&) = delete;
  HugePageBox& operator=(const HugePageBox&) = delete;
  ~HugePageBox() {
    object_->~T();
    std::free(memory_);
  }
  T& operator*() { return *object_; }

 private:
  void* memory_ = nullptr;
  std::size_t bytes_ = 0;
  T* object_ = nullptr;
};

// Calls fn(planner) with a heap-placed planner of the smallest capacity
// that holds a width x height map (the caller checked it fits).
template <typename Fn>
auto with_planner_for(int width, int height, Fn&& fn) {
  return with_capacity_for(width, height, [&](auto capacity) {
    constexpr int kCells = decltype(capacity)::value;
    HugePageBox<Planner<kCells, kCells>> planner;
    return fn(*planner);
  });
}

}  // namespace safepath::posix

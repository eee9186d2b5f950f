// Fixed-capacity path buffer (padded cell indices, start first) and the path
// metrics reported to users: octile length and clearance.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/plan/grid.h"

namespace safepath {

constexpr double kSqrt2 = 1.4142135623730951;

template <typename Index, std::size_t Capacity>
class PathBuffer {
 public:
  static_assert(Capacity >= 1, "a path holds at least its start cell");
  static constexpr std::size_t kCapacity = Capacity;

  void clear() { size_ = 0; }
  // false (and the path unchanged) when full.
  bool push(Index padded_index) {
    if (size_ >= Capacity) return false;
    cells_[size_++] = padded_index;
    return true;
  }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  Index operator[](std::size_t i) const { return cells_[i]; }

 private:
  Index cells_[Capacity] = {};
  std::size_t size_ = 0;
};

// Octile length in cells: 1 per orthogonal step, sqrt(2) per diagonal step.
template <typename Shape, typename Path>
double octile_length(const Path& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Cell a = Shape::cell(path[i - 1]);
    const Cell b = Shape::cell(path[i]);
    length += (a.x != b.x && a.y != b.y) ? kSqrt2 : 1.0;
  }
  return length;
}

// Smallest stored squared obstacle distance over the path's cells (0 for
// an empty path).
template <typename Path, typename DistSq>
std::uint64_t min_dist_sq(const Path& path, const DistSq* dist_sq) {
  if (path.empty()) return 0;
  std::uint64_t smallest = dist_sq[path[0]];
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (dist_sq[path[i]] < smallest) smallest = dist_sq[path[i]];
  }
  return smallest;
}

// Smallest obstacle distance (cells) over the path's cells.
template <typename Path, typename DistSq>
double min_clearance(const Path& path, const DistSq* dist_sq) {
  return std::sqrt(static_cast<double>(min_dist_sq(path, dist_sq)));
}

}  // namespace safepath

// A fixed-capacity path stored as steps: one 4-bit direction code per cell
// (two to a byte) and, every kCheckpointEvery cells, the cell's padded
// index. The host planner's path may be as long as its grid (a steepest
// ascent visits each cell at most once), so a list of 32-bit indices cost
// 4 bytes per grid cell; this costs 0.5 + 4 / 32 = 0.63, and reading cell i
// decodes at most kCheckpointEvery - 1 steps from the checkpoint before it.
// Same interface as PathBuffer (path.h); compact planners, whose paths are
// short and whose flash is tight, keep PathBuffer.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/plan/grid.h"

namespace safepath {

template <typename Shape, std::size_t Capacity>
class StepPath {
 public:
  using Index = typename Shape::Index;
  static_assert(Capacity >= 1, "a path holds at least its start cell");
  static constexpr std::size_t kCapacity = Capacity;
  static constexpr std::size_t kCheckpointEvery = 32;

  void clear() { size_ = 0; }
  // Appends a cell: the first one, or one of the 8 neighbours of the last.
  // false (and the path unchanged) when full or not a neighbour.
  bool push(Index padded_index) {
    if (size_ >= Capacity) return false;
    if (size_ % kCheckpointEvery == 0) {
      checkpoints_[size_ / kCheckpointEvery] = padded_index;
    } else {
      const int direction = direction_to(padded_index);
      if (direction < 0) return false;
      const std::size_t byte = size_ / 2;
      const unsigned shift = (size_ % 2) * 4u;
      codes_[byte] =
          static_cast<std::uint8_t>((codes_[byte] & ~(0x0Fu << shift)) | (static_cast<unsigned>(direction) << shift));
    }
    last_ = padded_index;
    ++size_;
    return true;
  }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  // Cell i (i < size()).
  Index operator[](std::size_t i) const {
    const std::size_t checkpoint = i / kCheckpointEvery;
    std::ptrdiff_t index = static_cast<std::ptrdiff_t>(checkpoints_[checkpoint]);
    for (std::size_t step = checkpoint * kCheckpointEvery + 1; step <= i; ++step) {
      const unsigned code = (codes_[step / 2] >> ((step % 2) * 4u)) & 0x07u;  // push writes 0..7
      index += Shape::kOffset[code];
    }
    return static_cast<Index>(index);
  }

 private:
  int direction_to(Index padded_index) const {
    const std::ptrdiff_t offset = static_cast<std::ptrdiff_t>(padded_index) - static_cast<std::ptrdiff_t>(last_);
    for (int k = 0; k < kNeighbourCount; ++k) {
      if (Shape::kOffset[k] == offset) return k;
    }
    return -1;
  }

  static constexpr std::size_t kCheckpointCount = (Capacity + kCheckpointEvery - 1) / kCheckpointEvery;
  std::uint8_t codes_[(Capacity + 1) / 2] = {};
  Index checkpoints_[kCheckpointCount] = {};
  Index last_ = 0;
  std::size_t size_ = 0;
};

}  // namespace safepath

// Histogramic in-motion mapping (Borenstein & Koren, 1991): a certainty
// value 0..15 per cell; each sonar reading adds 3 at the cell on the
// acoustic axis at the measured range, with the growth-rate operator (the
// cell becomes its own value plus half of each of its 8 neighbours,
// clipped), and takes 1 from every cell on the axis before it. Readings at
// or beyond the range limit clear the axis but mark nothing.
// Facts: shared/research/planning-anchors.md, section 3.5.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace safepath {

struct HimmConfig {
  // No stored source fixes a threshold; 5 needs two hits on a lone cell, or
  // one hit next to an occupied cluster, so single spurious echoes do not
  // block the planner.
  std::uint8_t obstacle_threshold = 8;
  std::uint8_t increment = 3;
  std::uint8_t decrement = 1;
  std::uint8_t max_certainty = 15;
};

template <int W, int H>
class HimmGrid {
 public:
  static constexpr std::size_t kCells = static_cast<std::size_t>(W) * H;
  // Cells one reading can touch: its axis up to the range limit.
  static constexpr std::size_t kMaxTouched = 4 * (W + H);

  explicit HimmGrid(const HimmConfig& config = HimmConfig{}) : config_(config) { clear(); }

  void clear() {
    for (std::size_t i = 0; i < kCells; ++i) certainty_[i] = 0;
  }

  // One reading from a sensor at (sx, sy) in cell units (cell centres at
  // +0.5), axis angle in the grid frame (x right, y down, so a positive
  // angle turns towards +y), range and limit in cells. Calls on_change(x, y)
  // for every cell whose obstacle state flipped. Work is bounded by the limit.
  template <typename OnChange>
  void update(double sx, double sy, double axis_rad, double range_cells, double limit_cells, OnChange&& on_change) {
    const bool echo = range_cells < limit_cells;
    if (!clear_ray(sx, sy, axis_rad, echo ? range_cells : limit_cells, on_change)) return;
    const double dx = std::cos(axis_rad);
    const double dy = std::sin(axis_rad);
    if (!echo) return;
    // The echo comes from the obstacle's surface; the occupied cell lies
    // just beyond it (half a cell), not in the free cell before it.
    const int hx = static_cast<int>(std::floor(sx + dx * (range_cells + 0.5)));
    const int hy = static_cast<int>(std::floor(sy + dy * (range_cells + 0.5)));
    if (inside(hx, hy)) raise(hx, hy, on_change);
  }

  // Lowers every cell along a ray up to `length_cells` (no increment);
  // false when the ray left the grid.
  template <typename OnChange>
  bool clear_ray(double sx, double sy, double axis_rad, double length_cells, OnChange&& on_change) {
    const double dx = std::cos(axis_rad);
    const double dy = std::sin(axis_rad);
    int last_x = -1, last_y = -1;
    const int steps = static_cast<int>(std::ceil(length_cells * 2.0));
    for (int s = 0; s < steps && s < static_cast<int>(2 * kMaxTouched); ++s) {
      const int x = static_cast<int>(std::floor(sx + dx * s * 0.5));
      const int y = static_cast<int>(std::floor(sy + dy * s * 0.5));
      if (x == last_x && y == last_y) continue;
      last_x = x;
      last_y = y;
      if (!inside(x, y)) return false;
      lower(x, y, on_change);
    }
    return true;
  }

  // The robot stands here: its cells are free whatever the sonar said.
  template <typename OnChange>
  void clear_disc(double cx, double cy, double radius_cells, OnChange&& on_change) {
    const int r = static_cast<int>(std::ceil(radius_cells));
    for (int y = static_cast<int>(cy) - r; y <= static_cast<int>(cy) + r; ++y) {
      for (int x = static_cast<int>(cx) - r; x <= static_cast<int>(cx) + r; ++x) {
        if (!inside(x, y)) continue;
        const double ddx = x + 0.5 - cx, ddy = y + 0.5 - cy;
        if (ddx * ddx + ddy * ddy > radius_cells * radius_cells) continue;
        set(x, y, 0, on_change);
      }
    }
  }

  std::uint8_t certainty(int x, int y) const { return certainty_[index(x, y)]; }
  bool occupied(int x, int y) const { return certainty_[index(x, y)] >= config_.obstacle_threshold; }
  static bool inside(int x, int y) { return x >= 0 && y >= 0 && x < W && y < H; }

 private:
  static std::size_t index(int x, int y) { return static_cast<std::size_t>(y) * W + static_cast<std::size_t>(x); }

  template <typename OnChange>
  void set(int x, int y, int value, OnChange& on_change) {
    const int clipped = value < 0 ? 0 : (value > config_.max_certainty ? config_.max_certainty : value);
    const bool was = occupied(x, y);
    certainty_[index(x, y)] = static_cast<std::uint8_t>(clipped);
    if (was != occupied(x, y)) on_change(x, y);
  }

  template <typename OnChange>
  void lower(int x, int y, OnChange& on_change) {
    set(x, y, certainty_[index(x, y)] - config_.decrement, on_change);
  }

  // Growth-rate operator: temporary value + 0.5 * each of the 8 neighbours.
  template <typename OnChange>
  void raise(int x, int y, OnChange& on_change) {
    int twice = 2 * (certainty_[index(x, y)] + config_.increment);
    for (int ny = y - 1; ny <= y + 1; ++ny)
      for (int nx = x - 1; nx <= x + 1; ++nx)
        if ((nx != x || ny != y) && inside(nx, ny)) twice += certainty_[index(nx, ny)];
    set(x, y, twice / 2, on_change);
  }

  HimmConfig config_;
  std::uint8_t certainty_[kCells] = {};
};

}  // namespace safepath

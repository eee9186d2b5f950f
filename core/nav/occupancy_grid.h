// Histogramic in-motion mapping (Borenstein & Koren, 1991): a certainty
// value 0..15 per cell; each sonar reading adds 3 at the cell on the
// acoustic axis at the measured range, with the growth-rate operator (the
// cell becomes its own value plus half of each of its 8 neighbours,
// clipped), and takes 1 from every cell on the axis before it. Readings at
// or beyond the range limit mark nothing. What a cleared ray may lower
// depends on its evidence (Evidence below): direct evidence lowers any
// cell, weak evidence only cells that are not obstacles. The navigator
// says which rays are which (core/nav/navigator.h, map_readings). A cell
// an echo-bounded ray crossed since it was last raised, or that the robot's
// body covered, is seen free (seen_free): the unseen-space speed limit
// reads it (core/nav/unseen_space.h). A reading without an echo sees
// nothing free: a wall met at a shallow angle answers that way too.
// Why these rules: README, "The sonar map (HIMM)".
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/math/elementary.h"

namespace safepath {

struct HimmConfig {
  // HIMM fixes no threshold. 4 needs two hits on a lone cell (3, 6), or
  // one beside cells whose certainties sum to 2 or more (a wall end heard
  // once beside its wall), so a single stray echo never blocks the
  // planner. A wall end or door jamb answers a sonar only near a beam's
  // axis, often once or twice before the robot passes it: with 8 (three
  // hits on a lone cell) the map missed it (README, "The sonar map (HIMM)").
  std::uint8_t obstacle_threshold = 4;
  std::uint8_t increment = 3;
  std::uint8_t decrement = 1;
  std::uint8_t max_certainty = 15;
};

// How much a cleared ray proves. Direct evidence (the axis, a flank before
// an echo) lowers every cell it crosses. Weak evidence (a flank of a
// reading without an echo: a wall met at a shallow angle reflects the sound
// away and answers with nothing) lowers only cells that are not (yet)
// obstacles; it fades a stray echo's trace but never erodes a wall.
enum class Evidence : unsigned char { direct, weak };

// A unit ray direction in the grid frame. Built once per reading (one
// cos/sin pair), so the ray walk itself needs no trigonometry.
struct RayDirection {
  double dx = 1.0;
  double dy = 0.0;
  static RayDirection of(double angle_rad) {
    const math::SinCos t = math::sin_cos(angle_rad);
    return RayDirection{t.cos, t.sin};
  }
  // This direction turned by the angle whose cosine and sine are given.
  RayDirection turned(double cos_turn, double sin_turn) const {
    return RayDirection{dx * cos_turn - dy * sin_turn, dx * sin_turn + dy * cos_turn};
  }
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
    update(sx, sy, RayDirection::of(axis_rad), range_cells, limit_cells, on_change);
  }
  template <typename OnChange>
  void update(double sx, double sy, RayDirection axis, double range_cells, double limit_cells, OnChange&& on_change) {
    const bool echo = range_cells < limit_cells;
    if (!clear_ray(sx, sy, axis, echo ? range_cells : limit_cells, on_change, Evidence::direct, echo)) return;
    if (!echo) return;
    // The echo comes from the obstacle's surface; the occupied cell lies
    // just beyond it (half a cell), not in the free cell before it.
    const int hx = static_cast<int>(std::floor(sx + axis.dx * (range_cells + 0.5)));
    const int hy = static_cast<int>(std::floor(sy + axis.dy * (range_cells + 0.5)));
    if (inside(hx, hy)) raise(hx, hy, on_change);
  }

  // Lowers every cell along a ray up to `length_cells` (no increment);
  // false when the ray left the grid. `ends_in_echo`: the ray's sound came
  // back from beyond these cells, so they are seen free.
  template <typename OnChange>
  bool clear_ray(double sx, double sy, double axis_rad, double length_cells, OnChange&& on_change,
                 Evidence evidence = Evidence::direct, bool ends_in_echo = false) {
    return clear_ray(sx, sy, RayDirection::of(axis_rad), length_cells, on_change, evidence, ends_in_echo);
  }
  // The walk samples the ray every half cell in 32.32 fixed point: integer
  // adds and shifts per step (a Cortex-M4F has no double-precision unit, so
  // a double per step would cost a library call), and the same cells on
  // every target.
  template <typename OnChange>
  bool clear_ray(double sx, double sy, RayDirection axis, double length_cells, OnChange&& on_change,
                 Evidence evidence = Evidence::direct, bool ends_in_echo = false) {
    if (!(length_cells > 0.0)) return true;
    const double max_length = static_cast<double>(kMaxTouched);
    const double bounded_length = length_cells < max_length ? length_cells : max_length;
    const int steps = static_cast<int>(std::ceil(bounded_length * 2.0));
    std::int64_t fx = to_fixed(sx), fy = to_fixed(sy);
    const std::int64_t step_x = to_fixed(axis.dx * 0.5), step_y = to_fixed(axis.dy * 0.5);
    int last_x = -1, last_y = -1;
    for (int s = 0; s < steps; ++s, fx += step_x, fy += step_y) {
      const int x = floor_of_fixed(fx);
      const int y = floor_of_fixed(fy);
      if (x == last_x && y == last_y) continue;
      last_x = x;
      last_y = y;
      if (!inside(x, y)) return false;
      if (evidence == Evidence::direct || !occupied(x, y)) lower(x, y, on_change);
      if (ends_in_echo) mark_seen(x, y);
    }
    return true;
  }

  // The robot's body covers these cells now: they are verified free, and
  // no sonar reading raises them again (a doorway the robot came through
  // stays open). Only cells whose whole square lies inside the disc are
  // marked, so an obstacle's edge cell never is. Their certainty drops to 0.
  template <typename OnChange>
  void mark_trail(double cx, double cy, double radius_cells, OnChange&& on_change) {
    const double inner = radius_cells - 0.7072;  // the cell's half diagonal
    if (!(inner > 0.0)) return;
    for_disc(cx, cy, inner, [&](int x, int y) {
      set(x, y, 0, on_change);
      certainty_[index(x, y)] = static_cast<std::uint8_t>(certainty_[index(x, y)] | kTrailBit);
    });
  }
  bool trail(int x, int y) const { return (certainty_[index(x, y)] & kTrailBit) != 0; }
  // Seen free: the trail, or crossed by a ray that ended in an echo and no
  // certainty left (a cell once heard needs the rays that lowered it to 0:
  // the map's axis also crosses a face the beam met at a shallow angle
  // while the echo came from elsewhere in the beam).
  bool seen_free(int x, int y) const {
    const std::uint8_t c = certainty_[index(x, y)];
    return (c & kTrailBit) != 0 || ((c & kSeenFreeBit) != 0 && (c & kCertaintyMask) == 0);
  }

  // Forgets the cells whose centres lie within the disc: certainty 0, as
  // after a failed search (the navigator's forgetting).
  template <typename OnChange>
  void clear_disc(double cx, double cy, double radius_cells, OnChange&& on_change) {
    for_disc(cx, cy, radius_cells, [&](int x, int y) { set(x, y, 0, on_change); });
  }
  // The robot's body stands on the disc: the cells whose centres lie inside
  // it are free whatever the sonar said, and seen free.
  template <typename OnChange>
  void mark_body(double cx, double cy, double radius_cells, OnChange&& on_change) {
    for_disc(cx, cy, radius_cells, [&](int x, int y) {
      set(x, y, 0, on_change);
      mark_seen(x, y);
    });
  }

  std::uint8_t certainty(int x, int y) const { return value(index(x, y)); }
  bool occupied(int x, int y) const { return value(index(x, y)) >= config_.obstacle_threshold; }
  static bool inside(int x, int y) { return x >= 0 && y >= 0 && x < W && y < H; }

 private:
  static std::size_t index(int x, int y) { return static_cast<std::size_t>(y) * W + static_cast<std::size_t>(x); }
  // Calls visit(x, y) for each grid cell whose centre lies within the disc;
  // bounded by the grid whatever the radius (a forgetting disc may cover it all).
  template <typename Visit>
  static void for_disc(double cx, double cy, double radius_cells, Visit&& visit) {
    const double bounded = radius_cells < static_cast<double>(W + H) ? radius_cells : static_cast<double>(W + H);
    const int r = static_cast<int>(std::ceil(bounded));
    const int y0 = static_cast<int>(cy) - r < 0 ? 0 : static_cast<int>(cy) - r;
    const int y1 = static_cast<int>(cy) + r > H - 1 ? H - 1 : static_cast<int>(cy) + r;
    const int x0 = static_cast<int>(cx) - r < 0 ? 0 : static_cast<int>(cx) - r;
    const int x1 = static_cast<int>(cx) + r > W - 1 ? W - 1 : static_cast<int>(cx) + r;
    const double bound_sq = bounded * bounded;
    for (int y = y0; y <= y1; ++y) {
      // The row's term once per row: the same sum, bit for bit, with a
      // third of the double operations (library calls on the M0+).
      const double ddy = y + 0.5 - cy;
      const double ddy_sq = ddy * ddy;
      for (int x = x0; x <= x1; ++x) {
        const double ddx = x + 0.5 - cx;
        if (ddx * ddx + ddy_sq <= bound_sq) visit(x, y);
      }
    }
  }
  // The top bit of a cell's byte marks the robot's trail, the next one a
  // cell seen free; the certainty (0..15) is the rest.
  static constexpr std::uint8_t kTrailBit = 0x80;
  static constexpr std::uint8_t kSeenFreeBit = 0x40;
  static constexpr std::uint8_t kCertaintyMask = 0x3F;
  std::uint8_t value(std::size_t i) const { return static_cast<std::uint8_t>(certainty_[i] & kCertaintyMask); }
  void mark_seen(int x, int y) {
    certainty_[index(x, y)] = static_cast<std::uint8_t>(certainty_[index(x, y)] | kSeenFreeBit);
  }

  // 32.32 fixed point, floored: exact for any coordinate a grid of this
  // size can hold (|v| < 2^31 cells); far outside values saturate, which
  // only makes the ray leave the grid sooner.
  static std::int64_t to_fixed(double v) {
    constexpr double kScale = 4294967296.0;  // 2^32
    constexpr double kLimit = 9.0e18;        // below 2^63
    const double scaled = std::floor(v * kScale);
    if (!(scaled > -kLimit)) return static_cast<std::int64_t>(-kLimit);
    if (scaled > kLimit) return static_cast<std::int64_t>(kLimit);
    return static_cast<std::int64_t>(scaled);
  }
  // floor(f / 2^32) as an int, clamped outside the grid's range (GCC and
  // Clang shift signed values arithmetically, which floors).
  static int floor_of_fixed(std::int64_t f) {
    const std::int64_t whole = f >> 32;
    if (whole < -1) return -1;
    if (whole > W + H) return W + H;
    return static_cast<int>(whole);
  }

  template <typename OnChange>
  void set(int x, int y, int value, OnChange& on_change) {
    const int top = config_.max_certainty < kCertaintyMask ? config_.max_certainty : kCertaintyMask;  // below the flags
    const int clipped = value < 0 ? 0 : (value > top ? top : value);
    const bool was = occupied(x, y);
    const std::size_t i = index(x, y);
    certainty_[i] = static_cast<std::uint8_t>((certainty_[i] & (kTrailBit | kSeenFreeBit)) | clipped);
    if (was != occupied(x, y)) on_change(x, y);
  }

  template <typename OnChange>
  void lower(int x, int y, OnChange& on_change) {
    set(x, y, value(index(x, y)) - config_.decrement, on_change);
  }

  // Growth-rate operator: temporary value + 0.5 * each of the 8 neighbours.
  // A trail cell is never raised: the robot's body has been there. Any
  // other is no longer seen free: an echo came from it.
  template <typename OnChange>
  void raise(int x, int y, OnChange& on_change) {
    if (trail(x, y)) return;
    certainty_[index(x, y)] = static_cast<std::uint8_t>(certainty_[index(x, y)] & ~kSeenFreeBit);
    int twice = 2 * (value(index(x, y)) + config_.increment);
    for (int ny = y - 1; ny <= y + 1; ++ny)
      for (int nx = x - 1; nx <= x + 1; ++nx)
        if ((nx != x || ny != y) && inside(nx, ny)) twice += value(index(nx, ny));
    set(x, y, twice / 2, on_change);
  }

  HimmConfig config_;
  std::uint8_t certainty_[kCells] = {};
};

}  // namespace safepath

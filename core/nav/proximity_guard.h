// The last line of defence against contact: a short memory of raw sonar
// echoes, checked against the disc the robot will sweep before each command.
//
// Why it is needed besides the map: the HIMM map needs several hits before
// a cell becomes an obstacle, and a door jamb or a wall end answers a
// sonar only near the beam's axis, so the map can hold it as free while the
// robot drives at it. The follower's speed law sees only the front discs'
// current ranges, not what a side disc heard a second ago. Every echo is
// kept here for a few seconds as three points across the beam's core (the
// axis and half-way to each flank, where a corner is heard), and the
// forward speed is limited so that the robot can stop (latency and
// deceleration) before its disc comes within the guard radius of any of
// them along the arc it is commanded to drive. Turning in place sweeps no
// new space for a round robot, so rotation is never limited, and a motion
// that increases the clearance to a point it already overlaps is allowed
// (the way out). Given the learned map, the arc is also kept out of its
// obstacle cells beside and behind the robot (MapSides), which hold what
// the echo memory has forgotten.
//
// Fixed capacity, no heap; the oldest echo is overwritten when full. The
// frame is the navigator's: metres, x along columns, y down, heading from
// +x towards +y.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/math/elementary.h"
#include "core/nav/arc_walk.h"
#include "core/nav/braking.h"
#include "core/nav/grid_pose.h"

namespace safepath {

struct ProximityGuardConfig {
  double guard_margin_mm = 50.0;      // added to the robot radius: the closest the disc may come to an echo
  std::uint64_t keep_us = 4000000;    // how long an echo is remembered
  double max_echo_range_mm = 1500.0;  // farther echoes are not kept (they cannot matter within the horizon)
  double beam_core_rad = 0.13;        // the side points, half-way to the 15-degree flank
  double latency_s = 0.25;            // command to wheels: one tick, the link and the SIP cycle
  double deceleration_mm_s2 = 300.0;  // P2OS default TRANSDECEL
  double horizon_m = 0.5;             // along the arc: twice the latency travel and braking distance at 250 mm/s
  double step_m = 0.025;              // arc sampling step
  double map_margin_mm = 0.0;         // added to the robot radius against the map's obstacle cells
};

// No map: the guard checks remembered echoes only.
struct NoGuardMap {
  static bool inside(int, int) { return false; }
  bool occupied(int, int) const { return false; }
};

template <std::size_t N>
class ProximityGuard {
 public:
  static constexpr std::size_t kCapacity = N;
  static constexpr int kMaxSteps = 64;    // bounds the arc walk whatever the configuration
  static constexpr int kMaxMapSpan = 64;  // cells per side of a map scan (0.5 m at 0.008 m cells), around its centre
  static constexpr float kMapSlack = 0.9999f;  // float rounding on a straight slide is no approach
  static constexpr float kSameEchoM = 0.03f;   // axis points this close are one echo

  void configure(const ProximityGuardConfig& c, double robot_radius_mm) {
    config_ = c;
    guard_radius_m_ = (robot_radius_mm + c.guard_margin_mm) * 1e-3;
    map_radius_m_ = (robot_radius_mm + c.map_margin_mm) * 1e-3;
    const math::SinCos core = math::sin_cos(c.beam_core_rad);
    core_cos_ = core.cos;
    core_sin_ = core.sin;
    clear();
  }
  void clear() {
    count_ = 0;
    next_ = 0;
  }
  std::size_t size() const { return count_; }

  // One echo: the sensor's position, the beam axis (unit vector) and range.
  void add_echo(double sensor_x_m, double sensor_y_m, double axis_dx, double axis_dy, double range_mm,
                std::uint64_t now_us) {
    if (range_mm > config_.max_echo_range_mm) return;
    const double r = range_mm * 1e-3;
    // An echo where a remembered one already is (a wall seen again from
    // nearly the same place) refreshes that one instead of filling the memory.
    const float ax = static_cast<float>(sensor_x_m + axis_dx * r), ay = static_cast<float>(sensor_y_m + axis_dy * r);
    std::size_t slot = next_;
    bool refresh = false;
    for (std::size_t i = 0; i < count_; ++i) {
      // One coordinate first: most kept echoes are farther than that along
      // x alone, and on a part without an FPU each float operation is a
      // library call (the full test, and so the result, are unchanged).
      const float dx = echoes_[i].x_m[0] - ax;
      if (!(std::fabs(dx) < kSameEchoM)) continue;
      const float dy = echoes_[i].y_m[0] - ay;
      if (dx * dx + dy * dy < kSameEchoM * kSameEchoM) {
        slot = i;
        refresh = true;
        break;
      }
    }
    Echo& e = echoes_[slot];
    // Axis, then the axis turned each way by the core angle.
    const double dirs[3][2] = {{axis_dx, axis_dy},
                               {axis_dx * core_cos_ - axis_dy * core_sin_, axis_dx * core_sin_ + axis_dy * core_cos_},
                               {axis_dx * core_cos_ + axis_dy * core_sin_, -axis_dx * core_sin_ + axis_dy * core_cos_}};
    for (int k = 0; k < 3; ++k) {
      e.x_m[k] = static_cast<float>(sensor_x_m + dirs[k][0] * r);
      e.y_m[k] = static_cast<float>(sensor_y_m + dirs[k][1] * r);
    }
    e.time_us = now_us;
    if (refresh) return;
    next_ = (next_ + 1) % N;
    if (count_ < N) ++count_;
  }

  // The highest forward speed (mm/s, >= 0) at which the robot, driving the
  // arc of the given speed and rotation, can still stop before its disc
  // comes within the guard radius of a remembered echo. rotation_deg_s is
  // counter-clockwise as the robot sees it (P2OS RVEL).
  //
  // With a map (any type with inside(x, y) and occupied(x, y), x along
  // columns, square cells of side cell_m), the disc is also kept out of
  // its obstacle cells beside and behind the robot (within map_margin_mm,
  // MapSides): the map holds what the last few seconds of echoes no longer
  // show, such as a desk corner passed a while ago that the robot's side
  // swings into as it turns.
  template <typename Map = NoGuardMap>
  double speed_limit_mm_s(const GridPose& pose, double speed_mm_s, double rotation_deg_s, std::uint64_t now_us,
                          const Map* map = nullptr, double cell_m = 0.1) const {
    if (speed_mm_s <= 0.0) return 0.0;
    double limit = limit_along(pose, speed_mm_s, rotation_deg_s, now_us, map, cell_m);
    // At the lower speed the same rotation bends the arc more: check that arc too.
    if (limit < speed_mm_s && limit > 1.0) {
      const double tighter = limit_along(pose, limit, rotation_deg_s, now_us, map, cell_m);
      if (tighter < limit) limit = tighter;
    }
    return limit;
  }

  // Free travel (m) along the commanded arc before the disc comes within
  // the guard radius of an echo; the horizon when nothing is in the way.
  // Only the first `needed_m` of the arc are walked (the horizon at most).
  template <typename Map = NoGuardMap>
  double free_travel_m(const GridPose& pose, double speed_mm_s, double rotation_deg_s, std::uint64_t now_us,
                       double needed_m = 1e9, const Map* map = nullptr, double cell_m = 0.1) const {
    const float reach = static_cast<float>((needed_m < config_.horizon_m ? needed_m : config_.horizon_m) +
                                           config_.step_m + guard_radius_m_);
    const float rx = static_cast<float>(pose.x_m), ry = static_cast<float>(pose.y_m);
    // The points that can matter: remembered, recent and within reach.
    float px[3 * N];
    float py[3 * N];
    float start_d2[3 * N];
    std::size_t near = 0;
    // Filters on one coordinate, a little wider than the squared tests
    // they spare (so they never skip a point those would keep): on a part
    // without an FPU every float operation is a library call.
    const float reach_filter = reach * 1.0001f;
    for (std::size_t i = 0; i < count_; ++i) {
      const Echo& e = echoes_[i];
      if (now_us - e.time_us > config_.keep_us) continue;
      for (int k = 0; k < 3; ++k) {
        const float dx = e.x_m[k] - rx;
        if (std::fabs(dx) > reach_filter) continue;
        const float dy = e.y_m[k] - ry;
        const float d2 = dx * dx + dy * dy;
        if (d2 > reach * reach) continue;
        px[near] = e.x_m[k];
        py[near] = e.y_m[k];
        start_d2[near] = d2;
        ++near;
      }
    }
    // The map's cells matter only if one lies within reach (one scan).
    // Against the map the rule is on the nearest obstacle cell: inside the
    // radius the disc may keep its distance (slide along a wall) or gain,
    // never lose it.
    const float map_r = static_cast<float>(map_radius_m_);
    const float map_r2 = map_r * map_r;
    const math::SinCos heading = math::sin_cos(pose.heading_rad);
    const float heading_x = static_cast<float>(heading.cos), heading_y = static_cast<float>(heading.sin);
    const MapSides<Map> sides{map, static_cast<float>(cell_m > 1e-3 ? cell_m : 1e-3), rx, ry, heading_x, heading_y};
    const float map_reach = reach - static_cast<float>(guard_radius_m_) + map_r;
    // One scan: the nearest cell within reach is also the nearest within the radius.
    const float nearest_in_reach = sides.nearest_d2(rx, ry, map_reach);
    const bool map_near = map != nullptr && nearest_in_reach < map_reach * map_reach;
    const float map_start_d2 = nearest_in_reach < map_r2 ? nearest_in_reach : map_r2;
    if (near == 0 && !map_near) return config_.horizon_m;
    // Walk the arc (core/nav/arc_walk.h).
    const double step = config_.step_m > 0.001 ? config_.step_m : 0.001;
    const double walked_m = needed_m < config_.horizon_m ? needed_m : config_.horizon_m;
    int steps = static_cast<int>(std::ceil(walked_m / step));
    if (steps > kMaxSteps) steps = kMaxSteps;
    ArcWalk arc(pose, heading_x, heading_y, speed_mm_s, rotation_deg_s, step);
    const float r2 = static_cast<float>(guard_radius_m_ * guard_radius_m_);
    const float radius_filter = static_cast<float>(guard_radius_m_) * 1.0001f;
    for (int s = 1; s <= steps; ++s) {
      arc.advance();
      const float x = arc.x_m(), y = arc.y_m();
      for (std::size_t i = 0; i < near; ++i) {
        const float dx = px[i] - x;
        if (std::fabs(dx) > radius_filter) continue;
        const float dy = py[i] - y;
        const float d2 = dx * dx + dy * dy;
        // Inside the guard radius and closer than where the robot stands:
        // this motion would push further into it.
        if (d2 < r2 && d2 < start_d2[i]) return (s - 1) * step;
      }
      if (map_near) {
        const float d2 = sides.nearest_d2(x, y, map_r);
        if (d2 < map_r2 && d2 < map_start_d2 * kMapSlack) return (s - 1) * step;
      }
    }
    return config_.horizon_m;
  }

 private:
  struct Echo {
    float x_m[3];  // float: 0.1 mm over 100 m, half the memory
    float y_m[3];
    std::uint64_t time_us;
  };

  // Squared distance from a point to the square cell (x, y) of side `cell`.
  static float square_d2(float px, float py, int x, int y, float cell) {
    const float half = 0.5f * cell;
    float ex = std::fabs(px - (static_cast<float>(x) + 0.5f) * cell) - half;
    float ey = std::fabs(py - (static_cast<float>(y) + 0.5f) * cell) - half;
    ex = ex > 0.0f ? ex : 0.0f;
    ey = ey > 0.0f ? ey : 0.0f;
    return ex * ex + ey * ey;
  }

  // A map's obstacle cells beside and behind the robot as it stands at the
  // start of the arc (more than 45 degrees off its heading). Ahead, the
  // front discs and the echoes see, and the path keeps to free C-space,
  // whose 3-cell bound at 0.1 m lets the disc touch an obstacle cell: a
  // check ahead would stop the robot on every path along that bound.
  template <typename Map>
  struct MapSides {
    const Map* map;  // null: no map
    float cell;
    float from_x, from_y, heading_x, heading_y;

    bool beside(int x, int y) const {
      const float vx = (static_cast<float>(x) + 0.5f) * cell - from_x,
                  vy = (static_cast<float>(y) + 0.5f) * cell - from_y;
      const float along = vx * heading_x + vy * heading_y;
      return along < 0.0f || along * along < 0.5f * (vx * vx + vy * vy);
    }
    // The squared distance from (px, py) to the nearest such cell whose
    // square lies within r; r * r when none does. Bounded by kMaxMapSpan.
    float nearest_d2(float px, float py, float r) const {
      float nearest = r * r;
      if (map == nullptr) return nearest;
      // A finer grid than the span allows is scanned within half the span
      // of the centre's cell, so the cells nearest the disc are always seen.
      const float reach_cells = r / cell < 0.5f * kMaxMapSpan ? r / cell : 0.5f * kMaxMapSpan;
      const int x0 = static_cast<int>(std::floor(px / cell - reach_cells)),
                x1 = static_cast<int>(std::floor(px / cell + reach_cells));
      const int y0 = static_cast<int>(std::floor(py / cell - reach_cells)),
                y1 = static_cast<int>(std::floor(py / cell + reach_cells));
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          if (!map->inside(x, y) || !map->occupied(x, y) || !beside(x, y)) continue;
          const float d2 = square_d2(px, py, x, y, cell);
          if (d2 < nearest) nearest = d2;
        }
      }
      return nearest;
    }
  };

  template <typename Map>
  double limit_along(const GridPose& pose, double speed_mm_s, double rotation_deg_s, std::uint64_t now_us,
                     const Map* map, double cell_m) const {
    // v * latency + v^2 / (2 a) <= free travel: the largest such v. The
    // arc beyond what this speed needs cannot lower it, so it is not walked.
    const double a = config_.deceleration_mm_s2, t = config_.latency_s;
    const double needed_mm = stopping_distance_mm(speed_mm_s, t, a);
    const double free_mm =
        free_travel_m(pose, speed_mm_s, rotation_deg_s, now_us, needed_mm * 1e-3, map, cell_m) * 1000.0;
    if (free_mm >= needed_mm) return speed_mm_s;
    const double v = speed_to_stop_within_mm_s(free_mm, t, a);
    return v < speed_mm_s ? v : speed_mm_s;
  }

  ProximityGuardConfig config_{};
  double guard_radius_m_ = 0.27;
  double map_radius_m_ = 0.25;
  double core_cos_ = 1.0;
  double core_sin_ = 0.0;
  Echo echoes_[N] = {};
  std::size_t count_ = 0;
  std::size_t next_ = 0;
};

}  // namespace safepath

// One control tick of the robot (paper, Section VI.3): sense -> map ->
// plan -> act. Sonar readings update the HIMM certainty grid, cells whose
// obstacle state flips are passed to the HNN planner (which re-plans with
// its sweep budget, restarting its field after added obstacles), and the
// follower turns the path into wheel commands. Every step is bounded: the
// readings per tick, the cells per reading and the planner's O(N) decision.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/math/elementary.h"
#include "core/nav/follower.h"
#include "core/nav/grid_pose.h"
#include "core/nav/look_ahead.h"
#include "core/nav/occupancy_grid.h"
#include "core/nav/proximity_guard.h"
#include "core/nav/robot_data.h"
#include "core/nav/sonar_health.h"
#include "core/nav/unseen_space.h"
#include "core/plan/planner.h"

namespace safepath {

enum class NavigatorState : unsigned char { idle, navigating, arrived, no_path, link_lost, fault };

constexpr const char* to_string(NavigatorState s) {
  switch (s) {
    case NavigatorState::idle:
      return "idle";
    case NavigatorState::navigating:
      return "navigating";
    case NavigatorState::arrived:
      return "arrived";
    case NavigatorState::no_path:
      return "no_path";
    case NavigatorState::link_lost:
      return "link_lost";
    case NavigatorState::fault:
      return "fault";
  }
  return "unknown";
}

struct NavigatorConfig {
  double resolution_m = 0.1;          // 10 m x 10 m as 100 x 100 cells (the paper)
  double robot_radius_mm = 250.0;     // grown into C-space
  double sonar_limit_mm = 1500.0;     // the paper's effective sonar range
  double lookahead_cells = 4.0;       // the follower aims this far along the path
  double beam_flank_rad = 0.26;       // 15 degrees: the beam edges, cleared like the axis (30 degree beam)
  double clearance_margin_mm = 50.0;  // added to the robot radius for C-space
  // The margin to the nearest point of each obstacle cell's square (the
  // map knows only that a surface lies somewhere in it) instead of to its
  // centre: the robot's centre keeps radius + margin from every surface
  // the map holds, whatever the cell size (surface_clearance_radius_cells),
  // wherever that leaves a way. C-space blocks by the centre rule; the
  // cells the surface rule blocks besides are a keep-out zone (HnnParams::
  // keepout_radius_cells) costing surface_margin_strength extra steps
  // each, so a path keeps the full margin unless the way round is longer
  // than that, and a passage only the centre rule leaves open (a 0.9 m door
  // a phantom narrows) stays passable.
  bool margin_to_surface = true;
  double surface_margin_strength = 10.0;
  double free_growth_mm = 150.0;  // a disc's free distance grows at most this per reading
  // The way back on the robot's own trail: the follower takes the length
  // of path ahead that runs on cells the robot's body has covered (the
  // HIMM trail, cells wholly inside the disc where it stood; up to this
  // far) as free distance when the sonars report less. The body swept that
  // space, so a short echo there is a phantom or a wall beside the trail
  // (the proximity guard still stops the robot for any echo in its way,
  // and C-space keeps the path off every obstacle the map holds). 0: the
  // sonars alone.
  double trail_credit_m = 3.0;
  // No path: turn in place this long to let the sonars re-examine the
  // surroundings (sonar artefacts fade as rays pass through them) before
  // giving up. Durations are measured from the ticks' times (now_us), so
  // they hold at any control period.
  std::uint32_t no_path_patience_us = 6000000;
  // How long the guard may hold the robot still on a usable path before
  // that counts as no path (longer than the guard's 4 s echo memory, so one
  // spurious echo only pauses the robot).
  std::uint32_t held_patience_us = 6000000;
  // A search that failed is over only once the robot has driven this far
  // on a usable path: a path that comes and goes as the sonar re-maps one
  // cell (turning towards it, the robot loses it, turns back and finds it
  // again) would otherwise restart the patience forever.
  double progress_m = 0.3;
  // Driving less than progress_m for this long on a usable path (turning
  // in place that never lines up, a guard that lets it creep) counts as no
  // path too, so no failure goes on without an end.
  std::uint32_t stall_patience_us = 30000000;
  std::int16_t search_turn_deg_s = 30;
  // Half-way through that search, forget what was mapped within this radius
  // (sonar artefacts can box the robot in); turning in place re-maps it
  // from fresh readings before the robot moves again. When the search
  // fails again for the same goal, the radius doubles (a phantom that
  // closes a doorway can be metres away), up to the whole map; the robot's
  // trail is never forgotten. no_path when a search fails again after the
  // whole map was forgotten.
  double forget_radius_m = 1.0;
  HimmConfig himm{};
  FollowerConfig follower{};
  ProximityGuardConfig guard{};
  // Towards cells neither an echo nor the robot's body has shown free, at
  // most 100 mm/s, stopping distance permitting (core/nav/unseen_space.h:
  // a thin wall met diagonally is invisible to the ring until it is near).
  UnseenSpaceConfig unseen{};
  SonarHealthConfig sonar_health{};
  // With a front disc (within 35 degrees of forward) marked dead, the
  // heading sweeps while the robot drives: this rotation is added to the
  // follower's, its sign flipping every dead_front_scan_half_us (40 deg/s
  // for 0.5 s: about +-10 degrees, the spacing of the front discs' axes).
  // The sector only the dead disc covered is blind to the others: a convex
  // corner answers only near a beam's axis, and in the campaign's suites
  // with one front disc dead the robot met door jambs it never heard
  // (README, "The P2OS link", the faults table). 0: no sweep.
  std::int16_t dead_front_scan_deg_s = 40;
  std::uint32_t dead_front_scan_half_us = 500000;
  // robot_radius_cells is set from robot_radius_mm. ku = 1: a cell the
  // robot's centre has not been through counts about double, so the way
  // back keeps to the way it came unless a way through space never driven
  // is about half as long (README, "The way back").
  HnnParams hnn = robot_hnn_params();
  // 2 sweeps per decision over the cells up to 4 BFS classes beyond the
  // robot's (planner.h, "Bounded sweeps": the full CDTGSIM's path whenever
  // that path does not leave the robot's classes; cheaper as the robot
  // nears the goal).
  SweepBudget budget = bounded_budget();

  static HnnParams robot_hnn_params() {
    HnnParams p;
    p.ku = 1.0;
    return p;
  }
  static SweepBudget bounded_budget() {
    SweepBudget b;
    b.classes_beyond_start = 4;
    return b;
  }
};

// The planner's parameters a navigator runs with: the configured network,
// and C-space grown by the robot's radius plus the margin, in cells, to
// each obstacle cell's centre; with margin_to_surface a keep-out zone out
// to the radius that keeps that margin to the nearest point of each
// obstacle cell's square.
inline HnnParams navigator_planner_params(const NavigatorConfig& config) {
  HnnParams params = config.hnn;
  const double clearance_cells = (config.robot_radius_mm + config.clearance_margin_mm) * 1e-3 / config.resolution_m;
  params.robot_radius_cells = clearance_cells;
  if (config.margin_to_surface) {
    params.keepout_radius_cells = surface_clearance_radius_cells(clearance_cells);
    params.keepout_strength = config.surface_margin_strength;
  }
  return params;
}

// The parts of one firmware tick, in order: the robot link taking what
// arrived, the HIMM map's rays, the planner's EDT and C-space, its BFS
// order (with a cold field's reset), its sweeps, the path, the decision
// (follower, guard, patience), and the link sending the command. The
// navigator reports mapping to path, the firmware loop the rest.
enum class TickPhase : unsigned char { link_in, mapping, edt, bfs, sweeps, path, decide, link_out };
constexpr int kTickPhaseCount = 8;
struct NoTickObserver {
  void operator()(TickPhase) const {}
};

struct NavigatorInput {
  std::uint64_t now_us = 0;
  bool link_up = false;
  DriveState drive{};
  const SonarReading* readings = nullptr;
  std::size_t reading_count = 0;
  const SonarMount* mounts = nullptr;
  std::size_t mount_count = 0;
};

struct NavigatorOutput {
  std::int16_t translation_mm_s = 0;
  std::int16_t rotation_deg_s = 0;
  NavigatorState state = NavigatorState::idle;
  PlanStatus plan_status = PlanStatus::no_path;
  std::uint32_t sweeps = 0;
  std::size_t cells_changed = 0;  // map cells that flipped this tick
  std::uint32_t dead_discs = 0;   // discs ignored as stuck (bit k: disc k)
};

// PlannerT: the planner's memory layout and capacities; microcontroller
// builds use a compact planner with a short path buffer (the follower only
// needs the path's first cells, so a path_too_long prefix is followed).
// UnseenLimit: whether the unseen-space speed limit is built in
// (NavigatorConfig::unseen); DeadFrontSweep: whether the heading sweep with
// a front disc dead is (NavigatorConfig::dead_front_scan_deg_s). Only the
// Cortex-M0+ image, whose flash they do not fit, goes without them
// (core/app/firmware_config.h).
template <int W, int H, typename PlannerT = Planner<W, H>, bool UnseenLimit = true, bool DeadFrontSweep = true>
class Navigator {
 public:
  using PlannerType = PlannerT;
  static_assert(PlannerT::kWidth == W && PlannerT::kHeight == H,
                "the planner's grid is the navigator's map: Navigator<W, H, Planner<W, H, ...>>");
  static constexpr std::size_t kMaxReadingsPerTick = 32;
  static constexpr std::size_t kMaxDiscs = 32;
  // Echoes the proximity guard remembers: 16 discs fire about 50 readings
  // a second, most of them beyond its reach or without an echo.
  static constexpr std::size_t kGuardEchoes = 64;

  ParamCheck configure(const NavigatorConfig& config) {
    config_ = config;
    config_.hnn = navigator_planner_params(config);
    himm_ = HimmGrid<W, H>(config.himm);
    sonar_health_.configure(config.sonar_health);
    guard_.configure(config.guard, config.robot_radius_mm);
    for (int part = 0; part < 2; ++part) {
      const double flank = config_.beam_flank_rad * (part + 1) / 2.0;
      const math::SinCos turn = math::sin_cos(flank);
      flank_cos_[part] = turn.cos;
      flank_sin_[part] = turn.sin;
    }
    const ParamCheck check = planner_.set_params(config_.hnn);
    reset_map();
    return check;
  }
  void reset_map() {
    himm_.clear();
    guard_.clear();
    trail_x_cells_ = trail_y_cells_ = -1e9;
    planner_.clear_map();
    // The whole-map distance transform now, at set-up, so the control
    // loop's ticks only redo what their sonar readings changed.
    planner_.commit_map_edits();
    // Nothing seen ahead yet: no free distance (it grows by free_growth_mm
    // per reading), so the first no-echo readings do not release full speed.
    for (double& r : last_range_mm_) r = 0.0;
  }
  // The map pose at which the robot's odometry reads (0, 0, 0).
  void set_origin(const GridPose& origin) { origin_ = origin; }
  void set_goal(Cell goal) {
    goal_ = goal;
    state_ = NavigatorState::navigating;
    failed_us_ = 0;
    held_us_ = 0;
    stalled_us_ = 0;
    progress_x_m_ = pose_.x_m;
    progress_y_m_ = pose_.y_m;
    forget_level_ = 0;
    forgot_whole_map_ = false;
  }
  void cancel() { state_ = NavigatorState::idle; }
  NavigatorOutput tick(const NavigatorInput& in) { return tick(in, NoTickObserver{}); }
  // The same, calling observe(TickPhase) as each part of the tick ends
  // (mapping, edt, bfs, sweeps, path; a part that does not run this tick
  // is not reported), so a target can count each part's cost.
  template <typename TickObserver>
  NavigatorOutput tick(const NavigatorInput& in, TickObserver&& observe) {
    NavigatorOutput out;
    pose_ = from_odometry(origin_, in.drive.odometry.x_mm, in.drive.odometry.y_mm, in.drive.odometry.theta_deg);
    // The time this tick stands for: since the previous one (none before the
    // first; a clock that steps back counts nothing; 32 bits hold 71 minutes,
    // a longer gap counts as that).
    const std::uint64_t since_last_us = (have_ticked_ && in.now_us > now_us_) ? in.now_us - now_us_ : 0;
    const std::uint32_t elapsed_us =
        since_last_us < kMaxElapsedUs ? static_cast<std::uint32_t>(since_last_us) : kMaxElapsedUs;
    have_ticked_ = true;
    now_us_ = in.now_us;
    if (!in.link_up) {
      if (state_ == NavigatorState::navigating) state_ = NavigatorState::link_lost;
      out.state = state_;
      return out;  // stop: nothing can be commanded anyway
    }
    if (state_ == NavigatorState::link_lost) state_ = NavigatorState::navigating;
    out.cells_changed = map_readings(in);
    observe(TickPhase::mapping);
    out.dead_discs = sonar_health_.dead_mask();
    if (state_ == NavigatorState::navigating && contact(in.drive)) state_ = NavigatorState::fault;
    if (state_ != NavigatorState::navigating) {
      out.state = state_;
      return out;
    }
    act(out, elapsed_us, observe);
    out.state = state_;
    return out;
  }

  NavigatorState state() const { return state_; }
  const GridPose& pose() const { return pose_; }
  const PlannerT& planner() const { return planner_; }
  const HimmGrid<W, H>& himm() const { return himm_; }
  const SonarHealth<kMaxDiscs>& sonar_health() const { return sonar_health_; }
  // A front disc: one the speed law reads, and whose death starts the sweep.
  static bool faces_forward(const SonarMount& m) { return m.heading_deg <= 35 && m.heading_deg >= -35; }
  // Smallest recent range of the live discs facing within 35 degrees of forward.
  double free_ahead_mm() const {
    double free_mm = 5000.0;
    for (std::size_t d = 0; d < mount_count_ && d < kMaxDiscs; ++d) {
      if (!faces_forward(mounts_[d])) continue;
      if (last_range_mm_[d] < free_mm) free_mm = last_range_mm_[d];
    }
    return free_mm;
  }

 private:
  double res_m() const { return config_.resolution_m; }

  static bool contact(const DriveState& d) {
    return d.left_stalled || d.right_stalled || d.front_bumpers != 0 || d.rear_bumpers != 0;
  }

  std::size_t map_readings(const NavigatorInput& in) {
    std::size_t changed = 0;
    const auto on_change = [this, &changed](int x, int y) {
      planner_.set_obstacle(Cell{x, y}, himm_.occupied(x, y));
      ++changed;
    };
    const double res = config_.resolution_m;
    // Directions by rotation, not trigonometry per ray: one cos/sin pair a
    // tick (the heading); the mounts' and the flanks' turns are cached.
    cache_mount_turns(in);
    const RayDirection forward = RayDirection::of(pose_.heading_rad);
    const double fx = forward.dx, fy = forward.dy;  // forward
    const double lx = fy, ly = -fx;                 // left (y-down frame)
    // Driving consumes the free distance each disc last reported: until
    // its next reading (a reading lost on the link, a disc late in the
    // firing order) the space it vouched for shrinks by the distance driven.
    const double driven_mm = math::hypot(pose_.x_m - last_pose_x_m_, pose_.y_m - last_pose_y_m_) * 1e3;
    last_pose_x_m_ = pose_.x_m;
    last_pose_y_m_ = pose_.y_m;
    // A step longer than 1 m is a changed origin or an odometry reset, not driving.
    if (driven_mm < 1000.0) {
      for (double& r : last_range_mm_) r = r > driven_mm ? r - driven_mm : 0.0;
    }
    const std::size_t n = in.reading_count < kMaxReadingsPerTick ? in.reading_count : kMaxReadingsPerTick;
    for (std::size_t k = 0; k < n; ++k) {
      const SonarReading& r = in.readings[k];
      if (!r.valid || r.disc >= in.mount_count || r.disc >= kMaxDiscs) continue;
      const SonarMount& m = in.mounts[r.disc];
      sonar_health_.observe(r.disc, r.range_mm, r.range_mm >= config_.sonar_health.no_echo_mm, in.now_us, pose_.x_m,
                            pose_.y_m, pose_.heading_rad);
      if (sonar_health_.dead(r.disc)) {
        last_range_mm_[r.disc] = 5000.0;  // nothing known ahead from it
        continue;
      }
      // The free distance a disc reports may shrink at once but grow only
      // by free_growth_mm per reading: one no-echo reading (a wall hit at a
      // shallow angle answers with none) must not release full speed.
      const double grown = last_range_mm_[r.disc] + config_.free_growth_mm;
      last_range_mm_[r.disc] = r.range_mm < grown ? r.range_mm : grown;
      const double sx = pose_.x_m + (m.x_mm * fx + m.y_mm * lx) * 1e-3;
      const double sy = pose_.y_m + (m.x_mm * fy + m.y_mm * ly) * 1e-3;
      // The axis: the heading turned by minus the mount's angle.
      const RayDirection axis = forward.turned(mount_cos_[r.disc], -mount_sin_[r.disc]);
      if (r.range_mm < config_.sonar_health.no_echo_mm)
        guard_.add_echo(sx, sy, axis.dx, axis.dy, r.range_mm, in.now_us);
      const double range_cells = r.range_mm * 1e-3 / res;
      const double limit_cells = config_.sonar_limit_mm * 1e-3 / res;
      himm_.update(sx / res, sy / res, axis, range_cells, limit_cells, on_change);
      // The whole beam, not only its axis, was empty up to the echo: clear
      // along its flanks too (the echo may have come from a flank, so they
      // get no increment). This wipes the phantom cells that wide-beam
      // echoes leave on the axis of sonars that see a wall obliquely.
      // Without an echo the flanks are weak evidence: a wall met at a
      // shallow angle inside the beam reflects the sound away and answers
      // with nothing, so they lower only cells that are not obstacles (a
      // wall once seen is not eroded by the beam edges that graze it).
      const bool echo = range_cells < limit_cells;
      const double flank_length = echo ? range_cells - 1.0 : limit_cells;
      const Evidence flank_evidence = echo ? Evidence::direct : Evidence::weak;
      for (int part = 0; part < 2; ++part) {
        himm_.clear_ray(sx / res, sy / res, axis.turned(flank_cos_[part], -flank_sin_[part]), flank_length, on_change,
                        flank_evidence, echo);
        himm_.clear_ray(sx / res, sy / res, axis.turned(flank_cos_[part], flank_sin_[part]), flank_length, on_change,
                        flank_evidence, echo);
      }
    }
    himm_.mark_body(pose_.x_m / res, pose_.y_m / res, config_.robot_radius_mm * 1e-3 / res, on_change);
    // The trail, again only once the robot has moved a quarter cell.
    const double moved_x = pose_.x_m / res - trail_x_cells_, moved_y = pose_.y_m / res - trail_y_cells_;
    if (moved_x * moved_x + moved_y * moved_y >= 0.0625) {
      trail_x_cells_ = pose_.x_m / res;
      trail_y_cells_ = pose_.y_m / res;
      himm_.mark_trail(trail_x_cells_, trail_y_cells_, config_.robot_radius_mm * 1e-3 / res, on_change);
      mark_proven(trail_x_cells_, trail_y_cells_);
    }
    mounts_ = in.mounts;
    mount_count_ = in.mount_count;
    return changed;
  }

  // cos/sin of each disc's mount angle, recomputed for a disc whose angle
  // differs from the cached one (normally only on the first tick).
  void cache_mount_turns(const NavigatorInput& in) {
    for (std::size_t d = 0; d < in.mount_count && d < kMaxDiscs; ++d) {
      if (mount_cached_[d] && in.mounts[d].heading_deg == cached_heading_deg_[d]) continue;
      const double turn = in.mounts[d].heading_deg * kPiValue / 180.0;
      const math::SinCos mount_turn = math::sin_cos(turn);
      mount_cos_[d] = mount_turn.cos;
      mount_sin_[d] = mount_turn.sin;
      cached_heading_deg_[d] = in.mounts[d].heading_deg;
      mount_cached_[d] = true;
      if constexpr (DeadFrontSweep) {
        const std::uint32_t bit = std::uint32_t{1} << d;
        front_disc_mask_ = faces_forward(in.mounts[d]) ? (front_disc_mask_ | bit) : (front_disc_mask_ & ~bit);
      }
    }
  }

  template <typename TickObserver>
  void act(NavigatorOutput& out, std::uint32_t elapsed_us, TickObserver& observe) {
    const Cell here = cell_of(pose_.x_m, pose_.y_m, config_.resolution_m);
    const Cell start = nearest_unblocked(here);  // brings the EDT and C-space up to date
    // A goal inside grown C-space (or under a sonar artefact) is approached
    // at the nearest free cell within a few cells instead.
    const Cell goal = nearest_unblocked(goal_);
    observe(TickPhase::edt);
    // The planner's own map phase finds nothing left to do: it counts with the BFS.
    const PlanStatus status = planner_.plan(start, goal, config_.budget, [&observe](PlanPhase phase) {
      if (phase == PlanPhase::order) observe(TickPhase::bfs);
      if (phase == PlanPhase::sweeps) observe(TickPhase::sweeps);
      if (phase == PlanPhase::path) observe(TickPhase::path);
    });
    out.plan_status = status;
    out.sweeps = planner_.last_sweeps().sweeps_run;
    // A path longer than the buffer still starts with the buffer's cells,
    // each a steepest-ascent step towards the goal.
    const bool usable = status == PlanStatus::ok || (status == PlanStatus::path_too_long && !planner_.path().empty());
    // Held: the guard has kept the robot from driving the path for
    // held_patience_us (what it guards against is not in the plan, such
    // as an echo the map has not confirmed): search as if there were no
    // path, for one full patience, so a robot that cannot move ends in a
    // clear state (no_path) instead of standing forever.
    // Progress: the robot has driven progress_m since the last mark.
    const double progress_x = pose_.x_m - progress_x_m_, progress_y = pose_.y_m - progress_y_m_;
    if (progress_x * progress_x + progress_y * progress_y >= config_.progress_m * config_.progress_m) {
      progress_x_m_ = pose_.x_m;
      progress_y_m_ = pose_.y_m;
      stalled_us_ = 0;
      failed_us_ = 0;  // a search that failed is over
    } else {
      stalled_us_ = saturating_add(stalled_us_, elapsed_us);
    }
    if (!usable || held_us_ >= config_.held_patience_us || stalled_us_ >= config_.stall_patience_us) {
      const std::uint32_t failed_before_us = failed_us_;
      failed_us_ = saturating_add(failed_us_, elapsed_us);
      const std::uint32_t half_us = config_.no_path_patience_us / 2;
      if (failed_before_us < half_us && failed_us_ >= half_us) {
        // The whole map was forgotten and mapped again from fresh readings,
        // and the search fails again: give up. (Waiting for a full patience
        // of failing instead never ends when each forgetting opens a path
        // for a moment: the robot would drive, fail and forget forever.)
        if (forgot_whole_map_) {
          state_ = NavigatorState::no_path;
          return;
        }
        const auto on_change = [this](int x, int y) { planner_.set_obstacle(Cell{x, y}, himm_.occupied(x, y)); };
        himm_.clear_disc(pose_.x_m / res_m(), pose_.y_m / res_m(), forget_radius_m() / res_m(), on_change);
        if (forget_level_ < kMaxForgetLevel) ++forget_level_;
        forgot_whole_map_ = forgot_whole_map_ || forget_covers_map(forget_radius_m_at(forget_level_ - 1));
      }
      if (failed_us_ >= config_.no_path_patience_us) {
        held_us_ = 0;
        stalled_us_ = 0;
        if (forgot_whole_map_) {
          state_ = NavigatorState::no_path;
        } else {
          failed_us_ = 0;  // search again, forgetting wider half-way
          out.rotation_deg_s = config_.search_turn_deg_s;
        }
      } else {
        out.rotation_deg_s = config_.search_turn_deg_s;
      }
      return;
    }
    const auto& path = planner_.path();
    // Aim at the farthest look-ahead cell whose chord keeps to free C-space
    // and to the path's margin (core/nav/look_ahead.h).
    const std::size_t lookahead = config_.lookahead_cells > 0.0 ? static_cast<std::size_t>(config_.lookahead_cells) : 0;
    const std::size_t ahead = look_ahead_index(planner_, pose_, config_.resolution_m, lookahead);
    const Cell target = planner_.path_cell(ahead);
    const double res = config_.resolution_m;
    const double sonar_free_mm = free_ahead_mm();
    const double trail_free_mm = trail_ahead_mm(path.size());
    FollowerCommand cmd =
        follow(pose_, (target.x + 0.5) * res, (target.y + 0.5) * res, (goal.x + 0.5) * res, (goal.y + 0.5) * res,
               trail_free_mm > sonar_free_mm ? trail_free_mm : sonar_free_mm, config_.follower);
    if (cmd.arrived) {
      state_ = NavigatorState::arrived;
      return;
    }
    // A dead front disc leaves a sector no live axis covers; a door jamb
    // there answers no other disc, so the robot sweeps its heading while
    // driving to bring their axes across it (NavigatorConfig::dead_front_scan_deg_s).
    if constexpr (DeadFrontSweep) {
      if (config_.dead_front_scan_deg_s != 0 && config_.dead_front_scan_half_us != 0 && cmd.translation_mm_s > 0 &&
          (sonar_health_.dead_mask() & front_disc_mask_) != 0) {
        const bool scan_left = (now_us_ / config_.dead_front_scan_half_us) % 2 == 0;
        const int scan = scan_left ? config_.dead_front_scan_deg_s : -config_.dead_front_scan_deg_s;
        // Within the follower's turn-rate limit, as every command.
        const int limit = static_cast<int>(config_.follower.max_turn_deg_s);
        int rotation = cmd.rotation_deg_s + scan;
        rotation = rotation > limit ? limit : (rotation < -limit ? -limit : rotation);
        cmd.rotation_deg_s = static_cast<std::int16_t>(rotation);
      }
    }
    // The guard and the unseen-space limit may only lower the speed (they never turn).
    double allowed = guard_.speed_limit_mm_s(pose_, cmd.translation_mm_s, cmd.rotation_deg_s, now_us_, &himm_, res);
    // The unseen-space limit never goes below its floor: with the guard at
    // or under it, it cannot lower the speed, so it is not walked.
    if constexpr (UnseenLimit) {
      if (allowed > config_.unseen.speed_mm_s) {
        const double unseen = UnseenSpaceLimit::speed_limit_mm_s(
            himm_, pose_, cmd.translation_mm_s, cmd.rotation_deg_s, res, config_.robot_radius_mm, config_.unseen,
            config_.guard.latency_s, config_.guard.deceleration_mm_s2);
        if (unseen < allowed) allowed = unseen;
      }
    }
    out.translation_mm_s = allowed < cmd.translation_mm_s ? static_cast<std::int16_t>(allowed) : cmd.translation_mm_s;
    held_us_ = (cmd.translation_mm_s > 0 && out.translation_mm_s == 0) ? saturating_add(held_us_, elapsed_us) : 0;
    out.rotation_deg_s = cmd.rotation_deg_s;
  }

  double forget_radius_m_at(int level) const {
    double r = config_.forget_radius_m > 0.0 ? config_.forget_radius_m : res_m();
    for (int k = 0; k < level; ++k) r *= 2.0;
    return r;
  }
  double forget_radius_m() const { return forget_radius_m_at(forget_level_); }
  // A disc of this radius around the robot covers every cell of the map.
  bool forget_covers_map(double radius_m) const {
    const double w = static_cast<double>(W) * res_m(), h = static_cast<double>(H) * res_m();
    return radius_m * radius_m >= w * w + h * h;
  }

  // How far the path ahead runs on the robot's own trail (mm, one cell per
  // step, so a diagonal counts short; up to trail_credit_m): space its
  // body has covered.
  double trail_ahead_mm(std::size_t path_cells) const {
    const double credit_cells = config_.trail_credit_m / config_.resolution_m;
    if (!(credit_cells >= 1.0)) return 0.0;
    std::size_t n = path_cells;
    if (credit_cells < static_cast<double>(n)) n = static_cast<std::size_t>(credit_cells) + 1;
    std::size_t k = 1;
    while (k < n && swept(planner_.path_cell(k))) ++k;
    return static_cast<double>(k - 1) * config_.resolution_m * 1e3;
  }

  // The robot's body has covered this cell (a trail cell of the HIMM map).
  bool swept(Cell c) const { return HimmGrid<W, H>::inside(c.x, c.y) && himm_.trail(c.x, c.y); }

  // The cells within 0.75 cell of the robot's centre (cell units): the
  // centre's trail, thick enough that its diagonal steps stay legal.
  void mark_proven(double cx, double cy) {
    constexpr double kReach = 0.75;
    for (int y = static_cast<int>(std::floor(cy - kReach)); y <= static_cast<int>(std::floor(cy + kReach)); ++y) {
      for (int x = static_cast<int>(std::floor(cx - kReach)); x <= static_cast<int>(std::floor(cx + kReach)); ++x) {
        const double ddx = x + 0.5 - cx, ddy = y + 0.5 - cy;
        if (ddx * ddx + ddy * ddy > kReach * kReach || !HimmGrid<W, H>::inside(x, y)) continue;
        if (!himm_.occupied(x, y)) planner_.set_proven(Cell{x, y});
      }
    }
  }

  // The robot's own cell can fall inside grown C-space (near a wall): plan
  // from the nearest free cell within a few cells instead. Returns `here`
  // when none is free (plan() then reports it blocked).
  Cell nearest_unblocked(Cell here) {
    planner_.commit_map_edits();
    if (!planner_.blocked(here)) return here;
    for (int r = 1; r <= 4; ++r) {
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          if ((dx < 0 ? -dx : dx) != r && (dy < 0 ? -dy : dy) != r) continue;
          const Cell c{here.x + dx, here.y + dy};
          if (!planner_.blocked(c)) return c;
        }
      }
    }
    return here;  // plan() then reports start_blocked
  }

  NavigatorConfig config_{};
  PlannerT planner_;
  HimmGrid<W, H> himm_;
  SonarHealth<kMaxDiscs> sonar_health_;
  ProximityGuard<kGuardEchoes> guard_;
  std::uint64_t now_us_ = 0;
  GridPose origin_{};
  GridPose pose_{};
  Cell goal_{0, 0};
  NavigatorState state_ = NavigatorState::idle;
  bool have_ticked_ = false;
  static constexpr std::uint32_t kMaxElapsedUs = 0xFFFFFFFFu;
  static std::uint32_t saturating_add(std::uint32_t a, std::uint32_t b) {
    return b > kMaxElapsedUs - a ? kMaxElapsedUs : a + b;
  }
  std::uint32_t failed_us_ = 0;   // how long the search for a path has failed
  std::uint32_t held_us_ = 0;     // how long the guard has stopped the robot on its path
  std::uint32_t stalled_us_ = 0;  // how long since the robot last drove progress_m
  double progress_x_m_ = 0.0;     // where it was then
  double progress_y_m_ = 0.0;
  // Forgetting rounds for this goal: each doubles the radius.
  static constexpr int kMaxForgetLevel = 24;
  int forget_level_ = 0;
  bool forgot_whole_map_ = false;
  double trail_x_cells_ = -1e9;  // where the trail was last marked (cells)
  double trail_y_cells_ = -1e9;
  double last_range_mm_[kMaxDiscs] = {};
  double last_pose_x_m_ = 0.0;  // where the free distances were last consumed
  double last_pose_y_m_ = 0.0;
  double mount_cos_[kMaxDiscs] = {};
  double mount_sin_[kMaxDiscs] = {};
  std::int16_t cached_heading_deg_[kMaxDiscs] = {};
  std::uint32_t front_disc_mask_ = 0;  // discs facing within 35 degrees of forward
  bool mount_cached_[kMaxDiscs] = {};
  double flank_cos_[2] = {1.0, 1.0};  // the beam's half and full flank angle
  double flank_sin_[2] = {0.0, 0.0};
  const SonarMount* mounts_ = nullptr;
  std::size_t mount_count_ = 0;
};

}  // namespace safepath

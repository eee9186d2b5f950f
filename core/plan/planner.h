// The per-decision planning pipeline (paper, Section V, steps 1-7), with all
// storage sized at compile time. Place instances statically (they are large)
// and drive them with plan() once per decision.
//
//   map edits -> EDT + C-space growth -> CDT from the goal -> budgeted
//   CDTGSIM sweeps -> steepest-ascent path
//
// On-line use (step 7): edit obstacles between decisions and call plan()
// again. The field is kept (warm start) when the map did not change or only
// lost obstacles: the old field is then still a sub-solution and sweeps keep
// raising it. After any added obstacle, a changed goal or changed
// parameters the field restarts from 0, because a warm start from a
// super-solution can create local maxima (README, "No local maxima, and
// when that holds").
//
// Bounded sweeps (SweepBudget::classes_beyond_start = K): the BFS stops once
// it holds every cell of class <= class(start) + K, and the sweeps update
// only those. Cells beyond keep their values (0 after a restart), so the
// field stays a sub-solution and every swept cell still has a neighbour
// with a larger contribution: the ascent from start, which only climbs,
// meets no local maximum either. After a restart, s sweeps give the cells
// of class <= class(start) + K - 2(s - 1) exactly the values the full
// sweeps give (a cell reads neighbours at most 2 classes further, and each
// sweep carries the boundary's difference at most 2 classes inwards), so
// with K >= 2s a path that stays within class(start) is the full
// CDTGSIM's path. The cost per decision falls with the robot's class.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "core/plan/cdt.h"
#include "core/plan/distance_transform.h"
#include "core/plan/ext_float.h"
#include "core/plan/grid.h"
#include "core/plan/hnn_coefficients.h"
#include "core/plan/hnn_field.h"
#include "core/plan/hnn_field_fixed.h"
#include "core/plan/hnn_field_paged.h"
#include "core/plan/hnn_params.h"
#include "core/plan/host_clones.h"
#include "core/plan/path.h"
#include "core/plan/status.h"
#include "core/plan/step_path.h"

namespace safepath {

struct SweepBudget {
  static constexpr std::uint32_t kWholeMap = kWholeMapClasses;
  std::uint32_t sweeps = 2;           // sweeps per decision (the paper's setting)
  bool until_converged = false;       // instead: sweep until the field settles
  float tolerance = 1e-6f;            // converged when no x rose by more than this (relative)
  std::uint32_t max_sweeps = 100000;  // bound for until_converged
  // Bounded sweeps: update only the cells whose BFS class is at most the
  // start's plus this many (kWholeMap: every reachable cell, the paper's
  // CDTGSIM). See Planner, "Bounded sweeps".
  std::uint32_t classes_beyond_start = kWholeMap;
};

// The phases of one decision, reported to plan()'s observer as each ends
// (a benchmark's clock or a target's instruction counter reads them).
enum class PlanPhase : unsigned char {
  map,     // EDT, C-space and legal moves brought up to date with the edits
  order,   // start and goal checked, the CDT from the goal, a cold field if needed
  sweeps,  // the budgeted sweeps
  path,    // the steepest ascent from the start
};
struct NoPhaseObserver {
  void operator()(PlanPhase) const {}
};

struct SweepReport {
  std::uint32_t sweeps_run = 0;
  float last_rise = 0.0f;  // largest relative rise of x in the last sweep (until_converged only)
  bool converged = false;  // until_converged only: the last sweep rose by <= tolerance
};

// How the planner stores its per-cell state.
//   fast:    float-mantissa potential swept four lanes at a time (SIMD on
//            hosts), squared distances in 16 bits (saturated, as the
//            compact layouts', just beyond what the parameters read, so the
//            full EDT finishes each row in a few steps; exact to 255.99
//            cells with keep_exact_distances): 15 bytes per cell, and the
//            path as steps (0.63 bytes per cell of its capacity).
//   compact: fixed-point potential (hnn_field_fixed.h, integer arithmetic
//            only, for MCUs without an FPU) and squared distances in a
//            byte, saturated at the largest square the C-space and the
//            safety weights need (needed_saturation: 25 with the default
//            parameters; at most 255, so clearances read at most 15.97
//            cells, which bounds Dsafe and the robot radius): 10 bytes per cell.
//   compact_fpu: as compact, with the paged single-float potential
//            (hnn_field_paged.h) for MCUs with a single-precision FPU
//            (Cortex-M4F, M7): 10 bytes per cell, a third of the sweep's
//            instructions there.
enum class PlannerMemory : unsigned char { fast, compact, compact_fpu };

// UnknownCost: whether a compact layout has the unknown-space weights
// (HnnParams::ku; the fast layout always has them).
// The fast layout keeps squared distances in 16 bits, 2 bytes per cell
// less than 32: with keep_exact_distances exact on grids up to about
// 360 x 360 and saturated at 65535 on larger ones (255.99 cells).
// The path: as steps (step_path.h: 0.63 bytes per cell of capacity
// against 2 or 4 for indices) in the fast layout and in compact_fpu (the
// M4F image: 1.5 KB of RAM less), as indices in compact, whose part (the
// M0+) has 64 KiB of flash, nearly all used, and the step decoder costs
// about 240 B of it.
template <int W, int H, PlannerMemory Memory, int MaxSafeDistanceCells, bool UnknownCost>
struct PlannerStorage {
  using Field = HnnField<W, H, MaxSafeDistanceCells>;
  using DistSq = std::uint16_t;
};
template <int W, int H, int MaxSafeDistanceCells>
struct CompactDistances {
  using DistSq = std::uint8_t;
  static_assert(H + 2 <= 255, "compact planners keep column distances in a byte: H + 2 <= 255");
  static_assert(MaxSafeDistanceCells * MaxSafeDistanceCells < 255,
                "compact planners saturate squared distances at 255: MaxSafeDistanceCells <= 15");
};
template <int W, int H, int MaxSafeDistanceCells, bool UnknownCost>
struct PlannerStorage<W, H, PlannerMemory::compact, MaxSafeDistanceCells, UnknownCost>
    : CompactDistances<W, H, MaxSafeDistanceCells> {
  using Field = FixedHnnField<W, H, MaxSafeDistanceCells, UnknownCost>;
};
template <int W, int H, int MaxSafeDistanceCells, bool UnknownCost>
struct PlannerStorage<W, H, PlannerMemory::compact_fpu, MaxSafeDistanceCells, UnknownCost>
    : CompactDistances<W, H, MaxSafeDistanceCells> {
  using Field = PagedHnnField<W, H, MaxSafeDistanceCells, UnknownCost>;
};

// UnknownCost (compact layouts): give them the unknown-space weights too,
// at a few instructions per cell and sweep; the firmware images leave it
// off (firmware_config.h).
template <int W, int H, std::size_t MaxPathCells = static_cast<std::size_t>(W) * H, int MaxSafeDistanceCells = 32,
          PlannerMemory Memory = PlannerMemory::fast, bool UnknownCost = false>
class Planner {
 public:
  using Shape = GridShape<W, H>;
  using Index = typename Shape::Index;
  using Storage = PlannerStorage<W, H, Memory, MaxSafeDistanceCells, UnknownCost>;
  using DistSq = typename Storage::DistSq;
  // The path's storage: see "The path" above PlannerStorage.
  using Path = std::conditional_t<Memory == PlannerMemory::compact, PathBuffer<Index, MaxPathCells>,
                                  StepPath<Shape, MaxPathCells>>;
  static_assert(
      is_potential_field<typename Storage::Field, DistSq>::value,
      "a potential field provides set_params, clear, reset, map_changed, sweep<TrackRise, DistSq>, potential, "
      "contribution and kExponentRangeBits (core/plan/hnn_coefficients.h, is_potential_field)");
  static constexpr int kWidth = W;
  static constexpr int kHeight = H;
  static constexpr int kMaxSafeDistanceCells = MaxSafeDistanceCells;
  // The compact layouts' byte distances: saturated just beyond what the
  // parameters read, so map edits are redone only in a window around them.
  static constexpr bool kByteDistances = sizeof(DistSq) == 1;

  Planner() {
    resize(W, H);
    set_params(HnnParams{});
  }

  // ---- parameters -------------------------------------------------------
  // Invalid parameters are refused (the previous ones stay) and plan()
  // returns bad_params until valid ones are set.
  ParamCheck set_params(const HnnParams& params) {
    ParamCheck check =
        check_params(params, static_cast<double>(MaxSafeDistanceCells), static_cast<double>(Shape::kCells),
                     max_radius_cells(), Storage::Field::kExponentRangeBits);
    if (check == ParamCheck::ok && !Storage::Field::kUnknownCost && params.ku != 0.0)
      check = ParamCheck::ku_unsupported;
    params_valid_ = check == ParamCheck::ok;
    if (!params_valid_) return check;
    const bool radius_changed = params.robot_radius_cells != params_.robot_radius_cells;
    params_ = params;
    keepout_below_sq_ = keepout_below_sq(params_);
    field_.set_params(params_);
    field_stale_ = true;
    if (radius_changed) mark_whole_map_dirty();
    apply_saturation();
    return check;
  }
  // The fast layout saturates its distances too, just beyond what the
  // parameters read, so its full transform takes a few whole-row steps
  // per row (distance_transform.h) and the same decisions. Exact
  // distances (every clearance true, up to 255.99 cells) are for callers
  // that read clearances far from walls: a picture of the world's
  // clearance, say. path_min_clearance() is exact either way.
  void keep_exact_distances(bool exact) {
    exact_distances_ = exact;
    apply_saturation();
  }
  const HnnParams& params() const { return params_; }
  // Largest robot radius the stored distances can tell apart.
  static double max_radius_cells() {
    return DistanceTransform<W, H, DistSq>::kSaturated ? std::sqrt(static_cast<double>(DistSq(~DistSq{0}))) : HUGE_VAL;
  }

  // ceil(keepout_radius_cells^2), below which a squared distance lies in
  // the keep-out zone (the weights' rule, HnnCoefficients); 0 without one.
  static std::uint32_t keepout_below_sq(const HnnParams& params) {
    if (!(params.keepout_radius_cells > 0.0)) return 0u;
    const double sq = std::ceil(params.keepout_radius_cells * params.keepout_radius_cells);
    return sq > 65535.0 ? 65535u : static_cast<std::uint32_t>(sq);
  }
  // Planners store min(d^2, this), capped at their type (the fast layout
  // not with keep_exact_distances): every squared distance below ceil(r^2)
  // (C-space), ceil(Dsafe^2) (safety weights) and the keep-out radius's
  // square stays exact, and a saturated value still reads as "clear of all
  // three". Compact planners report clearances up to its square root only.
  static std::uint32_t needed_saturation(const HnnParams& params, double cap = 255.0) {
    const double radius_sq = std::ceil(params.robot_radius_cells * params.robot_radius_cells);
    const double dsafe_sq = std::ceil(params.dsafe_cells * params.dsafe_cells);
    const double keepout_sq = std::ceil(params.keepout_radius_cells * params.keepout_radius_cells);
    const double wider = radius_sq > dsafe_sq ? radius_sq : dsafe_sq;
    const double top = wider > keepout_sq ? wider : keepout_sq;
    return top < 1.0 ? 1u : (top > cap ? static_cast<std::uint32_t>(cap) : static_cast<std::uint32_t>(top));
  }

  // ---- the map ----------------------------------------------------------
  // Active map size (<= W x H); cells beyond it are walls. Clears the map.
  bool resize(int width, int height) {
    if (width < 1 || height < 1 || width > W || height > H) return false;
    width_ = width;
    height_ = height;
    for (std::size_t i = 0; i < Shape::kPaddedCells; ++i) {
      const Cell c = Shape::cell(i);
      flags_[i] = (Shape::is_border(i) || c.x >= width_ || c.y >= height_) ? cell_flag::kObstacle : 0;
      dist_sq_[i] = 0;
    }
    field_.clear();  // the whole grid, and what it learnt: later resets cover only the active map
    mark_whole_map_dirty();
    field_stale_ = true;
    return true;
  }
  void clear_map() { resize(width_, height_); }
  int width() const { return width_; }
  int height() const { return height_; }
  bool contains(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }

  // Marks a cell as obstacle or free; false when outside the map.
  bool set_obstacle(Cell c, bool obstacle) {
    if (!contains(c)) return false;
    std::uint8_t& f = flags_[Shape::index(c)];
    const bool was = (f & cell_flag::kObstacle) != 0;
    if (was == obstacle) return true;
    f = obstacle ? static_cast<std::uint8_t>(f | cell_flag::kObstacle)
                 : static_cast<std::uint8_t>(f & ~cell_flag::kObstacle);
    mark_dirty(c);
    if (obstacle) field_stale_ = true;  // an added obstacle makes the old field a super-solution
    return true;
  }
  bool obstacle(Cell c) const { return contains(c) && (flags_[Shape::index(c)] & cell_flag::kObstacle); }
  // The robot's centre has stood in this cell, so a robot centred here fits:
  // C-space never blocks it (an obstacle still does). A doorway the robot
  // came through stays passable on the way back, however the sonar
  // re-maps its jambs. false when outside the map. Cleared with the map.
  bool set_proven(Cell c) {
    if (!contains(c)) return false;
    std::uint8_t& f = flags_[Shape::index(c)];
    if (f & cell_flag::kProven) return true;
    f = static_cast<std::uint8_t>(f | cell_flag::kProven);
    mark_dirty(c);
    return true;
  }
  bool proven(Cell c) const { return contains(c) && (flags_[Shape::index(c)] & cell_flag::kProven); }

  // Makes the next decision redo everything (EDT, CDT, cold field), as if
  // the whole map had changed; benchmarks use it to time full replans.
  void force_full_replan() {
    mark_whole_map_dirty();
    field_stale_ = true;
  }

  // ---- one decision --------------------------------------------------------
  // The paper's steps: the map brought up to date (EDT, C-space), the CDT
  // from the goal (a cold field when the goal, the parameters or an added
  // obstacle require it), the budgeted sweeps, the steepest ascent from the
  // start. phase_done(PlanPhase) is called as each phase ends.
  // Not inlined: called once per decision, and a copy inside each caller
  // only costs a microcontroller's flash.
  template <typename PhaseObserver>
  __attribute__((noinline)) PlanStatus plan(Cell start, Cell goal, const SweepBudget& budget,
                                            PhaseObserver&& phase_done) {
    last_report_ = SweepReport{};
    const PlanStatus ready =
        prepare(start, goal, budget.until_converged ? SweepBudget::kWholeMap : budget.classes_beyond_start, phase_done);
    if (ready != PlanStatus::ok) return ready;
    run_sweeps(budget);
    phase_done(PlanPhase::sweeps);
    const PlanStatus status = extract_path(start);
    phase_done(PlanPhase::path);
    return status;
  }
  PlanStatus plan(Cell start, Cell goal, const SweepBudget& budget) {
    return plan(start, goal, budget, NoPhaseObserver{});
  }

  // Whether a path from start to goal exists (both free, connected in
  // C-space), without sweeping: ok, or the status plan() would return.
  PlanStatus route_status(Cell start, Cell goal, std::uint32_t classes_beyond_start = SweepBudget::kWholeMap) {
    return prepare(start, goal, classes_beyond_start, NoPhaseObserver{});
  }

  // Brings the EDT, C-space and legal moves up to date with the map edits
  // now (plan() does it itself): blocked() and clearance() then describe
  // the current map, and a caller can take this cost out of a timed
  // decision (at set-up, say).
  void commit_map_edits() { update_map(); }

  // ---- results and inspection (after a plan or commit_map_edits) ------------
  const Path& path() const { return path_; }
  Cell path_cell(std::size_t i) const { return Shape::cell(path_[i]); }
  double path_length() const { return octile_length<Shape>(path_); }
  double path_min_clearance() const {
    if constexpr (!kByteDistances) {
      // Every cell saturated: the path keeps off walls by more than the
      // stored distances tell; find how far (a bounded search per cell).
      if (!path_.empty() && min_dist_sq(path_, dist_sq_) >= static_cast<std::uint64_t>(edt_.saturation()))
        return std::sqrt(static_cast<double>(exact_path_dist_sq()));
    }
    return min_clearance(path_, dist_sq_);
  }
  const SweepReport& last_sweeps() const { return last_report_; }
  std::uint32_t field_sweeps() const { return field_sweeps_; }
  // Padded cells the last map update recomputed (all of them, or a window).
  std::size_t last_map_update_cells() const { return last_map_update_cells_; }
  bool ascent_failed() const { return ascent_failed_; }
  std::size_t reachable_count() const { return cdt_.reachable_count(); }

  // The CDTGSIM sweep order (target first); valid after prepare().
  Cell sweep_order_cell(std::size_t q) const { return Shape::cell(cdt_.order()[q]); }

  bool blocked(Cell c) const { return !contains(c) || (flags_[Shape::index(c)] & cell_flag::kBlocked); }
  bool reachable(Cell c) const { return contains(c) && (flags_[Shape::index(c)] & cell_flag::kReached); }
  ExtFloat potential(Cell c) const { return field_.potential(Shape::index(c)); }
  // Natural log of x; -infinity where x = 0 (obstacle or unreached).
  double log_potential(Cell c) const {
    const ExtFloat x = potential(c);
    return x.is_zero() ? -HUGE_VAL : x.log2() * 0.6931471805599453;
  }
  double clearance(Cell c) const { return std::sqrt(static_cast<double>(dist_sq_[Shape::index(c)])); }
  // The squared distance (cells^2) from this cell's centre to the nearest
  // obstacle cell's centre, as C-space and the weights read it (exact
  // below needed_saturation, or everywhere with keep_exact_distances); 0
  // outside the map.
  std::uint32_t clearance_sq(Cell c) const {
    return contains(c) ? static_cast<std::uint32_t>(dist_sq_[Shape::index(c)]) : 0u;
  }
  // Squared distances below this lie in the keep-out zone
  // (ceil(keepout_radius_cells^2)); 0 without one.
  std::uint32_t keepout_below_sq() const { return keepout_below_sq_; }
  bool move_legal(Cell from, int direction) const { return legal(Shape::index(from), direction); }

  // Reached non-target cells with no neighbour whose weighted contribution
  // exceeds their own x (local maxima, or x = 0). Must be 0 after any sweep.
  std::size_t count_cells_without_ascent() const {
    std::size_t count = 0;
    const Index* order = cdt_.order();
    for (std::size_t q = 1; q < cdt_.reachable_count(); ++q) {
      if (best_neighbour(order[q]) == Shape::kNoIndex) ++count;
    }
    return count;
  }

 private:
  // The checks, the map update and the CDT (paper step 1): ok when the
  // sweeps may run.
  template <typename PhaseObserver>
  PlanStatus prepare(Cell start, Cell goal, std::uint32_t classes_beyond_start, PhaseObserver&& phase_done) {
    path_.clear();
    if (!params_valid_) return PlanStatus::bad_params;
    if (!contains(start) || !contains(goal)) return PlanStatus::out_of_bounds;
    update_map();
    phase_done(PlanPhase::map);
    if (blocked(start)) return PlanStatus::start_blocked;
    if (blocked(goal)) return PlanStatus::goal_blocked;
    update_order(goal, start, classes_beyond_start);
    phase_done(PlanPhase::order);
    if (!reachable(start)) return PlanStatus::no_path;
    return PlanStatus::ok;
  }

  // EDT and C-space growth, only when the map changed since the last call.
  // Compact planners' distances saturate within edt_.reach() cells, so
  // when few cells changed they redo only the rectangle those cells can
  // influence (the same result; a tick's few sonar changes then
  // cost a fraction of a full transform).
  void update_map() {
    if (!map_dirty_) return;
    const std::int32_t columns = active_columns();
    const std::int32_t rows = active_rows();
    bool whole = whole_map_dirty_ || dirty_x0_ > dirty_x1_;
    std::int32_t x0 = 0, y0 = 0, x1 = columns - 1, y1 = rows - 1;
    if constexpr (kByteDistances) {
      const std::int32_t reach = edt_.reach();
      if (!whole) {
        x0 = dirty_x0_ - reach < 0 ? 0 : dirty_x0_ - reach;
        y0 = dirty_y0_ - reach < 0 ? 0 : dirty_y0_ - reach;
        x1 = dirty_x1_ + reach > columns - 1 ? columns - 1 : dirty_x1_ + reach;
        y1 = dirty_y1_ + reach > rows - 1 ? rows - 1 : dirty_y1_ + reach;
        // A window's row pass searches up to reach either side; past
        // about a third of the map the whole transform is cheaper.
        whole = 3 * (x1 - x0 + 1) * (y1 - y0 + 1) > columns * rows;
      }
      if (!whole) edt_.update_window(flags_, dist_sq_, x0, y0, x1, y1, columns, rows);
    } else {
      whole = true;
    }
    if (whole) {
      x0 = y0 = 0;
      x1 = columns - 1;
      y1 = rows - 1;
      edt_.compute(flags_, dist_sq_, columns, rows);
    }
    grow_and_legalise(x0, y0, x1, y1);
    field_.map_changed(x0, y0, x1, y1);
    last_map_update_cells_ = static_cast<std::size_t>(x1 - x0 + 1) * static_cast<std::size_t>(y1 - y0 + 1);
    map_dirty_ = false;
    whole_map_dirty_ = false;
    dirty_x0_ = dirty_y0_ = kNoDirtyLow;
    dirty_x1_ = dirty_y1_ = kNoDirtyHigh;
    order_stale_ = true;
  }

  // CDT from the goal (paper step 1) when the map, the goal or the bound
  // changed, or when start lies beyond a bounded search. A changed bound
  // alone keeps the field (the map is the same, so it is still a
  // sub-solution).
  void update_order(Cell goal, Cell start, std::uint32_t classes_beyond_start) {
    const Index goal_index = Shape::index(goal);
    const Index start_index = Shape::index(start);
    if (goal_index != goal_index_) {
      field_stale_ = true;
      field_cleared_ = true;  // nothing of the last target's field helps
    }
    const bool start_beyond = cdt_.bounded() && !(flags_[start_index] & cell_flag::kReached);
    if (order_stale_ || goal_index != goal_index_ || classes_beyond_start != order_bound_ || start_beyond) {
      cdt_.compute(flags_, goal_index, static_cast<std::size_t>(active_columns()),
                   static_cast<std::size_t>(active_rows()), start_index, classes_beyond_start);
      goal_index_ = goal_index;
      order_bound_ = classes_beyond_start;
      order_stale_ = false;
    }
    if (field_stale_) {
      if (field_cleared_) {
        field_.clear();
      } else {
        field_.reset(static_cast<std::size_t>(active_columns()), static_cast<std::size_t>(active_rows()));
      }
      field_sweeps_ = 0;
      field_stale_ = false;
      field_cleared_ = false;
    }
  }

  // CDTGSIM sweeps (paper steps 2-4) within the budget.
  SweepReport run_sweeps(const SweepBudget& budget) {
    SweepReport report;
    const std::uint32_t limit = budget.until_converged ? budget.max_sweeps : budget.sweeps;
    for (std::uint32_t s = 0; s < limit; ++s) {
      ++report.sweeps_run;
      ++field_sweeps_;
      if (!budget.until_converged) {
        if constexpr (Storage::Field::kSweepsInPairs) {
          if (s + 1 < limit) {
            // Two at once, the same values (HnnField::sweep_pair).
            field_.sweep_pair(cdt_.order(), cdt_.reachable_count(), flags_, dist_sq_, 3 * cdt_.largest_class());
            ++s;
            ++report.sweeps_run;
            ++field_sweeps_;
            continue;
          }
        }
        field_.template sweep<false>(cdt_.order(), cdt_.reachable_count(), flags_, dist_sq_);
        continue;
      }
      report.last_rise = field_.template sweep<true>(cdt_.order(), cdt_.reachable_count(), flags_, dist_sq_);
      if (report.last_rise <= budget.tolerance) {
        report.converged = true;
        break;
      }
    }
    last_report_ = report;
    return report;
  }

  // Steepest ascent from start (paper step 6): always to the legal neighbour
  // with the largest weighted contribution w0 * x, which strictly exceeds
  // the current cell's x after any complete sweep.
  PlanStatus extract_path(Cell start) {
    path_.clear();
    ascent_failed_ = false;
    if (!contains(start)) return PlanStatus::out_of_bounds;
    Index current = Shape::index(start);
    if (!(flags_[current] & cell_flag::kReached)) return PlanStatus::no_path;
    path_.push(current);
    // Each step strictly raises x, so no cell repeats: at most W*H steps.
    for (std::size_t step = 0; step < Shape::kCells && current != goal_index_; ++step) {
      const Index next = best_neighbour(current);
      if (next == Shape::kNoIndex) {
        ascent_failed_ = true;  // a local maximum: must never happen (tests check)
        return PlanStatus::no_path;
      }
      if (!path_.push(next)) return PlanStatus::path_too_long;
      current = next;
    }
    return current == goal_index_ ? PlanStatus::ok : PlanStatus::no_path;
  }

  static constexpr std::int32_t kNoDirtyLow = 1 << 30;
  static constexpr std::int32_t kNoDirtyHigh = -(1 << 30);

  void mark_whole_map_dirty() {
    map_dirty_ = true;
    whole_map_dirty_ = true;
  }

  bool obstacle_at(std::int32_t x, std::int32_t y) const {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return true;  // the wall ring and beyond the active map
    return (flags_[Shape::index(Cell{x, y})] & cell_flag::kObstacle) != 0;
  }
  // The smallest squared distance from a path cell to an obstacle cell,
  // exact: rings of growing Chebyshev radius k around each cell, until k^2
  // reaches the best found (or the smallest over the path so far). The
  // wall ring bounds k by the grid's size.
  std::uint32_t exact_path_dist_sq() const {
    std::uint32_t smallest = ~0u;
    const std::int32_t kMaxRing = (W > H ? W : H) + 1;
    for (std::size_t i = 0; i < path_.size(); ++i) {
      const Cell c = Shape::cell(path_[i]);
      std::uint32_t best = smallest;
      for (std::int32_t k = 1; k <= kMaxRing && static_cast<std::uint32_t>(k) * static_cast<std::uint32_t>(k) < best;
           ++k) {
        for (std::int32_t d = -k; d <= k; ++d) {
          const std::uint32_t sq = static_cast<std::uint32_t>(k * k + d * d);
          if (sq >= best) continue;
          if (obstacle_at(c.x + d, c.y - k) || obstacle_at(c.x + d, c.y + k) || obstacle_at(c.x - k, c.y + d) ||
              obstacle_at(c.x + k, c.y + d))
            best = sq;
        }
      }
      if (best < smallest) smallest = best;
    }
    return smallest;
  }

  // Saturate just beyond what the parameters read (C-space below r^2,
  // safety below Dsafe^2, the keep-out zone): a compact planner's map edit
  // then reaches only that far, the fast layout's transform stops there.
  void apply_saturation() {
    constexpr std::int32_t kTypeMax = decltype(edt_)::kTypeMax;
    const std::uint32_t top = (!kByteDistances && exact_distances_)
                                  ? static_cast<std::uint32_t>(kTypeMax)
                                  : needed_saturation(params_, static_cast<double>(kTypeMax));
    if (static_cast<std::int32_t>(top) != edt_.saturation()) {
      edt_.set_saturation(top);
      mark_whole_map_dirty();
    }
  }

  // The map changed at c: extend the padded coordinates of the changed
  // cells' bounding box.
  void mark_dirty(Cell c) {
    map_dirty_ = true;
    if (c.x + 1 < dirty_x0_) dirty_x0_ = c.x + 1;
    if (c.x + 1 > dirty_x1_) dirty_x1_ = c.x + 1;
    if (c.y + 1 < dirty_y0_) dirty_y0_ = c.y + 1;
    if (c.y + 1 > dirty_y1_) dirty_y1_ = c.y + 1;
  }

  // C-space growth on the padded rectangle [x0, x1] x [y0, y1] whose
  // distances changed, then diagonal legality on it grown by one cell (a
  // cell's diagonals depend on its neighbours' blocked state).
  SAFEPATH_HOT_LOOP void grow_and_legalise(std::int32_t x0, std::int32_t y0, std::int32_t x1, std::int32_t y1) {
    // d < r  <=>  d^2 < ceil(r^2) for integer d^2.
    const double radius = params_.robot_radius_cells;
    const std::uint64_t grown_below = static_cast<std::uint64_t>(std::ceil(radius * radius));
    // Locals, not members, bound the loops: byte stores may alias members.
    constexpr std::size_t kStride = static_cast<std::size_t>(Shape::kStride);
    const std::size_t first_column = static_cast<std::size_t>(x0);
    const std::size_t last_column = static_cast<std::size_t>(x1);
    // 32-bit bound for the fast layout's masked loop (a square beyond 16
    // bits grows every cell the 16-bit distances can hold).
    const std::uint32_t grown_below_32 =
        grown_below > 0x10000u ? std::uint32_t{0x10000u} : static_cast<std::uint32_t>(grown_below);
    for (std::size_t y = static_cast<std::size_t>(y0); y <= static_cast<std::size_t>(y1); ++y) {
      std::uint8_t* __restrict flags = flags_ + y * kStride;
      const DistSq* __restrict dist_sq = dist_sq_ + y * kStride;
      if constexpr (Memory == PlannerMemory::fast) {
        // Without a branch: a random map's obstacles mispredict, and the
        // masked form vectorises.
        constexpr std::uint8_t kKept = cell_flag::kObstacle | cell_flag::kProven;
        for (std::size_t x = first_column; x <= last_column; ++x) {
          const std::uint8_t kept = static_cast<std::uint8_t>(flags[x] & kKept);
          const std::uint8_t grows = static_cast<std::uint8_t>(static_cast<std::uint8_t>(kept == 0) &
                                                               static_cast<std::uint8_t>(dist_sq[x] < grown_below_32));
          flags[x] = static_cast<std::uint8_t>(kept | (grows * cell_flag::kGrown));
        }
      } else {
        for (std::size_t x = first_column; x <= last_column; ++x) {
          const std::uint8_t obstacle = static_cast<std::uint8_t>(flags[x] & cell_flag::kObstacle);
          const std::uint8_t proven = static_cast<std::uint8_t>(flags[x] & cell_flag::kProven);
          const std::uint8_t grown = (!obstacle && !proven && dist_sq[x] < grown_below) ? cell_flag::kGrown : 0;
          flags[x] = static_cast<std::uint8_t>(obstacle | proven | grown);
        }
      }
    }
    // Diagonal legality: the diagonal cell and both cells beside the move
    // are free (no corner cutting). Rows are copied as 0/1 "free" bytes, each
    // once into a rolling window of three, so the loop reads and writes
    // different arrays (and vectorises). Only map cells (not the wall ring)
    // get diagonal bits.
    const std::size_t dx0 = static_cast<std::size_t>(x0 > 1 ? x0 - 1 : 1);
    const std::size_t dx1 = static_cast<std::size_t>(x1 + 1 < width_ ? x1 + 1 : width_);
    const std::size_t dy0 = static_cast<std::size_t>(y0 > 1 ? y0 - 1 : 1);
    const std::size_t dy1 = static_cast<std::size_t>(y1 + 1 < height_ ? y1 + 1 : height_);
    const auto copy_free_row = [this, dx0, dx1](std::size_t y) {
      const std::uint8_t* __restrict source = flags_ + y * kStride;
      std::uint8_t* __restrict target = free_rows_[y % 3];
      for (std::size_t x = dx0 - 1; x <= dx1 + 1; ++x) target[x] = (source[x] & cell_flag::kBlocked) ? 0 : 1;
    };
    copy_free_row(dy0 - 1);
    copy_free_row(dy0);
    constexpr std::uint8_t kKeep = static_cast<std::uint8_t>((1u << cell_flag::kDiagonalShift) - 1u);
    for (std::size_t y = dy0; y <= dy1; ++y) {
      copy_free_row(y + 1);
      const std::uint8_t* __restrict n = free_rows_[(y - 1) % 3];
      const std::uint8_t* __restrict c = free_rows_[y % 3];
      const std::uint8_t* __restrict s = free_rows_[(y + 1) % 3];
      std::uint8_t* __restrict row = flags_ + y * kStride;
      for (std::size_t x = dx0; x <= dx1; ++x) {
        const unsigned here = c[x];
        const unsigned e = c[x + 1];
        const unsigned w = c[x - 1];
        const unsigned bits = (here & s[x] & e & s[x + 1]) | ((here & n[x] & e & n[x + 1]) << 1) |
                              ((here & s[x] & w & s[x - 1]) << 2) | ((here & n[x] & w & n[x - 1]) << 3);
        row[x] = static_cast<std::uint8_t>((row[x] & kKeep) | (bits << cell_flag::kDiagonalShift));
      }
    }
  }

  // The map and its wall ring within the padded grid.
  std::int32_t active_columns() const { return width_ + 2; }
  std::int32_t active_rows() const { return height_ + 2; }

  static std::size_t offset(std::size_t i, int direction) {
    return static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i) + Shape::kOffset[direction]);
  }

  bool legal(std::size_t i, int direction) const {
    if (direction >= kOrthogonalCount) return (flags_[i] & cell_flag::diagonal_bit(direction)) != 0;
    return !(flags_[i] & cell_flag::kBlocked) && !(flags_[offset(i, direction)] & cell_flag::kBlocked);
  }

  Index best_neighbour(Index current) const {
    const ExtFloat here = field_.potential(current);
    if (here.is_zero()) return Shape::kNoIndex;
    Index best = Shape::kNoIndex;
    ExtFloat best_value = here;
    for (int k = 0; k < kNeighbourCount; ++k) {
      if (!legal(current, k)) continue;
      const std::size_t j = offset(current, k);
      const ExtFloat value = field_.contribution(j, k);
      if (ext_less(best_value, value)) {
        best_value = value;
        best = static_cast<Index>(j);
      }
    }
    return best;
  }

  std::uint8_t flags_[Shape::kPaddedCells] = {};
  std::uint8_t free_rows_[3][Shape::kStride] = {};  // scratch rows for update_map
  DistSq dist_sq_[Shape::kPaddedCells] = {};
  std::uint32_t keepout_below_sq_ = 0;  // see keepout_below_sq()
  DistanceTransform<W, H, DistSq, Memory == PlannerMemory::fast> edt_;
  // Compact planners are for microcontrollers: no interleaved classes.
  ConstrainedDistance<W, H, Memory == PlannerMemory::fast> cdt_;
  typename Storage::Field field_;
  Path path_;
  HnnParams params_{};
  SweepReport last_report_{};
  int width_ = W;
  int height_ = H;
  Index goal_index_ = Shape::kNoIndex;
  std::uint32_t field_sweeps_ = 0;
  std::size_t last_map_update_cells_ = 0;
  bool params_valid_ = false;
  bool exact_distances_ = false;  // the fast layout's distances unsaturated (keep_exact_distances)
  bool map_dirty_ = true;
  bool whole_map_dirty_ = true;
  std::int32_t dirty_x0_ = kNoDirtyLow, dirty_y0_ = kNoDirtyLow;
  std::int32_t dirty_x1_ = kNoDirtyHigh, dirty_y1_ = kNoDirtyHigh;
  bool order_stale_ = true;
  std::uint32_t order_bound_ = SweepBudget::kWholeMap;  // classes_beyond_start of the current order
  bool field_stale_ = true;
  bool field_cleared_ = false;  // with field_stale_: clear() rather than reset()
  bool ascent_failed_ = false;
};

}  // namespace safepath

// The paper's Section VI.2 simulation: a robot that starts knowing nothing
// senses, re-plans and moves one cell per decision, leg after leg, on a true
// world it never sees whole. The same loop drives the HNN planner and the
// D* Lite baseline so that both get the same worlds and the same sensing.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "port_posix/baselines/astar.h"
#include "port_posix/baselines/dstar_lite.h"
#include "port_posix/explore/grid_explorer.h"
#include "port_posix/explore/grid_sensor.h"
#include "port_posix/maps/grid_map.h"

namespace safepath::posix {

struct ExploreSettings {
  double radius_cells = 10.0;  // the paper's perception radius
  SenseMode sense = SenseMode::line_of_sight;
  int legs = 1;              // --round-trip N: S->G, G->S, ... N legs in all
  std::size_t step_cap = 0;  // decisions per leg; 0: 4 * cells
};

struct LegReport {
  Cell from{};
  Cell to{};
  bool reached = false;
  std::size_t decisions = 0;
  double length = 0.0;                                             // octile cells travelled
  double min_clearance = std::numeric_limits<double>::infinity();  // true-world cells
  std::vector<double> replan_us;
  double replan_us_median() const;
  double replan_us_max() const;
};

struct ExploreReport {
  std::string status = "reached";  // reached, unreachable, step_limit, start_blocked, goal_blocked, bad_params
  std::vector<LegReport> legs;
  std::vector<Cell> trajectory;   // every cell visited, the start first
  std::size_t collisions = 0;     // moves commanded into a true obstacle (refused)
  std::size_t illegal_moves = 0;  // moves that are not one legal 8-connected step
};

// What a frame callback sees after each decision.
struct DecisionView {
  std::size_t leg = 0;
  std::size_t decision = 0;
  Cell position{};
  Cell goal{};
};

// An agent: reset(width, height), begin_leg(from, to), observe(observations),
// decide(position, goal) -> Decision, obstacle(cell) -> bool (its own map).
template <int W, int H>
class HnnAgent {
 public:
  HnnAgent(const HnnParams& params, const SweepBudget& budget) : explorer_(std::make_unique<GridExplorer<W, H>>()) {
    check_ = explorer_->set_params(params);
    explorer_->set_budget(budget);
  }
  ParamCheck params_check() const { return check_; }
  void reset(int width, int height) { explorer_->reset(width, height); }
  void begin_leg(Cell, Cell) {}
  void observe(const std::vector<CellObservation>& o) { explorer_->observe(o.data(), o.size()); }
  Decision decide(Cell position, Cell goal) { return explorer_->decide(position, goal); }
  bool obstacle(Cell c) const { return explorer_->planner().obstacle(c); }
  const GridExplorer<W, H>& explorer() const { return *explorer_; }

 private:
  std::unique_ptr<GridExplorer<W, H>> explorer_;
  ParamCheck check_ = ParamCheck::ok;
};

class DStarAgent {
 public:
  void reset(int width, int height) {
    width_ = width;
    height_ = height;
    known_.assign(static_cast<std::size_t>(width) * height, 0);
  }
  // A new goal: D* Lite restarts its search, keeping what the robot learned.
  void begin_leg(Cell from, Cell to) {
    dstar_.reset(width_, height_, from, to);
    for (int i = 0; i < width_ * height_; ++i) {
      if (known_[static_cast<std::size_t>(i)]) dstar_.set_obstacle(Cell{i % width_, i / width_}, true);
    }
  }
  void observe(const std::vector<CellObservation>& observations) {
    for (const auto& o : observations) {
      known_[static_cast<std::size_t>(o.cell.y) * width_ + o.cell.x] = o.obstacle ? 1 : 0;
      dstar_.set_obstacle(o.cell, o.obstacle);
    }
  }
  Decision decide(Cell position, Cell goal) {
    Decision d;
    if (known_[static_cast<std::size_t>(position.y) * width_ + position.x]) return d;  // start blocked
    if (known_[static_cast<std::size_t>(goal.y) * width_ + goal.x]) {
      d.status = PlanStatus::goal_blocked;
      return d;
    }
    dstar_.move_start(position);
    if (!dstar_.replan()) return d;
    d.status = PlanStatus::ok;
    d.next = dstar_.next_step();
    return d;
  }
  bool obstacle(Cell c) const { return known_[static_cast<std::size_t>(c.y) * width_ + c.x] != 0; }

 private:
  DStarLite dstar_;
  std::vector<std::uint8_t> known_;
  int width_ = 0;
  int height_ = 0;
};

std::string explore_status_name(PlanStatus status);
int move_direction(Cell from, Cell to);  // -1 when `to` is not an 8-neighbour

template <typename Agent, typename OnDecision>
ExploreReport explore(const GridMap& world, const std::vector<double>& true_clearance, Cell start, Cell goal,
                      Agent& agent, const ExploreSettings& settings, OnDecision&& on_decision) {
  using Clock = std::chrono::steady_clock;
  ExploreReport report;
  GridSensor sensor(world, settings.radius_cells, settings.sense);
  const std::size_t cap =
      settings.step_cap ? settings.step_cap : 4 * static_cast<std::size_t>(world.width) * world.height;
  agent.reset(world.width, world.height);
  Cell position = start;
  report.trajectory.push_back(position);
  const auto clearance_at = [&](Cell c) { return true_clearance[static_cast<std::size_t>(c.y) * world.width + c.x]; };
  for (int leg_index = 0; leg_index < settings.legs; ++leg_index) {
    LegReport leg;
    leg.from = position;
    leg.to = leg_index % 2 == 0 ? goal : start;
    leg.min_clearance = clearance_at(position);
    agent.begin_leg(leg.from, leg.to);
    while (position != leg.to && leg.decisions < cap) {
      agent.observe(sensor.sense(position));
      const auto t0 = Clock::now();
      const Decision d = agent.decide(position, leg.to);
      leg.replan_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      ++leg.decisions;
      if (d.status != PlanStatus::ok) {
        report.status = explore_status_name(d.status);
        break;
      }
      const int direction = move_direction(position, d.next);
      if (direction < 0 || !map_move_legal(world, position, direction)) {
        if (direction >= 0 && world.is_blocked(d.next.x, d.next.y))
          ++report.collisions;
        else
          ++report.illegal_moves;
      } else {
        leg.length += direction < kOrthogonalCount ? 1.0 : 1.4142135623730951;
        position = d.next;
        report.trajectory.push_back(position);
        leg.min_clearance = std::min(leg.min_clearance, clearance_at(position));
      }
      on_decision(DecisionView{static_cast<std::size_t>(leg_index), leg.decisions, position, leg.to});
    }
    leg.reached = position == leg.to;
    if (!leg.reached && report.status == "reached") report.status = "step_limit";
    report.legs.push_back(std::move(leg));
    if (!report.legs.back().reached) break;
  }
  return report;
}

}  // namespace safepath::posix

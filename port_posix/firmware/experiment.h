// The paper's Section VI.3 experiment on a simulated Pioneer 2: the firmware
// drives from S to G through a world it does not know, then back to S with
// the map it learned; firmware and simulator talk P2OS through a real
// pseudo-terminal. Lockstep (as fast as the CPU allows, identical behaviour)
// or real time at the true 0.1 s period.
#pragma once

#include <string>
#include <vector>

#include "core/nav/navigator.h"
#include "core/plan/grid.h"
#include "port_posix/maps/grid_map.h"
#include "port_posix/output/svg_scene.h"
#include "port_posix/serial/faulty_link.h"

namespace safepath::posix {

struct ExperimentOptions {
  double resolution_m = 0.1;
  bool realtime = false;
  int legs = 2;                     // S->G, then G->S
  double leg_time_limit_s = 900.0;  // simulated seconds per leg
  NavigatorConfig navigator{};
  std::string csv_path;        // per-tick telemetry, empty: none
  std::uint32_t sim_seed = 1;  // the simulator's sonar noise
  bool sonar_faults = false;   // the simulator's harsh sonar (SonarFaults::harsh)
  int stuck_disc = -1;         // a sonar disc that always reads stuck_range_mm (-1: none)
  double stuck_range_mm = 0.0;
  LinkFaultSpec link_faults{};  // injected between firmware and robot (none by default)
};

// What happened around one link cut (times in simulated seconds).
struct CutReport {
  LinkCut cut;
  // From the last SIP before the cut: to the client's first E_STOP, and to
  // the simulated robot standing (both wheels still). For a cut towards the
  // robot only, the client cannot notice; the robot's own 2 s watchdog
  // stops it, measured from the cut's start.
  double stop_command_latency_s = -1.0;
  double standing_latency_s = -1.0;
  std::uint32_t motion_commands = 0;  // sent after the first stop, before SIPs came back
  double link_back_s = -1.0;
};

struct ExperimentLeg {
  bool reached = false;
  double sim_time_s = 0.0;
  double distance_m = 0.0;
  std::string end_state;
};

// What the robot's HIMM map says about a cell at the end of a run: free
// (certainty 0, seen empty or never seen), uncertain (echoes below the
// obstacle threshold), obstacle.
enum class LearnedClass : std::uint8_t { free = 0, uncertain = 1, obstacle = 2 };

// One contact with the true world: where and how the robot touched it.
struct ContactReport {
  double time_s = 0.0;                        // simulated time since the start
  Point2 at{0.0, 0.0};                        // robot centre, metres, map frame (y down)
  Point2 touched{0.0, 0.0};                   // nearest obstacle point (same frame)
  double heading_deg = 0.0;                   // map frame, clockwise from +x as drawn (y down)
  double speed_mm_s = 0.0;                    // forward speed just before the contact
  double bearing_deg = 0.0;                   // touched point from the heading, positive to the robot's left
  LearnedClass learned = LearnedClass::free;  // the touched cell in the learned map at that moment
  bool was_obstacle = false;  // the learned map had held the touched cell as an obstacle (seen within 2 m)
  bool plan_crossed = false;  // the last plan crossed a true obstacle cell
};

struct ExperimentReport {
  std::string status;  // reached, no_path, fault, link_lost, time_limit, setup_error
  std::string error;
  std::vector<ExperimentLeg> legs;
  std::uint32_t collisions = 0;         // contacts in the simulator
  std::vector<ContactReport> contacts;  // the first few, in order (at most 8)
  double min_clearance_m = 0.0;         // robot edge to the nearest wall
  ContactReport closest{};              // the moment of min_clearance_m, described like a contact
  std::uint32_t overruns = 0;           // ticks that finished after their deadline (real time)
  double tick_us_median = 0.0;
  double tick_us_max = 0.0;
  double period_jitter_us_max = 0.0;  // real time: worst |tick start - deadline|
  std::size_t ticks = 0;
  std::vector<Point2> trajectory;  // true positions, metres, map frame (y down)
  std::vector<std::size_t> leg_starts;
  std::vector<std::uint8_t> learned;  // LearnedClass per cell at the end, row-major
  struct PlanSnapshot {
    double time_s = 0.0;
    std::size_t leg = 0;
    std::vector<Point2> cells;  // the plan's cells (cell units, centres)
  };
  std::vector<PlanSnapshot> plans;  // the plan at the start of each leg and every 30 s
  Point2 closest_at{0.0, 0.0};      // where the closest approach happened (metres, map frame)
  std::uint32_t bad_packets = 0;    // the client's bad checksums and counts
  std::uint32_t link_losses = 0;
  std::uint32_t odometry_faults = 0;
  LinkFaultStats link_stats{};
  std::vector<CutReport> cuts;
  std::uint32_t dead_discs = 0;                   // discs the navigator ignored as stuck, at the end
  std::uint32_t plan_through_obstacle_ticks = 0;  // ticks whose plan crossed a true obstacle cell
};

ExperimentReport run_experiment(const GridMap& world, Cell start, Cell goal, const ExperimentOptions& options);

// World, learned map and trajectories as one picture.
SvgScene experiment_scene(const GridMap& world, const ExperimentReport& report, double resolution_m, Cell start,
                          Cell goal);

}  // namespace safepath::posix

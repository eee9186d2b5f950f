#include "port_posix/firmware/experiment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

#include "port_posix/cli/planner_capacity.h"
#include "port_posix/firmware/robot_firmware.h"
#include "port_posix/p2sim/robot_sim.h"
#include "port_posix/p2sim/sim_pump.h"
#include "port_posix/serial/fd_serial.h"
#include "port_posix/serial/posix_clock.h"

namespace safepath::posix {
namespace {

constexpr std::uint64_t kSimStepUs = 10000;

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The plan this tick (empty when there was none) enters a cell the true
// world holds as an obstacle.
template <typename PlannerT>
bool plan_crosses_obstacle(const PlannerT& planner, const GridMap& world) {
  const auto& path = planner.path();
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Cell c = planner.path_cell(i);
    if (c.x < world.width && c.y < world.height && world.is_blocked(c.x, c.y)) return true;
  }
  return false;
}

// How the learned map holds a cell.
template <int W, int H>
LearnedClass learned_class(const HimmGrid<W, H>& himm, int x, int y) {
  if (himm.occupied(x, y)) return LearnedClass::obstacle;
  return himm.certainty(x, y) > 0 ? LearnedClass::uncertain : LearnedClass::free;
}

template <int W, int H>
ExperimentReport run_with(const GridMap& world, Cell start, Cell goal, const ExperimentOptions& o) {
  ExperimentReport report;
  const double res = o.resolution_m;
  // The pseudo-terminal: the simulator holds the master, the firmware opens
  // the slave as a serial device (9600 baud, raw 8N1).
  const OpenResult master = open_pty_master();
  if (master.fd < 0) {
    report.status = "setup_error";
    report.error = master.error;
    return report;
  }
  FdSerialPort robot_end(master.fd);
  const OpenResult slave = open_serial_device(master.path, 9600);
  if (slave.fd < 0) {
    report.status = "setup_error";
    report.error = slave.error;
    return report;
  }
  FdSerialPort firmware_end(slave.fd);

  SimConfig sim_config;
  sim_config.resolution_m = res;
  sim_config.seed = o.sim_seed;
  sim_config.stuck_disc = o.stuck_disc;
  if (o.sonar_faults) sim_config.sonar_faults = SonarFaults::harsh();
  sim_config.stuck_range_mm = o.stuck_range_mm;
  const double world_height_m = world.height * res;
  const TruePose start_pose = map_to_world(GridPose{(start.x + 0.5) * res, (start.y + 0.5) * res, 0.0}, world_height_m);
  RobotSim sim(world, sim_config, start_pose);
  MonotonicClock wall;
  SimulatedClock simulated;
  hal::Clock& clock = o.realtime ? static_cast<hal::Clock&>(wall) : static_cast<hal::Clock&>(simulated);
  const std::uint64_t t0 = clock.now_us();
  // The faults act in the run's own time (seconds since its start).
  struct RunClock final : hal::Clock {
    hal::Clock& base;
    std::uint64_t start;
    RunClock(hal::Clock& b, std::uint64_t s) : base(b), start(s) {}
    std::uint64_t now_us() override { return base.now_us() - start; }
    void wait_until_us(std::uint64_t deadline_us) override { base.wait_until_us(start + deadline_us); }
  } run_clock(clock, t0);
  FaultyLink faulty(firmware_end, run_clock, o.link_faults);
  const bool faults = o.link_faults.any();
  hal::SerialPort& firmware_port =
      faults ? static_cast<hal::SerialPort&>(faulty) : static_cast<hal::SerialPort&>(firmware_end);
  auto firmware = std::make_unique<RobotFirmware<W, H>>(firmware_port, o.navigator);
  if (firmware->params_check() != ParamCheck::ok) {
    report.status = "setup_error";
    report.error = to_message(firmware->params_check());
    return report;
  }
  std::vector<char> standing;  // per 10 ms step: both wheels still
  firmware->start(0, GridPose{(start.x + 0.5) * res, (start.y + 0.5) * res, 0.0});
  firmware->set_goal(goal);

  std::ofstream csv;
  if (!o.csv_path.empty()) {
    csv.open(o.csv_path);
    csv << "time_s,x_m,y_m,heading_deg,cmd_mm_s,cmd_deg_s,tick_us,sweeps,state,plan,link\n";
  }
  std::vector<double> tick_us;
  std::vector<std::uint8_t> ever_obstacle(static_cast<std::size_t>(world.width) * world.height, 0);
  report.min_clearance_m = sim.clearance_m();
  bool have_closest = false;  // report.closest is described at the first step at least
  std::uint64_t next_snapshot_us = 0;
  auto map_point = [&](const TruePose& p) {
    const GridPose m = world_to_map(p, world_height_m);
    return Point2{m.x_m, m.y_m};
  };
  report.trajectory.push_back(map_point(sim.pose()));
  report.closest_at = report.trajectory.back();
  report.leg_starts.push_back(0);
  ExperimentLeg leg;
  std::uint64_t leg_start_us = 0;
  std::uint64_t sim_us = 0;
  const std::uint64_t limit_us = static_cast<std::uint64_t>(o.leg_time_limit_s * 1e6);
  int leg_index = 0;
  while (true) {
    sim_us += kSimStepUs;
    clock.wait_until_us(t0 + sim_us);
    if (o.realtime) {
      const double late = static_cast<double>(clock.now_us()) - static_cast<double>(t0 + sim_us);
      if (sim_us % kTickPeriodUs == 0)
        report.period_jitter_us_max = std::max(report.period_jitter_us_max, std::fabs(late));
    }
    // Robot side: bytes from the pty, physics, bytes back.
    (void)feed_robot_sim(sim, robot_end, sim_us);
    const std::uint32_t contacts_before = sim.contacts();
    const double speed_before_mm_s = sim.speed_mm_s();
    sim.advance(sim_us);
    // Where the robot came closest, described like a contact (what the
    // learned map and the plan held there at that moment).
    const auto describe = [&](double speed_mm_s) {
      ContactReport c;
      c.time_s = static_cast<double>(sim_us) * 1e-6;
      c.at = map_point(sim.pose());
      const NearestObstacle nearest = sim.nearest_obstacle();
      c.touched = map_point(TruePose{nearest.x_m, nearest.y_m, 0.0});
      const double heading_map = world_to_map(sim.pose(), world_height_m).heading_rad;
      c.heading_deg = heading_map * 180.0 / kPiValue;
      c.speed_mm_s = speed_mm_s;
      const double to_touched = std::atan2(c.touched.y - c.at.y, c.touched.x - c.at.x);
      c.bearing_deg = -wrap_angle(to_touched - heading_map) * 180.0 / kPiValue;
      // The obstacle cell itself: flooring the touched point would name a
      // neighbour of a wall end touched at its far corner.
      const int tx = nearest.cell_x, ty = nearest.cell_y;
      const auto& himm = firmware->navigator().himm();
      if (tx >= 0 && ty >= 0 && tx < W && ty < H && tx < world.width && ty < world.height) {
        c.learned = learned_class(himm, tx, ty);
        c.was_obstacle = ever_obstacle[static_cast<std::size_t>(ty) * world.width + tx] != 0;
      }
      c.plan_crossed = plan_crosses_obstacle(firmware->navigator().planner(), world);
      return c;
    };
    if (sim.contacts() > contacts_before && report.contacts.size() < 8)
      report.contacts.push_back(describe(speed_before_mm_s));
    (void)drain_robot_sim(sim, robot_end);
    if (faults) faulty.pump();
    standing.push_back(std::fabs(sim.speed_mm_s()) < 1.0 && std::fabs(sim.turn_rate_deg_s()) < 0.5 ? 1 : 0);
    const Point2 here = map_point(sim.pose());
    const Point2& last = report.trajectory.back();
    const double step = std::hypot(here.x - last.x, here.y - last.y);
    if (step > 0.005) {
      leg.distance_m += step;
      report.trajectory.push_back(here);
    }
    const double clearance = sim.clearance_m();
    if (clearance < report.min_clearance_m || !have_closest) {
      have_closest = true;
      report.min_clearance_m = clearance;
      report.closest_at = here;
      report.closest = describe(sim.speed_mm_s());
    }
    if (sim_us % kTickPeriodUs != 0) continue;

    // Firmware side: one 0.1 s tick.
    const TickRecord r = firmware->tick(sim_us);
    ++report.ticks;
    {  // which cells near the robot the learned map has held as obstacles
      const auto& himm = firmware->navigator().himm();
      const int reach = static_cast<int>(std::ceil(2.0 / res));
      const int rx = static_cast<int>(here.x / res), ry = static_cast<int>(here.y / res);
      for (int y = std::max(0, ry - reach); y <= std::min({ry + reach, world.height - 1, H - 1}); ++y) {
        for (int x = std::max(0, rx - reach); x <= std::min({rx + reach, world.width - 1, W - 1}); ++x) {
          if (himm.occupied(x, y)) ever_obstacle[static_cast<std::size_t>(y) * world.width + x] = 1;
        }
      }
    }
    report.dead_discs = r.output.dead_discs;
    tick_us.push_back(r.compute_us);
    const auto& planner = firmware->navigator().planner();
    if (plan_crosses_obstacle(planner, world)) ++report.plan_through_obstacle_ticks;
    if (sim_us >= next_snapshot_us && !planner.path().empty()) {
      ExperimentReport::PlanSnapshot snapshot;
      snapshot.time_s = static_cast<double>(sim_us) * 1e-6;
      snapshot.leg = static_cast<std::size_t>(leg_index);
      for (std::size_t i = 0; i < planner.path().size(); ++i) {
        const Cell c = planner.path_cell(i);
        snapshot.cells.push_back(Point2{c.x + 0.5, c.y + 0.5});
      }
      report.plans.push_back(std::move(snapshot));
      next_snapshot_us = sim_us + 30000000;
    }
    if (o.realtime && clock.now_us() > t0 + sim_us + kTickPeriodUs) ++report.overruns;
    if (csv) {
      char line[256];
      std::snprintf(line, sizeof line, "%.1f,%.3f,%.3f,%.1f,%d,%d,%.0f,%u,%s,%s,%s\n",
                    static_cast<double>(sim_us) * 1e-6, r.pose.x_m, r.pose.y_m, r.pose.heading_rad * 180.0 / kPiValue,
                    r.output.translation_mm_s, r.output.rotation_deg_s, r.compute_us, r.output.sweeps,
                    to_string(r.output.state), to_string(r.output.plan_status), hal::p2os::to_string(r.link));
      csv << line;
    }
    const NavigatorState s = r.output.state;
    const bool ended = s == NavigatorState::arrived || s == NavigatorState::no_path || s == NavigatorState::fault;
    const bool timed_out = sim_us - leg_start_us > limit_us;
    if (!ended && !timed_out) continue;
    leg.sim_time_s = static_cast<double>(sim_us - leg_start_us) * 1e-6;
    leg.reached = s == NavigatorState::arrived;
    leg.end_state = timed_out && !ended ? "time_limit" : to_string(s);
    report.legs.push_back(leg);
    if (!leg.reached) {
      report.status = leg.end_state;
      break;
    }
    if (++leg_index >= o.legs) {
      report.status = "reached";
      break;
    }
    leg = ExperimentLeg{};
    leg_start_us = sim_us;
    report.leg_starts.push_back(report.trajectory.size() - 1);
    firmware->set_goal(leg_index % 2 == 1 ? start : goal);
    next_snapshot_us = sim_us;  // the first plan of the new leg
  }
  firmware->shutdown(sim_us);
  report.collisions = sim.contacts();
  report.bad_packets = firmware->client().bad_packets();
  report.link_losses = firmware->client().link_losses();
  report.odometry_faults = firmware->client().odometry_faults();
  report.link_stats = faulty.stats();
  const auto standing_from = [&](double t_s) {
    for (std::size_t k = static_cast<std::size_t>(std::max(0.0, t_s) * 100.0); k < standing.size(); ++k)
      if (standing[k]) return static_cast<double>(k + 1) * 0.01 - t_s;
    return -1.0;
  };
  for (const CutOutcome& c : faulty.cut_outcomes()) {
    CutReport cr;
    cr.cut = c.cut;
    cr.link_back_s = c.link_back_s;
    cr.motion_commands = c.motion_commands;
    if (c.cut.direction == CutDirection::to_robot) {
      cr.standing_latency_s = standing_from(c.cut.start_s);
    } else if (c.last_sip_s >= 0) {
      cr.stop_command_latency_s = c.first_stop_s >= 0 ? c.first_stop_s - c.last_sip_s : -1.0;
      cr.standing_latency_s = standing_from(c.last_sip_s);
    }
    report.cuts.push_back(cr);
  }
  report.tick_us_median = median_of(tick_us);
  report.tick_us_max = tick_us.empty() ? 0.0 : *std::max_element(tick_us.begin(), tick_us.end());
  report.learned.assign(static_cast<std::size_t>(world.width) * world.height, 0);
  const auto& himm = firmware->navigator().himm();
  for (int y = 0; y < world.height && y < H; ++y) {
    for (int x = 0; x < world.width && x < W; ++x) {
      report.learned[static_cast<std::size_t>(y) * world.width + x] =
          static_cast<std::uint8_t>(learned_class(himm, x, y));
    }
  }
  return report;
}

}  // namespace

ExperimentReport run_experiment(const GridMap& world, Cell start, Cell goal, const ExperimentOptions& options) {
  if (world.width <= 512 && world.height <= 512) {
    return with_capacity_for<512>(world.width, world.height, [&](auto capacity) {
      constexpr int kCells = decltype(capacity)::value;
      return run_with<kCells, kCells>(world, start, goal, options);
    });
  }
  ExperimentReport r;
  r.status = "setup_error";
  r.error = "worlds larger than 512x512 cells are not supported by the firmware build";
  return r;
}

SvgScene experiment_scene(const GridMap& world, const ExperimentReport& report, double resolution_m, Cell start,
                          Cell goal) {
  static const char* kColours[] = {"#e8202a", "#1f6fd6", "#2aa84a", "#d67b1f"};
  SvgScene scene;
  scene.width_cells = world.width;
  scene.height_cells = world.height;
  scene.title =
      "safepath demo: learned map (black obstacle, purple phantom = obstacle where the world is free, "
      "light grey echoes below the obstacle threshold, grey true walls the map does not hold), "
      "plans (thin), trajectories";
  scene.raster_rgb.resize(static_cast<std::size_t>(world.width) * world.height * 3);
  for (std::size_t i = 0; i < static_cast<std::size_t>(world.width) * world.height; ++i) {
    const LearnedClass learned =
        report.learned.empty() ? LearnedClass::free : static_cast<LearnedClass>(report.learned[i]);
    const bool real = world.blocked[i] != 0;
    std::uint8_t* rgb = &scene.raster_rgb[i * 3];
    const auto paint = [rgb](std::uint8_t r, std::uint8_t g, std::uint8_t b) {
      rgb[0] = r;
      rgb[1] = g;
      rgb[2] = b;
    };
    switch (learned) {
      case LearnedClass::obstacle:
        real ? paint(25, 25, 25) : paint(130, 60, 170);
        break;
      case LearnedClass::uncertain:
        real ? paint(150, 150, 150) : paint(215, 215, 215);
        break;
      case LearnedClass::free:
        real ? paint(150, 150, 150) : paint(255, 255, 255);
        break;
    }
  }
  static const char* kPlanColours[] = {"#f08080", "#80a8f0", "#80d090", "#f0b060"};
  for (const auto& plan : report.plans) {
    SvgScene::Polyline line;
    line.colour = kPlanColours[plan.leg % 4];
    char label[48];
    std::snprintf(label, sizeof label, "plan at %.0f s", plan.time_s);
    line.label = label;
    line.width_cells = 0.25;
    line.points = plan.cells;
    scene.polylines.push_back(line);
  }
  for (std::size_t leg = 0; leg < report.leg_starts.size(); ++leg) {
    SvgScene::Polyline line;
    line.colour = kColours[leg % 4];
    line.label = leg == 0 ? "S to G" : (leg == 1 ? "G back to S" : "leg " + std::to_string(leg + 1));
    line.width_cells = 0.5;
    const std::size_t end =
        leg + 1 < report.leg_starts.size() ? report.leg_starts[leg + 1] + 1 : report.trajectory.size();
    for (std::size_t i = report.leg_starts[leg]; i < end; ++i) {
      line.points.push_back({report.trajectory[i].x / resolution_m, report.trajectory[i].y / resolution_m});
    }
    scene.polylines.push_back(line);
  }
  char closest[48];
  std::snprintf(closest, sizeof closest, "closest %.3f m", report.min_clearance_m);
  scene.markers.push_back(
      {{report.closest_at.x / resolution_m, report.closest_at.y / resolution_m}, "#c000c0", closest});
  scene.markers.push_back({{start.x + 0.5, start.y + 0.5}, "#30d030", "S"});
  scene.markers.push_back({{goal.x + 0.5, goal.y + 0.5}, "#ff8c00", "G"});
  return scene;
}

}  // namespace safepath::posix

// The whole robot in closed loop: firmware (P2OS client, HIMM, HNN planner,
// follower) driving the simulated Pioneer through a real pty, in lockstep,
// on several worlds: out to the goal and back, without touching anything.
#include <cmath>

#include "port_posix/firmware/experiment.h"
#include "port_posix/maps/grid_map.h"
#include "port_posix/maps/map_generators.h"
#include "tests/support/catch.h"

using namespace safepath;
using namespace safepath::posix;

namespace {

GridMap bordered(GridMap m) {
  wall_in(m);
  return m;
}

GridMap text_world(const char* rows[], int height) {
  GridMap m;
  m.height = height;
  m.width = static_cast<int>(std::string(rows[0]).size());
  for (int y = 0; y < height; ++y)
    for (char c : std::string(rows[y])) m.blocked.push_back(c == '@' ? 1 : 0);
  return m;
}

void check_round_trip(const GridMap& world, Cell start, Cell goal) {
  ExperimentOptions options;
  const ExperimentReport r = run_experiment(world, start, goal, options);
  INFO("status " << r.status << " " << r.error);
  REQUIRE(r.status == "reached");
  REQUIRE(r.legs.size() == 2);
  CHECK(r.legs[0].reached);
  CHECK(r.legs[1].reached);
  CHECK(r.collisions == 0);
  CHECK(r.min_clearance_m > 0.0);
  CHECK(r.overruns == 0);
}

}  // namespace

TEST_CASE("Closed loop: the bundled office, S to G and back, zero contacts", "[posix][closed_loop]") {
  const auto office = load_map_file(SAFEPATH_WORLDS_DIR "/office.map", MapLoadOptions{});
  REQUIRE(office.ok);
  check_round_trip(office.map, {5, 5}, {88, 78});
}

TEST_CASE("Closed loop: rooms with doors", "[posix][closed_loop]") {
  check_round_trip(bordered(rooms_map(60, 60, 28, 10, 3)), {5, 5}, {54, 54});
}

TEST_CASE("Closed loop: a corridor with bends", "[posix][closed_loop]") {
  const char* rows[] = {
      "@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@", "@..........@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@",
      "@..........@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@", "@..........@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@",
      "@..........@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@", "@..........@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@",
      "@..........@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@", "@..........@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@",
      "@..........@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@", "@..........@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@",
      "@.......................................@@@@@@@@@@", "@.......................................@@@@@@@@@@",
      "@.......................................@@@@@@@@@@", "@.......................................@@@@@@@@@@",
      "@.......................................@@@@@@@@@@", "@.......................................@@@@@@@@@@",
      "@.......................................@@@@@@@@@@", "@.......................................@@@@@@@@@@",
      "@.......................................@@@@@@@@@@", "@.......................................@@@@@@@@@@",
      "@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@..........@@@@@@@@@@", "@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@..........@@@@@@@@@@",
      "@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@..........@@@@@@@@@@", "@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@..........@@@@@@@@@@",
      "@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@..........@@@@@@@@@@", "@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@..........@@@@@@@@@@",
      "@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@..........@@@@@@@@@@", "@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@..........@@@@@@@@@@",
      "@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@..........@@@@@@@@@@", "@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@",
  };
  check_round_trip(text_world(rows, 30), {5, 3}, {35, 26});
}

TEST_CASE("Closed loop: clutter", "[posix][closed_loop]") {
  GridMap m = bordered(random_blocks_map(60, 60, 0.0, 1));
  for (const auto& [x0, y0] :
       std::vector<std::pair<int, int>>{{14, 8}, {32, 14}, {10, 30}, {30, 34}, {44, 26}, {20, 46}, {44, 46}}) {
    for (int y = y0; y < y0 + 5; ++y)
      for (int x = x0; x < x0 + 5; ++x) m.blocked[static_cast<std::size_t>(y) * 60 + x] = 1;
  }
  check_round_trip(m, {4, 4}, {55, 55});
}

TEST_CASE("Closed loop: a dead end between start and goal", "[posix][closed_loop]") {
  // A cup open towards the start: the straight line to G runs into it.
  GridMap m = bordered(random_blocks_map(60, 60, 0.0, 1));
  for (int x = 18; x <= 42; ++x) m.blocked[static_cast<std::size_t>(40) * 60 + x] = 1;  // bottom
  for (int y = 18; y <= 40; ++y) {
    m.blocked[static_cast<std::size_t>(y) * 60 + 18] = 1;
    m.blocked[static_cast<std::size_t>(y) * 60 + 42] = 1;
  }
  check_round_trip(m, {30, 8}, {30, 54});
}

// A goal inside a closed box can never be reached: the robot must end in a
// clear state (no_path, after forgetting the whole map), not stand forever
// held by its guard or drive into the box looking for a way in.
TEST_CASE("Closed loop: a goal inside a closed box ends in no_path without contact", "[posix][closed_loop]") {
  GridMap m = bordered(random_blocks_map(100, 100, 0.0, 1));
  for (int k = 65; k <= 90; ++k) {
    m.blocked[static_cast<std::size_t>(65) * 100 + k] = 1;
    m.blocked[static_cast<std::size_t>(90) * 100 + k] = 1;
    m.blocked[static_cast<std::size_t>(k) * 100 + 65] = 1;
    m.blocked[static_cast<std::size_t>(k) * 100 + 90] = 1;
  }
  ExperimentOptions options;
  options.legs = 1;
  const ExperimentReport r = run_experiment(m, {10, 10}, {78, 78}, options);
  INFO("status " << r.status << " after " << r.ticks << " ticks");
  CHECK(r.status == "no_path");
  CHECK(r.collisions == 0);
}

TEST_CASE("Real time: the loop holds its 0.1 s period", "[posix][closed_loop][realtime]") {
  GridMap m = bordered(random_blocks_map(40, 30, 0.0, 1));
  ExperimentOptions options;
  options.realtime = true;
  options.legs = 1;
  const ExperimentReport r = run_experiment(m, {5, 15}, {20, 15}, options);  // about 1.5 m: a few seconds
  REQUIRE(r.status == "reached");
  INFO("worst period jitter " << r.period_jitter_us_max << " us over " << r.ticks << " ticks");
  CHECK(r.ticks >= 20);
  CHECK(r.overruns == 0);
  CHECK(r.period_jitter_us_max < 20000.0);  // a shared 2-core machine: deadlines met within 20 ms
}

TEST_CASE(
    "Link fault matrix on the office run: goal reached or a clear stop, no contact, the robot stopped at every cut",
    "[posix][closed_loop][link]") {
  const MapLoadResult office = load_map_file(SAFEPATH_WORLDS_DIR "/office.map", MapLoadOptions{});
  REQUIRE(office.ok);
  const char* specs[] = {
      "corrupt=0.001",       "corrupt=0.01",
      "corrupt=0.05,seed=2", "cut-rx=20+2",
      "cut-rx=20+10",        "cut=20+2",
      "cut=20+10",           "corrupt=0.01,drop=0.002,dup=0.002,burst=0.0005,jitter-ms=30,cut-rx=15+2,seed=5"};
  for (const char* spec : specs) {
    INFO(spec);
    ExperimentOptions options;
    options.legs = 1;
    // The way there explores an unknown office; with its walls kept in the
    // map (no erosion by grazing beams) it may take a detour: the harshest
    // spec took 70-430 s over seeds 1-10. The limit bounds a stuck run.
    options.leg_time_limit_s = 600.0;
    REQUIRE(parse_link_faults(spec, options.link_faults).empty());
    const ExperimentReport r = run_experiment(office.map, {5, 5}, {88, 78}, options);
    INFO("status " << r.status << ", bad packets " << r.bad_packets << ", link losses " << r.link_losses);
    CHECK(r.collisions == 0);
    // Reached, or stopped and saying why (the link, the time limit): never a fault.
    CHECK((r.status == "reached" || r.status == "time_limit"));
    if (options.link_faults.corrupt_rate > 0) CHECK(r.bad_packets > 0);
    if (options.link_faults.corrupt_rate <= 0.01) CHECK(r.status == "reached");
    REQUIRE(r.cuts.size() == options.link_faults.cuts.size());
    for (const CutReport& c : r.cuts) {
      INFO("cut " << to_string(c.cut.direction) << " at " << c.cut.start_s << " s: stop " << c.stop_command_latency_s
                  << " s, standing " << c.standing_latency_s << " s");
      CHECK(c.stop_command_latency_s >= 0.0);
      CHECK(c.stop_command_latency_s <= 0.5);
      CHECK(c.motion_commands == 0);
      CHECK(c.standing_latency_s >= 0.0);
      // One way, the stop arrives and E_STOP halts at once; both ways, only
      // the robot's own 2 s watchdog can stop it, with its deceleration ramp
      // (250 mm/s at 300 mm/s^2: 0.83 s).
      CHECK(c.standing_latency_s <= (c.cut.direction == CutDirection::from_robot ? 1.0 : 3.0));
    }
  }
}

// Disc 3 (10 degrees left of forward) dead: the sector only it covered is
// blind to the other discs, and on this route the robot passes a door
// jamb there (1.7, 4.4). Without the heading sweep (NavigatorConfig::
// dead_front_scan_deg_s) seeds 3, 6 and 7 of 8 stuck at 0 mm met it, at
// 100 to 230 mm/s; so three seeds and both faults.
TEST_CASE("A front sonar stuck at 0 mm is marked dead and the robot still reaches its goal", "[posix][closed_loop]") {
  const MapLoadResult office = load_map_file(SAFEPATH_WORLDS_DIR "/office.map", MapLoadOptions{});
  REQUIRE(office.ok);
  for (const double stuck_mm : {0.0, 640.0}) {
    for (const std::uint32_t seed : {1u, 2u, 3u}) {
      INFO("disc 3 stuck at " << stuck_mm << " mm, seed " << seed);
      ExperimentOptions options;
      options.legs = 1;
      options.leg_time_limit_s = 600.0;
      options.stuck_disc = 3;
      options.stuck_range_mm = stuck_mm;
      options.sim_seed = seed;
      const ExperimentReport r = run_experiment(office.map, {5, 5}, {88, 78}, options);
      CHECK(r.status == "reached");
      CHECK(r.collisions == 0);
      CHECK(r.min_clearance_m > 0.0);
      CHECK(r.dead_discs == (1u << 3));
    }
  }
}

TEST_CASE("Closed loop: the surface margin is a keep-out zone, so a passage it would close stays open",
          "[posix][closed_loop][margin]") {
  // The office from its right edge to the left rooms, with the harsh sonar:
  // phantoms beside the walls close the 0.9 m passage by the pillar when
  // the surface rule's cells are blocked (C-space of radius sqrt(13.5)
  // cells: a 117 mm margin to cell centres blocks the same cells), and
  // that run does not get there (of seeds 1 to 10, 4, 5, 8 and 10 fail so,
  // with the trail credit of 2026-12-19; 4 and 10 end in no_path). As a
  // keep-out zone over the centre rule's C-space the passage stays open:
  // every one of the ten gets there.
  const MapLoadResult office = load_map_file(SAFEPATH_WORLDS_DIR "/office.map", MapLoadOptions{});
  REQUIRE(office.ok);
  for (const std::uint32_t seed : {4u, 10u}) {
    ExperimentOptions options;
    options.sonar_faults = true;
    options.sim_seed = seed;
    REQUIRE(options.navigator.margin_to_surface);  // the default
    const ExperimentReport zone = run_experiment(office.map, {94, 11}, {8, 37}, options);
    INFO("seed " << seed << ", keep-out zone: " << zone.status);
    CHECK(zone.status == "reached");
    CHECK(zone.collisions == 0);
    options.navigator.margin_to_surface = false;
    options.navigator.clearance_margin_mm = std::sqrt(13.5) * 100.0 - 250.0 + 0.1;
    const ExperimentReport blocked = run_experiment(office.map, {94, 11}, {8, 37}, options);
    INFO("the surface rule's cells blocked: " << blocked.status);
    CHECK(blocked.status != "reached");
    CHECK(blocked.collisions == 0);
  }
}

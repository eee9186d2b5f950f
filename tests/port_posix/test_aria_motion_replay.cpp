// The second set of stock ARIA command streams (HEAD, DHEAD, MOVE, VEL2 and
// reconnects), replayed into the simulator at their own times: the robot
// must react as a Pioneer does (turn to the heading, drive the distance)
// and every connection must get its first SIP within 0.5 s of its OPEN.
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "hal/p2os/commands.h"
#include "port_posix/maps/map_generators.h"
#include "port_posix/p2sim/robot_sim.h"
#include "tests/support/catch.h"

using namespace safepath;
using namespace safepath::posix;
using hal::p2os::PacketParser;
using hal::p2os::PacketWriter;

namespace {

struct Event {
  double t_s = 0;
  bool connect = false;           // "client connects": a new TCP session
  std::vector<std::uint8_t> raw;  // command + arguments, empty for markers
};

std::vector<Event> read_events(const std::string& name) {
  std::ifstream in(std::string(SAFEPATH_TEST_DATA_DIR) + "/aria-client-transcripts/" + name);
  REQUIRE(in);
  std::vector<Event> events;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("[", 0) != 0) continue;
    Event e;
    e.t_s = std::stod(line.substr(1));
    const auto raw_at = line.find("raw=");
    if (line.find("client connects") != std::string::npos) {
      e.connect = true;
    } else if (raw_at != std::string::npos) {
      const std::string hex = line.substr(raw_at + 4, line.find(' ', raw_at) - raw_at - 4);
      for (std::size_t i = 0; i + 1 < hex.size(); i += 2)
        e.raw.push_back(static_cast<std::uint8_t>(std::stoi(hex.substr(i, 2), nullptr, 16)));
    } else {
      continue;
    }
    events.push_back(e);
  }
  return events;
}

std::int32_t argument_of(const Event& e) {
  if (e.raw.size() < 4) return 0;
  const std::int32_t magnitude = e.raw[2] | (e.raw[3] << 8);
  return e.raw[1] == 0x1B ? -magnitude : magnitude;
}

// Replays one transcript; calls check(index, sim) before each command is
// delivered. Returns, per connection, the delay from OPEN to the first SIP.
template <typename Check>
std::vector<double> replay(const std::string& name, Check check) {
  const GridMap world = rooms_map(400, 400, 398, 1, 1);  // a 40 m hall: no wall in reach
  SimConfig config;
  RobotSim sim(world, config, {20.0, 20.0, 0.0});
  const auto events = read_events(name);
  REQUIRE(events.size() > 10);
  std::vector<double> first_sip_delays;
  std::uint64_t open_at_us = 0;
  bool waiting_for_sip = false;
  PacketParser parser;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const Event& e = events[i];
    const std::uint64_t now = static_cast<std::uint64_t>(e.t_s * 1e6);
    // Advance in 10 ms steps so the first SIP's time is seen exactly.
    for (std::uint64_t t = sim.sim_time_us() + 10000; t <= now; t += 10000) {
      sim.advance(t);
      for (std::uint8_t b : sim.outgoing()) {
        if (parser.feed(b, t) != PacketParser::Result::packet) continue;
        const auto type = parser.packet().type;
        if (waiting_for_sip && (type == 0x32 || type == 0x33)) {
          first_sip_delays.push_back(static_cast<double>(t - open_at_us) * 1e-6);
          waiting_for_sip = false;
        }
      }
      sim.outgoing().clear();
    }
    if (e.connect) {
      if (waiting_for_sip) first_sip_delays.push_back(1e9);  // an OPEN that never got a SIP
      waiting_for_sip = false;
      sim.reset_link(now);
      parser = PacketParser{};
      continue;
    }
    check(i, events, sim);
    PacketWriter w(e.raw[0]);
    for (std::size_t k = 1; k < e.raw.size(); ++k) w.u8(e.raw[k]);
    const std::uint8_t* bytes = w.finish();
    const bool was_open = sim.link() == RobotSim::Link::open;
    sim.receive(bytes, w.size(), now);
    if (!was_open && sim.link() == RobotSim::Link::open) {
      open_at_us = now;
      waiting_for_sip = true;
    }
  }
  if (waiting_for_sip) first_sip_delays.push_back(1e9);
  return first_sip_delays;
}

// True when event i is the first one at or after t_s whose command is cmd.
bool starts(const std::vector<Event>& events, std::size_t i, double t_s, std::uint8_t cmd) {
  const auto is_cmd_after = [&](std::size_t k) {
    return !events[k].raw.empty() && events[k].raw[0] == cmd && events[k].t_s >= t_s - 0.005;
  };
  if (!is_cmd_after(i)) return false;
  for (std::size_t k = 0; k < i; ++k)
    if (is_cmd_after(k)) return false;
  return true;
}

}  // namespace

TEST_CASE("ARIA's each-motion-command stream: HEAD turns to the heading, MOVE drives the distance",
          "[posix][sim][aria]") {
  namespace cmd = hal::p2os::command;
  int checked = 0;
  double move_start_mm = 0;
  replay("each-motion-command.txt", [&](std::size_t i, const std::vector<Event>& ev, RobotSim& sim) {
    if (starts(ev, i, 16.9, cmd::kHead)) {  // HEAD 90 was sent for 3.9 s: the robot faces 90 degrees
      CHECK(argument_of(ev[i]) == -45);
      CHECK(sim.odometry_heading_deg() == Approx(90.0).margin(1.5));
      ++checked;
    }
    if (starts(ev, i, 19.8, cmd::kMove)) {  // then HEAD -45
      CHECK(sim.odometry_heading_deg() == Approx(-45.0).margin(1.5));
      move_start_mm = sim.odometry_distance_mm();
      ++checked;
    }
    if (starts(ev, i, 23.7, cmd::kVel2)) {  // MOVE 500 had 3.9 s
      CHECK(sim.odometry_distance_mm() - move_start_mm == Approx(500.0).margin(10.0));
      CHECK(sim.speed_mm_s() == Approx(0.0).margin(1.0));
      CHECK(sim.odometry_heading_deg() == Approx(-45.0).margin(1.5));  // MOVE keeps the heading
      ++checked;
    }
  });
  CHECK(checked == 3);
}

TEST_CASE("ARIA's moveCommandTest: MOVE 500 then MOVE 2000 drive those distances and stop", "[posix][sim][aria]") {
  namespace cmd = hal::p2os::command;
  int checked = 0;
  TruePose before{};
  replay("move-command.txt", [&](std::size_t i, const std::vector<Event>& ev, RobotSim& sim) {
    if (starts(ev, i, 2.0, cmd::kMove)) before = sim.pose();
    if (starts(ev, i, 7.0, cmd::kMove) || starts(ev, i, 17.0, cmd::kMove)) {
      const double expected_mm = ev[i].t_s < 10 ? 500.0 : 2000.0;
      CHECK(std::hypot(sim.pose().x_m - before.x_m, sim.pose().y_m - before.y_m) * 1000.0 ==
            Approx(expected_mm).margin(10.0));
      CHECK(sim.speed_mm_s() == Approx(0.0).margin(1.0));
      before = sim.pose();
      ++checked;
    }
  });
  CHECK(checked == 2);
}

TEST_CASE("ARIA's vel2Test and wander: HEAD setpoints are reached before the client moves on", "[posix][sim][aria]") {
  namespace cmd = hal::p2os::command;
  int checked = 0;
  replay("vel2-rvel-head.txt", [&](std::size_t i, const std::vector<Event>& ev, RobotSim& sim) {
    if (starts(ev, i, 41.0, cmd::kHead)) {  // HEAD -94 for 6 s
      CHECK(sim.odometry_heading_deg() == Approx(-94.0).margin(1.5));
      ++checked;
    }
    if (starts(ev, i, 46.9, cmd::kVel2)) {  // HEAD 76 for 6 s
      CHECK(sim.odometry_heading_deg() == Approx(76.0).margin(1.5));
      ++checked;
    }
  });
  replay("wander-office-heading.txt", [&](std::size_t i, const std::vector<Event>& ev, RobotSim& sim) {
    if (starts(ev, i, 14.7, cmd::kHead)) {
      CHECK(sim.odometry_heading_deg() == Approx(15.0).margin(1.5));
      ++checked;
    }
    if (starts(ev, i, 23.7, cmd::kHead)) {
      CHECK(sim.odometry_heading_deg() == Approx(-15.0).margin(1.5));
      ++checked;
    }
  });
  double last_setpoint = 0;
  const auto delays =
      replay("goto-action-heading.txt", [&](std::size_t i, const std::vector<Event>& ev, RobotSim& sim) {
        (void)sim;
        if (!ev[i].raw.empty() && ev[i].raw[0] == cmd::kHead) last_setpoint = argument_of(ev[i]);
      });
  CHECK(checked == 4);
  CHECK(last_setpoint != 0);
  REQUIRE(delays.size() == 1);
  CHECK(delays[0] <= 0.5);
}

TEST_CASE("Clients one after another, one killed without CLOSE: each gets its first SIP within 0.5 s of OPEN",
          "[posix][sim][aria]") {
  for (const char* name : {"three-clients-in-a-row.txt", "killed-client-then-two-more.txt"}) {
    INFO(name);
    const auto delays = replay(name, [](std::size_t, const std::vector<Event>&, RobotSim&) {});
    REQUIRE(delays.size() == 3);
    for (double d : delays) CHECK(d <= 0.5);
  }
}

TEST_CASE("Motion commands sent while the motors are disabled are not kept for ENABLE 1", "[posix][sim][p2os]") {
  const GridMap world = rooms_map(100, 100, 98, 1, 1);
  RobotSim sim(world, SimConfig{}, {5.0, 5.0, 0.0});
  auto send = [&](std::uint8_t cmd, std::vector<std::uint8_t> args, std::uint64_t now) {
    PacketWriter w(cmd);
    for (std::uint8_t b : args) w.u8(b);
    const std::uint8_t* p = w.finish();
    sim.receive(p, w.size(), now);
  };
  send(0, {}, 0);
  send(1, {}, 0);
  send(2, {}, 0);
  send(1, {0x3B, 0x01, 0x00}, 0);  // OPEN
  REQUIRE(sim.link() == RobotSim::Link::open);
  send(11, {0x3B, 0xFA, 0x00}, 100000);  // VEL 250 with the motors off
  send(8, {0x3B, 0xF4, 0x01}, 100000);   // MOVE 500 with the motors off
  sim.advance(1000000);
  CHECK(sim.speed_mm_s() == 0.0);
  send(4, {0x3B, 0x01, 0x00}, 1000000);  // ENABLE 1
  sim.advance(3000000);
  CHECK(sim.speed_mm_s() == 0.0);
  CHECK(sim.odometry_distance_mm() == Approx(0.0).margin(0.5));
  send(13, {0x3B, 0x1E, 0x00}, 3000000);  // DHEAD 30
  sim.advance(6000000);
  CHECK(sim.odometry_heading_deg() == Approx(30.0).margin(1.0));
  send(22, {0x1B, 0x0A, 0x00}, 6000000);  // DCHEAD -10: relative to the setpoint 30
  sim.advance(9000000);
  CHECK(sim.odometry_heading_deg() == Approx(20.0).margin(1.0));
}

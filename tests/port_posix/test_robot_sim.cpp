// The simulated Pioneer against the portable client, and against the
// command streams a stock ARIA client really sent.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hal/p2os/client.h"
#include "hal/p2os/commands.h"
#include "port_posix/maps/map_generators.h"
#include "port_posix/p2sim/robot_sim.h"
#include "port_posix/serial/memory_serial.h"

using namespace safepath;
using namespace safepath::posix;
using hal::p2os::PacketParser;
using hal::p2os::PacketWriter;

namespace {

GridMap open_room() { return rooms_map(100, 100, 98, 1, 1); }  // a 10 m room, walls at the edge

// Client and simulator joined by memory, run in lockstep.
struct Rig {
  GridMap world = open_room();
  SimConfig config;
  RobotSim sim;
  MemorySerialPair link;
  hal::p2os::P2osClient client;
  std::uint64_t now_us = 0;

  explicit Rig(TruePose start = {5.0, 5.0, 0.0}) : sim(world, config, start), client(link.a, hal::p2os::kP2dx) {}

  void run_for(std::uint64_t duration_us, std::uint64_t step_us = 10000) {
    const std::uint64_t end = now_us + duration_us;
    while (now_us < end) {
      now_us += step_us;
      std::vector<std::uint8_t> in(link.a_to_b->begin(), link.a_to_b->end());
      link.a_to_b->clear();
      sim.receive(in.data(), in.size(), now_us);
      sim.advance(now_us);
      link.b_to_a->insert(link.b_to_a->end(), sim.outgoing().begin(), sim.outgoing().end());
      sim.outgoing().clear();
      client.tick(now_us);
    }
  }
};

std::vector<std::uint8_t> frame(std::uint8_t cmd, const std::vector<std::uint8_t>& args) {
  PacketWriter w(cmd);
  for (std::uint8_t b : args) w.u8(b);
  const std::uint8_t* p = w.finish();
  return {p, p + w.size()};
}

std::vector<hal::p2os::Packet> replies(RobotSim& sim) {
  std::vector<hal::p2os::Packet> out;
  PacketParser parser;
  for (std::uint8_t b : sim.outgoing())
    if (parser.feed(b, 0) == PacketParser::Result::packet) out.push_back(parser.packet());
  sim.outgoing().clear();
  return out;
}

struct TranscriptLine {
  double t;
  std::vector<std::uint8_t> raw;  // command + arguments
};

std::vector<TranscriptLine> read_transcript(const std::string& name) {
  std::ifstream in(std::string(SAFEPATH_TEST_DATA_DIR) + "/aria-client-transcripts/" + name);
  REQUIRE(in);
  std::vector<TranscriptLine> lines;
  std::string line;
  while (std::getline(in, line)) {
    const auto raw_at = line.find("raw=");
    if (line.rfind("[", 0) != 0 || raw_at == std::string::npos) continue;
    TranscriptLine t;
    t.t = std::stod(line.substr(1));
    const std::string hex = line.substr(raw_at + 4, line.find(' ', raw_at) - raw_at - 4);
    for (std::size_t i = 0; i + 1 < hex.size(); i += 2) t.raw.push_back(static_cast<std::uint8_t>(std::stoi(hex.substr(i, 2), nullptr, 16)));
    lines.push_back(t);
  }
  return lines;
}

}  // namespace

TEST_CASE("The client connects to the simulator, enables motors and receives SIPs", "[posix][sim][p2os]") {
  Rig rig;
  rig.client.connect(0);
  rig.run_for(1500000);
  REQUIRE(rig.client.link_state() == hal::p2os::LinkState::connected);
  CHECK(std::string(rig.client.robot_subclass()) == "p2dx");
  CHECK(rig.sim.motors_enabled());
  std::size_t count = 0;
  hal::SonarReading readings[64];
  CHECK(rig.client.take_readings(readings, 64, count) == hal::SonarStatus::ok);
  CHECK(count > 10);  // about 50 per second
  // The simulated room is 10 m wide and the robot stands in the middle.
  for (std::size_t i = 0; i < count; ++i) CHECK(readings[i].range_mm > 4000);
}

TEST_CASE("Driving through the client moves the simulated robot, odometry follows it", "[posix][sim][p2os]") {
  Rig rig({3.0, 5.0, 0.5});
  rig.client.connect(0);
  rig.run_for(1000000);
  REQUIRE(rig.client.set_velocity(200, 10) == hal::DriveStatus::ok);
  rig.run_for(5000000);
  rig.client.stop();
  rig.run_for(2000000);
  const auto& truth = rig.sim.pose();
  const auto odo = rig.client.state().odometry;
  // Pose in the start frame from the truth, for comparison.
  const double dx = (truth.x_m - 3.0) * 1000.0, dy = (truth.y_m - 5.0) * 1000.0;
  const double fx = std::cos(0.5) * dx + std::sin(0.5) * dy, fy = -std::sin(0.5) * dx + std::cos(0.5) * dy;
  CHECK(std::hypot(fx, fy) > 700.0);  // it moved about a metre
  CHECK(odo.x_mm == Approx(fx).margin(5.0));
  CHECK(odo.y_mm == Approx(fy).margin(5.0));
  CHECK(odo.theta_deg == Approx((truth.theta_rad - 0.5) * 180.0 / M_PI).margin(0.5));
  CHECK(rig.sim.speed_mm_s() == 0.0);
  CHECK(rig.sim.contacts() == 0);
}

TEST_CASE("Simulator watchdog stops the robot after 2 s of silence, the client reports a lost link", "[posix][sim][p2os]") {
  Rig rig;
  rig.client.connect(0);
  rig.run_for(1000000);
  (void)rig.client.set_velocity(100, 0);
  rig.run_for(1000000);
  CHECK(rig.sim.speed_mm_s() > 50.0);
  // The cable is cut both ways for 2.5 s: the client sees no SIP, the
  // robot hears no command.
  for (int i = 0; i < 250; ++i) {
    rig.now_us += 10000;
    rig.link.a_to_b->clear();
    rig.sim.advance(rig.now_us);
    rig.sim.outgoing().clear();
    rig.client.tick(rig.now_us);
    if (i == 60) CHECK(rig.client.link_state() == hal::p2os::LinkState::link_lost);
  }
  CHECK(rig.sim.watchdog_trips() == 1);
  CHECK(rig.sim.speed_mm_s() == 0.0);
  // Back: the client commands a stop first.
  rig.run_for(1000000);
  CHECK(rig.client.link_state() == hal::p2os::LinkState::connected);
  CHECK(rig.sim.speed_mm_s() == 0.0);
}

TEST_CASE("Handshake quirks: bare ID 0 restarts, ID 2 with an argument is CLOSE, 62 is ignored", "[posix][sim][p2os]") {
  const GridMap world = open_room();
  RobotSim sim(world, SimConfig{}, {5, 5, 0});
  auto send = [&](std::uint8_t cmd, std::vector<std::uint8_t> args) {
    const auto bytes = frame(cmd, args);
    sim.receive(bytes.data(), bytes.size(), 0);
    return replies(sim);
  };
  CHECK(send(0, {}).at(0).type == 0);
  CHECK(send(1, {}).at(0).type == 1);
  CHECK(send(0, {}).at(0).type == 0);  // SYNC0 again restarts
  CHECK(send(2, {}).empty());          // SYNC2 before SYNC1 is not answered
  CHECK(send(1, {}).at(0).type == 1);
  CHECK(send(2, {0x3B, 0x01, 0x00}).empty());  // CLOSE(1), not SYNC2: the handshake restarts
  CHECK(sim.link() == RobotSim::Link::waiting);
  CHECK(send(1, {0x3B, 0x01, 0x00}).empty());  // OPEN before SYNC2 is not accepted
  CHECK(sim.link() == RobotSim::Link::waiting);
  CHECK(send(0, {}).at(0).type == 0);
  CHECK(send(1, {}).at(0).type == 1);
  const auto sync2 = send(2, {});
  REQUIRE(sync2.size() == 1);
  CHECK(std::string(reinterpret_cast<const char*>(sync2[0].data) + 13, 7) == "Pioneer");
  send(1, {0x3B, 0x01, 0x00});  // OPEN
  CHECK(sim.link() == RobotSim::Link::open);
  send(62, {0x3B, 0x01, 0x00});  // BATTERYINFO must not end anything
  CHECK(sim.link() == RobotSim::Link::open);
  sim.advance(150000);
  const auto sips = replies(sim);
  REQUIRE_FALSE(sips.empty());
  CHECK(sips[0].type == 0x32);
  send(2, {0x3B, 0x01, 0x00});  // CLOSE
  CHECK(sim.link() == RobotSim::Link::waiting);
  CHECK(sim.close_requested());
}

TEST_CASE("Replaying stock ARIA command streams: each step is answered as the notes say", "[posix][sim][aria]") {
  const char* transcripts[] = {"connect-with-config-answer.txt", "every-10th-sip-bad-checksum.txt", "log-sip-data.txt",
                               "serial-pty-with-autobaud.txt",   "simple-motion-commands.txt",      "sips-stop.txt",
                               "sonar-test.txt",                 "wander.txt",                      "unknown-subclass.txt",
                               "sync0-answered-by-sip.txt"};
  for (const char* name : transcripts) {
    INFO(name);
    const GridMap world = open_room();
    SimConfig config;
    config.answer_config = std::string(name).find("config") != std::string::npos || std::string(name).find("autobaud") != std::string::npos;
    RobotSim sim(world, config, {5, 5, 0});
    const auto lines = read_transcript(name);
    REQUIRE(lines.size() >= 5);
    bool opened = false;
    double last_t = 0;
    int sips = 0;
    for (const auto& line : lines) {
      const std::uint64_t now = static_cast<std::uint64_t>(line.t * 1e6);
      sim.advance(now);
      for (const auto& p : replies(sim)) sips += (p.type == 0x32 || p.type == 0x33) ? 1 : 0;
      const auto bytes = frame(line.raw[0], std::vector<std::uint8_t>(line.raw.begin() + 1, line.raw.end()));
      const bool was_open = sim.link() == RobotSim::Link::open;
      sim.receive(bytes.data(), bytes.size(), now);
      const auto answer = replies(sim);
      const bool bare = line.raw.size() == 1;
      if (!was_open && bare && line.raw[0] <= 2 && std::string(name) != "sync0-answered-by-sip.txt") {
        // Each SYNC step is echoed with its own ID (SYNC2 carries the identity).
        REQUIRE(answer.size() == 1);
        CHECK(answer[0].type == line.raw[0]);
      }
      if (line.raw[0] == 18 && was_open) CHECK(answer.size() == (config.answer_config ? 1u : 0u));
      if (line.raw[0] == 62) CHECK(sim.link() == RobotSim::Link::open);  // never "exit simulator"
      if (!was_open && sim.link() == RobotSim::Link::open) opened = true;
      if (line.raw[0] == 2 && line.raw.size() > 1 && was_open) CHECK(sim.link() == RobotSim::Link::waiting);
      last_t = line.t;
    }
    if (std::string(name) != "sync0-answered-by-sip.txt") {
      CHECK(opened);
      if (last_t > 3.0) CHECK(sips >= static_cast<int>((last_t - 1.0) * 5));  // a SIP every 100 ms while open
    }
  }
}

TEST_CASE("Client commands VEL2, E_STOP and SETO reach the simulated robot", "[posix][sim][p2os]") {
  Rig rig;
  rig.client.connect(0);
  rig.run_for(1000000);
  REQUIRE(rig.client.set_wheels(200, 200) == hal::DriveStatus::ok);  // VEL2: both wheels 200 mm/s
  rig.run_for(2000000);
  CHECK(rig.sim.speed_mm_s() == Approx(200.0));
  CHECK(rig.client.set_wheels(5000, 0) == hal::DriveStatus::rejected);  // beyond a signed byte of 20 mm/s
  rig.client.emergency_stop(rig.now_us);
  rig.run_for(20000);
  CHECK(rig.sim.speed_mm_s() == 0.0);  // at once, without deceleration
  rig.run_for(500000);
  CHECK(std::hypot(rig.client.state().odometry.x_mm, rig.client.state().odometry.y_mm) > 100.0);
  rig.client.reset_odometry(rig.now_us);  // SETO: the robot's encoders restart here
  rig.run_for(500000);
  CHECK(std::hypot(rig.client.state().odometry.x_mm, rig.client.state().odometry.y_mm) < 1.0);
}

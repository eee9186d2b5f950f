// The simulated Pioneer against the portable client, and against the
// command streams a stock ARIA client really sent.
#include <cmath>
#include <deque>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "hal/p2os/client.h"
#include "hal/p2os/commands.h"
#include "port_posix/maps/map_generators.h"
#include "port_posix/p2sim/robot_sim.h"
#include "port_posix/serial/memory_serial.h"
#include "tests/support/catch.h"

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

  explicit Rig(TruePose start = {5.0, 5.0, 0.0}, const SimConfig& sim_config = SimConfig{},
               hal::p2os::RobotMatch match = hal::p2os::RobotMatch::same_subclass)
      : config(sim_config), sim(world, config, start), client(link.a, hal::p2os::kP2dx, match) {}

  // on_sent sees the client's bytes of each step before the robot does.
  template <typename OnSent>
  void run_for(std::uint64_t duration_us, OnSent on_sent, std::uint64_t step_us = 10000) {
    const std::uint64_t end = now_us + duration_us;
    while (now_us < end) {
      now_us += step_us;
      on_sent(*link.a_to_b);
      std::vector<std::uint8_t> in(link.a_to_b->begin(), link.a_to_b->end());
      link.a_to_b->clear();
      sim.receive(in.data(), in.size(), now_us);
      sim.advance(now_us);
      link.b_to_a->insert(link.b_to_a->end(), sim.outgoing().begin(), sim.outgoing().end());
      sim.outgoing().clear();
      client.service(now_us);
    }
  }
  void run_for(std::uint64_t duration_us, std::uint64_t step_us = 10000) {
    run_for(
        duration_us, [](const std::deque<std::uint8_t>&) {}, step_us);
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
    for (std::size_t i = 0; i + 1 < hex.size(); i += 2)
      t.raw.push_back(static_cast<std::uint8_t>(std::stoi(hex.substr(i, 2), nullptr, 16)));
    lines.push_back(t);
  }
  return lines;
}

}  // namespace

TEST_CASE("The client connects to the simulator, enables motors and receives SIPs", "[posix][sim][p2os]") {
  Rig rig;
  rig.client.open(0);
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
  rig.client.open(0);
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

TEST_CASE("Simulator watchdog stops the robot after 2 s of silence, the client reports a lost link",
          "[posix][sim][p2os]") {
  Rig rig;
  rig.client.open(0);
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
    rig.client.service(rig.now_us);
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
  const char* transcripts[] = {"connect-with-config-answer.txt",
                               "every-10th-sip-bad-checksum.txt",
                               "log-sip-data.txt",
                               "serial-pty-with-autobaud.txt",
                               "simple-motion-commands.txt",
                               "sips-stop.txt",
                               "sonar-test.txt",
                               "wander.txt",
                               "unknown-subclass.txt",
                               "sync0-answered-by-sip.txt"};
  for (const char* name : transcripts) {
    INFO(name);
    const GridMap world = open_room();
    SimConfig config;
    config.answer_config = std::string(name).find("config") != std::string::npos ||
                           std::string(name).find("autobaud") != std::string::npos;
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
  rig.client.open(0);
  rig.run_for(1000000);
  REQUIRE(rig.client.set_wheels(200, 200, rig.now_us) == hal::DriveStatus::ok);  // VEL2: both wheels 200 mm/s
  rig.run_for(2000000);
  CHECK(rig.sim.speed_mm_s() == Approx(200.0));
  CHECK(rig.client.set_wheels(5000, 0, rig.now_us) == hal::DriveStatus::rejected);  // beyond a signed byte of 20 mm/s
  rig.client.emergency_stop(rig.now_us);
  rig.run_for(20000);
  CHECK(rig.sim.speed_mm_s() == 0.0);  // at once, without deceleration
  rig.run_for(500000);
  CHECK(std::hypot(rig.client.state().odometry.x_mm, rig.client.state().odometry.y_mm) > 100.0);
  rig.client.reset_odometry(rig.now_us);  // SETO: the robot's encoders restart here
  rig.run_for(500000);
  CHECK(std::hypot(rig.client.state().odometry.x_mm, rig.client.state().odometry.y_mm) < 1.0);
}

namespace {

// What the client sent, parsed, since the last call.
std::vector<hal::p2os::Packet> client_packets(std::deque<std::uint8_t>& bytes) {
  std::vector<hal::p2os::Packet> out;
  PacketParser parser;
  for (std::uint8_t b : bytes)
    if (parser.feed(b, 0) == PacketParser::Result::packet) out.push_back(parser.packet());
  return out;
}

bool is_motion(const hal::p2os::Packet& p) {
  std::int32_t arg = 0;
  const bool has = p.int_argument(arg);
  return hal::p2os::is_motion_command(p.type, has, arg);
}

}  // namespace

TEST_CASE(
    "One-way link loss: the client sends E_STOP within 0.5 s of the last SIP, never PULSE or motion while down, "
    "and drives again only after a SIP shows the robot standing",
    "[posix][sim][p2os][link]") {
  namespace cmd = hal::p2os::command;
  Rig rig;
  rig.client.open(0);
  rig.run_for(1000000);
  REQUIRE(rig.client.link_state() == hal::p2os::LinkState::connected);
  (void)rig.client.set_velocity(250, 10);
  rig.run_for(3000000);
  REQUIRE(rig.sim.speed_mm_s() > 200.0);
  // SIPs stop reaching the client; the robot still hears it.
  std::uint64_t last_sip_us = rig.client.last_sip_us();
  std::uint64_t first_stop_us = 0, standing_us = 0;
  bool pulse_or_motion = false;
  for (int step = 0; step < 150; ++step) {  // 1.5 s: less than the reconnect delay
    rig.now_us += 10000;
    std::vector<std::uint8_t> in(rig.link.a_to_b->begin(), rig.link.a_to_b->end());
    for (const auto& p : client_packets(*rig.link.a_to_b)) {
      if (p.type == cmd::kEStop && first_stop_us == 0) first_stop_us = rig.now_us;
      // Before it notices the loss the client may still resend its command;
      // after its first stop, nothing may move the robot or feed its watchdog.
      if (p.type == cmd::kPulse || (first_stop_us != 0 && is_motion(p))) pulse_or_motion = true;
    }
    rig.link.a_to_b->clear();
    rig.sim.receive(in.data(), in.size(), rig.now_us);
    rig.sim.advance(rig.now_us);
    rig.sim.outgoing().clear();                          // the cut
    if (step % 10 == 0) rig.client.service(rig.now_us);  // the firmware's 0.1 s tick
    if (standing_us == 0 && rig.sim.speed_mm_s() == 0.0 && rig.sim.turn_rate_deg_s() == 0.0) standing_us = rig.now_us;
  }
  CHECK(rig.client.link_state() == hal::p2os::LinkState::link_lost);
  CHECK(rig.client.link_losses() == 1);
  REQUIRE(first_stop_us > 0);
  CHECK(first_stop_us - last_sip_us <= 500000);
  REQUIRE(standing_us > 0);
  CHECK(standing_us - last_sip_us <= 1000000);
  CHECK_FALSE(pulse_or_motion);
  CHECK(rig.sim.watchdog_trips() == 0);  // the robot heard the stops: it was stopped, not left to its watchdog
  // SIPs come back while the robot stands: connected again, with a zero command.
  rig.run_for(500000);
  CHECK(rig.client.link_state() == hal::p2os::LinkState::connected);
  CHECK(rig.sim.speed_mm_s() == 0.0);
  CHECK(rig.client.set_velocity(100, 0) == hal::DriveStatus::ok);
  rig.run_for(1000000);
  CHECK(rig.sim.speed_mm_s() > 50.0);
}

TEST_CASE("While SIPs show the robot still moving, the client keeps stopping it and does not reconnect the drive",
          "[posix][sim][p2os][link]") {
  Rig rig;
  rig.client.open(0);
  rig.run_for(1000000);
  (void)rig.client.set_velocity(250, 0);
  rig.run_for(3000000);
  // Two-way cut for 1 s: the robot keeps driving (its watchdog is 2 s).
  for (int i = 0; i < 100; ++i) {
    rig.now_us += 10000;
    rig.link.a_to_b->clear();
    rig.sim.advance(rig.now_us);
    rig.sim.outgoing().clear();
    rig.client.service(rig.now_us);
  }
  REQUIRE(rig.client.link_state() == hal::p2os::LinkState::link_lost);
  CHECK(rig.sim.speed_mm_s() > 200.0);
  // Back: the first SIPs still show motion, so the client is recovering
  // (stopping), not connected, until the robot stands.
  bool saw_recovering = false;
  for (int i = 0; i < 100; ++i) {
    rig.run_for(10000);
    if (rig.client.link_state() == hal::p2os::LinkState::recovering) saw_recovering = true;
    if (rig.client.link_state() == hal::p2os::LinkState::connected) {
      CHECK(std::abs(rig.client.state().left_mm_s) <= 10);
      CHECK(std::abs(rig.client.state().right_mm_s) <= 10);
      break;
    }
    CHECK(rig.client.set_velocity(250, 0) == hal::DriveStatus::not_connected);
  }
  CHECK(saw_recovering);
  CHECK(rig.client.link_state() == hal::p2os::LinkState::connected);
}

TEST_CASE("After 2 s without SIPs the client handshakes again, with E_STOP before each SYNC0",
          "[posix][sim][p2os][link]") {
  namespace cmd = hal::p2os::command;
  Rig rig;
  rig.client.open(0);
  rig.run_for(1000000);
  REQUIRE(rig.client.link_state() == hal::p2os::LinkState::connected);
  bool estop_then_sync0 = false;
  std::uint8_t previous = 0xFF;
  for (int i = 0; i < 300; ++i) {  // 3 s of silence from the robot
    rig.now_us += 10000;
    rig.sim.advance(rig.now_us);
    rig.sim.outgoing().clear();
    rig.client.service(rig.now_us);
    for (const auto& p : client_packets(*rig.link.a_to_b)) {
      if (p.type == cmd::kPulse && !p.has_argument() && previous == cmd::kEStop) estop_then_sync0 = true;
      previous = p.type;
    }
    rig.link.a_to_b->clear();
  }
  CHECK(rig.client.link_state() == hal::p2os::LinkState::syncing);
  CHECK(estop_then_sync0);
  rig.run_for(3000000);  // the robot answers again: the stale open robot is closed and reopened
  CHECK(rig.client.link_state() == hal::p2os::LinkState::connected);
  CHECK(rig.client.handshake_rounds() >= 2);
}

TEST_CASE("A robot whose SYNC2 subclass is not the client's is refused unless the caller accepts any",
          "[posix][sim][p2os][link]") {
  namespace cmd = hal::p2os::command;
  for (const bool accept_any : {false, true}) {
    SimConfig config;
    config.robot = &hal::p2os::kP2at;
    Rig rig({5.0, 5.0, 0.0}, config, accept_any ? hal::p2os::RobotMatch::any : hal::p2os::RobotMatch::same_subclass);
    rig.client.open(0);
    bool enabled = false;
    rig.run_for(2000000, [&](std::deque<std::uint8_t>& sent) {
      for (const auto& p : client_packets(sent)) enabled = enabled || p.type == cmd::kEnable;
    });
    const auto& client = rig.client;
    const auto& sim = rig.sim;
    CHECK(std::string(client.robot_subclass()) == "p2at");
    if (accept_any) {
      CHECK(client.link_state() == hal::p2os::LinkState::connected);
    } else {
      CHECK(client.link_state() == hal::p2os::LinkState::refused);
      CHECK(client.refusal() == hal::p2os::Refusal::unknown_robot);
      CHECK_FALSE(enabled);
      CHECK(sim.link() == RobotSim::Link::waiting);  // the client closed it
    }
  }
}

TEST_CASE("Harsh sonar: spurious short echoes at about their rate, and the same seed gives the same bytes",
          "[posix][sim][sonar]") {
  const GridMap hall = rooms_map(200, 200, 198, 1, 1);  // 20 m: every true echo is farther than 1 m from the centre
  const auto run = [&](std::uint32_t seed, bool faults) {
    SimConfig config;
    config.seed = seed;
    if (faults) config.sonar_faults = SonarFaults::harsh();
    RobotSim sim(hall, config, {10.0, 10.0, 0.0});
    for (int step = 0; step < 3; ++step) {
      const auto bytes = frame(static_cast<std::uint8_t>(step), {});
      sim.receive(bytes.data(), bytes.size(), 0);
    }
    const auto open = frame(1, {0x3B, 0x01, 0x00});
    sim.receive(open.data(), open.size(), 0);
    sim.outgoing().clear();
    std::vector<std::uint8_t> all;
    int readings = 0, short_echoes = 0;
    for (std::uint64_t t = 100000; t <= 60000000; t += 100000) {
      sim.advance(t);
      for (const auto& p : replies(sim)) {
        hal::p2os::Sip sip;
        if (!hal::p2os::decode_sip(p, sip)) continue;
        for (std::size_t k = 0; k < sip.reading_count; ++k) {
          ++readings;
          if (sip.readings[k].range_raw * hal::p2os::kP2dx.range_conv_mm < 1000.0) ++short_echoes;
          all.push_back(static_cast<std::uint8_t>(sip.readings[k].range_raw));
        }
      }
      if (t % 2000000 == 0) {  // keep the link alive
        const auto pulse = frame(0, {});
        sim.receive(pulse.data(), pulse.size(), t);
      }
    }
    return std::make_tuple(all, readings, short_echoes);
  };
  const auto [a, readings, short_echoes] = run(3, true);
  const auto [b, readings_b, short_b] = run(3, true);
  const auto [c, readings_c, short_c] = run(3, false);
  CHECK(a == b);
  REQUIRE(readings > 1000);
  CHECK(short_c == 0);
  const double rate = static_cast<double>(short_echoes) / readings;
  CHECK(rate > 0.015);
  CHECK(rate < 0.05);
  (void)readings_b;
  (void)short_b;
  (void)readings_c;
}

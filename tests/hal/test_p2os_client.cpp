// The client's side of the handshake against a scripted robot.
#include <vector>

#include "hal/p2os/client.h"
#include "hal/p2os/commands.h"
#include "port_posix/serial/memory_serial.h"
#include "tests/support/catch.h"
#include "tests/support/scripted_robot.h"

using namespace safepath;
using namespace safepath::hal::p2os;

namespace {

std::vector<Packet> sent_by_client(posix::MemorySerialPair& link) {
  std::vector<Packet> out;
  PacketParser parser;
  for (std::uint8_t b : *link.a_to_b)
    if (parser.feed(b, 0) == PacketParser::Result::packet) out.push_back(parser.packet());
  link.a_to_b->clear();
  return out;
}

using testing::robot_sends;

}  // namespace

TEST_CASE("Client handshake: SYNC0, SYNC1, SYNC2, then OPEN with an argument, ENABLE and SONAR on the first SIP",
          "[hal][p2os][client]") {
  posix::MemorySerialPair link;
  P2osClient client(link.a, kP2dx);
  client.open(0);
  auto sent = sent_by_client(link);
  REQUIRE(sent.size() == 1);
  CHECK(sent[0].type == 0);
  CHECK(sent[0].size == 0);
  for (std::uint8_t step = 0; step < 3; ++step) {
    PacketWriter echo(step);
    if (step == 2) echo.c_string("robot").c_string("Pioneer").c_string("p2dx");
    robot_sends(link, echo);
    client.service(100000 * (step + 1));
    sent = sent_by_client(link);
    REQUIRE(sent.size() == 1);
    if (step < 2) {
      CHECK(sent[0].type == step + 1);
    } else {
      CHECK(sent[0].type == command::kOpen);
      std::int32_t arg = 0;
      CHECK(sent[0].int_argument(arg));
      CHECK(arg == 1);
    }
  }
  CHECK(client.link_state() == LinkState::opening);
  CHECK(std::string(client.robot_subclass()) == "p2dx");
  Sip sip;
  PacketWriter w(0);
  encode_sip(sip, w);
  robot_sends(link, w);
  client.service(500000);
  CHECK(client.link_state() == LinkState::connected);
  sent = sent_by_client(link);
  REQUIRE(sent.size() >= 2);
  CHECK(sent[0].type == command::kEnable);
  CHECK(sent[1].type == command::kSonar);
}

TEST_CASE("Client handshake: no reply within 1 s restarts at SYNC0, a SIP during SYNC means a stale open robot",
          "[hal][p2os][client]") {
  posix::MemorySerialPair link;
  P2osClient client(link.a, kP2dx);
  client.open(0);
  sent_by_client(link);
  client.service(900000);
  CHECK(sent_by_client(link).empty());  // still waiting
  client.service(1100000);
  auto sent = sent_by_client(link);
  REQUIRE(sent.size() == 1);
  CHECK(sent[0].type == 0);  // SYNC0 again
  // The robot answers with a SIP: it is still open from an earlier client.
  Sip sip;
  PacketWriter w(0);
  encode_sip(sip, w);
  robot_sends(link, w);
  client.service(1200000);
  sent = sent_by_client(link);
  REQUIRE(sent.size() == 1);
  CHECK(sent[0].type == command::kClose);
  std::int32_t arg = 0;
  CHECK(sent[0].int_argument(arg));  // CLOSE with an argument, never a bare SYNC2
  client.service(1500000);           // after the pause: the handshake starts over
  sent = sent_by_client(link);
  REQUIRE(sent.size() == 1);
  CHECK(sent[0].type == 0);
  CHECK(client.link_state() == LinkState::syncing);
}

namespace {

// Runs the handshake against a scripted robot up to the first SIP.
void connect_scripted(posix::MemorySerialPair& link, P2osClient& client, std::uint64_t& now) {
  client.open(now);
  testing::answer_handshake(link, now, [&](std::uint64_t t) { client.service(t); });
  sent_by_client(link);
}

}  // namespace

TEST_CASE(
    "An odometry step faster than the robot can drive is discarded and stops the robot, and repeated jumps refuse the "
    "robot",
    "[hal][p2os][client]") {
  posix::MemorySerialPair link;
  P2osClient client(link.a, kP2dx);
  std::uint64_t now = 0;
  connect_scripted(link, client, now);
  REQUIRE(client.link_state() == LinkState::connected);
  Sip sip;
  const auto deliver = [&] {
    testing::robot_sends_sip(link, sip);
    now += 100000;
    client.service(now);
  };
  // 100 mm per SIP: plausible, taken as motion.
  for (int k = 1; k <= 3; ++k) {
    sip.x_raw = static_cast<std::uint16_t>(std::lround(100.0 * k / kP2dx.dist_conv_mm));
    deliver();
  }
  CHECK(client.state().odometry.x_mm == Approx(300.0).margin(1.0));
  CHECK(client.odometry_faults() == 0);
  sent_by_client(link);
  // A 3.4 m jump in one SIP period.
  sip.x_raw = static_cast<std::uint16_t>(std::lround(3700.0 / kP2dx.dist_conv_mm));
  deliver();
  CHECK(client.odometry_faults() == 1);
  CHECK(client.state().odometry.x_mm == Approx(300.0).margin(1.0));  // the jump is not motion
  CHECK(client.link_state() == LinkState::recovering);
  bool estop = false;
  for (const auto& p : sent_by_client(link)) estop = estop || p.type == command::kEStop;
  CHECK(estop);
  // The pose re-synced: the next small step counts from the new raw value.
  sip.x_raw = static_cast<std::uint16_t>(sip.x_raw + std::lround(50.0 / kP2dx.dist_conv_mm));
  deliver();
  CHECK(client.state().odometry.x_mm == Approx(350.0).margin(1.0));
  CHECK(client.link_state() == LinkState::connected);  // standing SIP: driven again
  // Jumps again and again: refused for good.
  for (int k = 0; k < 5; ++k) {
    sip.x_raw = static_cast<std::uint16_t>((sip.x_raw + 4000) & 0x7FFF);
    deliver();
  }
  CHECK(client.link_state() == LinkState::refused);
  CHECK(client.refusal() == Refusal::odometry_implausible);
  CHECK(client.set_velocity(100, 0) == hal::DriveStatus::not_connected);
}

TEST_CASE("A closed port ends the link at once and the next handshake starts on the next tick", "[hal][p2os][client]") {
  struct ClosingPort final : hal::SerialPort {
    posix::MemorySerialPair& link;
    bool closed = false;
    explicit ClosingPort(posix::MemorySerialPair& l) : link(l) {}
    hal::SerialResult read(std::uint8_t* b, std::size_t n) override {
      if (closed) {
        closed = false;  // reported once, as a reopening port does
        return {hal::SerialStatus::closed, 0};
      }
      return link.a.read(b, n);
    }
    hal::SerialResult write(const std::uint8_t* d, std::size_t n) override { return link.a.write(d, n); }
  };
  posix::MemorySerialPair link;
  ClosingPort port(link);
  P2osClient client(port, kP2dx);
  std::uint64_t now = 0;
  connect_scripted(link, client, now);
  REQUIRE(client.link_state() == LinkState::connected);
  port.closed = true;
  now += 100000;
  client.service(now);
  CHECK(client.link_state() == LinkState::link_lost);
  now += 100000;
  client.service(now);
  CHECK(client.link_state() == LinkState::syncing);
  const auto sent = sent_by_client(link);
  REQUIRE(sent.size() >= 2);
  CHECK(sent[sent.size() - 2].type == command::kEStop);
  CHECK(sent.back().type == 0);  // SYNC0
}

// The client's side of the handshake against a scripted robot.
#include <catch2/catch.hpp>

#include <vector>

#include "hal/p2os/client.h"
#include "hal/p2os/commands.h"
#include "port_posix/serial/memory_serial.h"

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

void robot_sends(posix::MemorySerialPair& link, PacketWriter& w) {
  const std::uint8_t* p = w.finish();
  link.b_to_a->insert(link.b_to_a->end(), p, p + w.size());
}

}  // namespace

TEST_CASE("Client handshake: SYNC0, SYNC1, SYNC2, then OPEN with an argument, ENABLE and SONAR on the first SIP",
          "[hal][p2os][client]") {
  posix::MemorySerialPair link;
  P2osClient client(link.a, kP2dx);
  client.connect(0);
  auto sent = sent_by_client(link);
  REQUIRE(sent.size() == 1);
  CHECK(sent[0].type == 0);
  CHECK(sent[0].size == 0);
  for (std::uint8_t step = 0; step < 3; ++step) {
    PacketWriter echo(step);
    if (step == 2) echo.c_string("robot").c_string("Pioneer").c_string("p2dx");
    robot_sends(link, echo);
    client.tick(100000 * (step + 1));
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
  client.tick(500000);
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
  client.connect(0);
  sent_by_client(link);
  client.tick(900000);
  CHECK(sent_by_client(link).empty());  // still waiting
  client.tick(1100000);
  auto sent = sent_by_client(link);
  REQUIRE(sent.size() == 1);
  CHECK(sent[0].type == 0);  // SYNC0 again
  // The robot answers with a SIP: it is still open from an earlier client.
  Sip sip;
  PacketWriter w(0);
  encode_sip(sip, w);
  robot_sends(link, w);
  client.tick(1200000);
  sent = sent_by_client(link);
  REQUIRE(sent.size() == 1);
  CHECK(sent[0].type == command::kClose);
  std::int32_t arg = 0;
  CHECK(sent[0].int_argument(arg));  // CLOSE with an argument, never a bare SYNC2
  client.tick(1500000);              // after the pause: the handshake starts over
  sent = sent_by_client(link);
  REQUIRE(sent.size() == 1);
  CHECK(sent[0].type == 0);
  CHECK(client.link_state() == LinkState::syncing);
}

// P2OS framing against byte vectors a stock ARIA client sent and accepted (README, "The P2OS link").
#include <cmath>
#include <vector>

#include "hal/p2os/commands.h"
#include "hal/p2os/packet.h"
#include "hal/p2os/robot_params.h"
#include "hal/p2os/sip.h"
#include "tests/support/catch.h"

using namespace safepath::hal::p2os;

namespace {

std::vector<std::uint8_t> bytes_of(PacketWriter& w) {
  const std::uint8_t* p = w.finish();
  return std::vector<std::uint8_t>(p, p + w.size());
}

std::vector<std::uint8_t> command_with(std::uint8_t cmd, std::int32_t arg) {
  PacketWriter w(cmd);
  w.int_argument(arg);
  return bytes_of(w);
}

std::vector<Packet> parse_all(const std::vector<std::uint8_t>& stream, PacketParser& parser) {
  std::vector<Packet> out;
  for (std::uint8_t b : stream) {
    if (parser.feed(b, 0) == PacketParser::Result::packet) out.push_back(parser.packet());
  }
  return out;
}

using Bytes = std::vector<std::uint8_t>;

}  // namespace

TEST_CASE("Command packets match the bytes a stock ARIA client sends", "[hal][p2os]") {
  PacketWriter sync0(command::kPulse);
  CHECK(bytes_of(sync0) == Bytes{0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00});
  PacketWriter sync1(command::kOpen);
  CHECK(bytes_of(sync1) == Bytes{0xFA, 0xFB, 0x03, 0x01, 0x00, 0x01});
  PacketWriter sync2(command::kClose);
  CHECK(bytes_of(sync2) == Bytes{0xFA, 0xFB, 0x03, 0x02, 0x00, 0x02});
  CHECK(command_with(command::kOpen, 1) == Bytes{0xFA, 0xFB, 0x06, 0x01, 0x3B, 0x01, 0x00, 0x02, 0x3B});
  CHECK(command_with(command::kEnable, 1) == Bytes{0xFA, 0xFB, 0x06, 0x04, 0x3B, 0x01, 0x00, 0x05, 0x3B});
  CHECK(command_with(command::kVel, 250) == Bytes{0xFA, 0xFB, 0x06, 0x0B, 0x3B, 0xFA, 0x00, 0x05, 0x3B});
  CHECK(command_with(command::kRVel, -10) == Bytes{0xFA, 0xFB, 0x06, 0x15, 0x1B, 0x0A, 0x00, 0x1F, 0x1B});
  CHECK(command_with(command::kSetV, 2200) == Bytes{0xFA, 0xFB, 0x06, 0x06, 0x3B, 0x98, 0x08, 0x9E, 0x43});
}

TEST_CASE("The SYNC2 reply with name, class and subclass", "[hal][p2os]") {
  PacketWriter w(packet_type::kSync2);
  w.c_string("MyP2").c_string("Pioneer").c_string("p2dx");
  CHECK(bytes_of(w) == Bytes{0xFA, 0xFB, 0x15, 0x02, 0x4D, 0x79, 0x50, 0x32, 0x00, 0x50, 0x69, 0x6F,
                             0x6E, 0x65, 0x65, 0x72, 0x00, 0x70, 0x32, 0x64, 0x78, 0x00, 0x19, 0x83});
}

TEST_CASE("The SIP recorded from ARIA's fake robot decodes to the documented values", "[hal][p2os]") {
  const Bytes sip_bytes = {0xFA, 0xFB, 0x21, 0x32, 0xA6, 0x04, 0xAD, 0x7D, 0x00, 0x04, 0x00, 0x00,
                           0x00, 0x00, 0x7D, 0x00, 0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x02, 0x03,
                           0xDD, 0x15, 0x04, 0xA9, 0x0B, 0x00, 0x00, 0x00, 0x00, 0x00, 0x99, 0xBE};
  PacketParser parser;
  const auto packets = parse_all(sip_bytes, parser);
  REQUIRE(packets.size() == 1);
  Sip sip;
  REQUIRE(decode_sip(packets[0], sip));
  CHECK_FALSE(sip.moving);
  // x = 1000 mm, y = -500 mm, theta = 90 deg (p2dx conversions)
  CHECK(sip.x_raw * kP2dx.dist_conv_mm == Approx(999.6).margin(0.5));
  const int y15 = (sip.y_raw & 0x7FFF) - 0x8000;
  CHECK(y15 * kP2dx.dist_conv_mm == Approx(-499.8).margin(0.5));
  CHECK(sip.theta_raw * kP2dx.angle_conv_rad * 180.0 / M_PI == Approx(90.0).margin(0.01));
  CHECK(sip.battery_decivolts == 125);
  CHECK(sip.flags == 0x1F);  // motors on, sonar arrays on
  REQUIRE(sip.reading_count == 2);
  CHECK(sip.readings[0].disc == 3);
  CHECK(sip.readings[0].range_raw * kP2dx.range_conv_mm == Approx(1500).margin(0.5));
  CHECK(sip.readings[1].disc == 4);
  CHECK(sip.readings[1].range_raw * kP2dx.range_conv_mm == Approx(800).margin(0.5));
  // Re-encoding gives the same bytes.
  PacketWriter w(0);
  encode_sip(sip, w);
  CHECK(Bytes(w.finish(), w.finish() + w.size()) == sip_bytes);
}

TEST_CASE("The parser resynchronises after garbage and drops bad checksums", "[hal][p2os]") {
  Bytes stream = {0x00, 0xFA, 0x00, 0xFB, 0xFA, 0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00};  // junk, then SYNC0 after FA FA
  const Bytes bad = {0xFA, 0xFB, 0x06, 0x0B, 0x3B, 0xFA, 0x00, 0x05, 0x3C};           // VEL with a wrong checksum
  stream.insert(stream.end(), bad.begin(), bad.end());
  const Bytes vel = command_with(command::kVel, 250);
  stream.insert(stream.end(), vel.begin(), vel.end());
  stream.insert(stream.end(), {0xFA, 0xFB, 0xFF});  // impossible count
  stream.insert(stream.end(), vel.begin(), vel.end());
  PacketParser parser;
  const auto packets = parse_all(stream, parser);
  REQUIRE(packets.size() == 3);
  CHECK(packets[0].type == 0);
  CHECK(packets[1].type == command::kVel);
  std::int32_t v = 0;
  REQUIRE(packets[1].int_argument(v));
  CHECK(v == 250);
  CHECK(packets[2].type == command::kVel);
  CHECK(parser.bad_checksums() == 1);
  CHECK(parser.bad_counts() == 1);
}

TEST_CASE("A packet whose bytes stall for over 100 ms is dropped", "[hal][p2os]") {
  PacketParser parser;
  const Bytes vel = command_with(command::kVel, 5);
  for (std::size_t i = 0; i < 5; ++i) REQUIRE(parser.feed(vel[i], 0) == PacketParser::Result::need_more);
  bool got = false;
  for (std::size_t i = 5; i < vel.size(); ++i) got |= parser.feed(vel[i], 200000) == PacketParser::Result::packet;
  CHECK_FALSE(got);
  for (std::uint8_t b : vel) got |= parser.feed(b, 300000) == PacketParser::Result::packet;
  CHECK(got);
}

TEST_CASE("Odometry unwraps the 15-bit position wrap-around", "[hal][p2os]") {
  OdometryUnwrapper odo;
  Sip sip;
  sip.x_raw = 32700;
  sip.theta_raw = 4000;
  odo.update(sip);
  sip.x_raw = 32760;  // +60
  odo.update(sip);
  sip.x_raw = 20;      // wrapped: +28
  sip.theta_raw = 10;  // wrapped heading: +106
  odo.update(sip);
  sip.x_raw = 32750;  // back across: -38
  odo.update(sip);
  CHECK(odo.x_units() == 50);
  CHECK(odo.theta_units() == 106);
}

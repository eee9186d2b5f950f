// The P2OS client fed arbitrary robot bytes between its ticks, after a
// real handshake or from cold: it never commands more than it was asked,
// never commands motion or feeds the robot's watchdog with a PULSE while
// the link is down, and a silent robot always ends in a lost link.
#include <deque>

#include "hal/p2os/client.h"
#include "hal/p2os/commands.h"
#include "port_posix/serial/memory_serial.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/support/scripted_robot.h"

using namespace safepath;
using namespace safepath::hal::p2os;

namespace {

bool down(LinkState s) { return s == LinkState::link_lost || s == LinkState::recovering; }

// Checks what the client sent in one tick.
void check_sent(posix::MemorySerialPair& link, LinkState before, LinkState after, int max_v, int max_w) {
  namespace cmd = command;
  PacketParser parser;
  const bool was_down = before != LinkState::connected && after != LinkState::connected;
  for (std::uint8_t b : *link.a_to_b) {
    if (parser.feed(b, 0) != PacketParser::Result::packet) continue;
    const Packet& p = parser.packet();
    std::int32_t arg = 0;
    const bool has = p.int_argument(arg);
    SAFEPATH_FUZZ_CHECK(p.type != cmd::kVel2 && p.type != cmd::kMove && p.type != cmd::kHead);
    if (p.type == cmd::kVel && has) SAFEPATH_FUZZ_CHECK(arg <= max_v && arg >= -max_v);
    if (p.type == cmd::kRVel && has) SAFEPATH_FUZZ_CHECK(arg <= max_w && arg >= -max_w);
    if (was_down) SAFEPATH_FUZZ_CHECK(!is_motion_command(p.type, has, arg));
    if (down(before) && down(after)) SAFEPATH_FUZZ_CHECK(!(p.type == cmd::kPulse && !p.has_argument()));
  }
  link.a_to_b->clear();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::FuzzInput in(data, size);
  posix::MemorySerialPair link;
  const std::uint8_t mode = in.byte();
  P2osClient client(link.a, kP2dx, (mode & 2) ? RobotMatch::any : RobotMatch::same_subclass);
  std::uint64_t now = 0;
  const int max_v = 250, max_w = 60;
  client.open(now);
  link.a_to_b->clear();
  if (mode & 1) {  // a real handshake first, so the bytes reach the connected states
    testing::answer_handshake(link, now, [&](std::uint64_t t) { client.service(t); });
    link.a_to_b->clear();
  }
  while (!in.empty()) {
    const std::uint8_t control = in.byte();
    const std::uint8_t* bytes = nullptr;
    const std::size_t n = in.take(control & 0x7F, bytes);
    link.b_to_a->insert(link.b_to_a->end(), bytes, bytes + n);
    // The navigator's command: anything within the follower's limits.
    const int raw_v = static_cast<int>(in.byte()) * 2 - 255;
    const std::int16_t v = static_cast<std::int16_t>(raw_v > max_v ? max_v : (raw_v < -max_v ? -max_v : raw_v));
    const std::int16_t w = static_cast<std::int16_t>(static_cast<int>(in.byte() % (2 * max_w + 1)) - max_w);
    const LinkState before = client.link_state();
    (void)client.set_velocity(v, w);
    now += (control & 0x80) ? 400000 : 100000;
    client.service(now);
    check_sent(link, before, client.link_state(), max_v, max_w);
  }
  // Silence: 3 s without a byte always ends connected and recovering states.
  for (int k = 0; k < 30; ++k) {
    const LinkState before = client.link_state();
    now += 100000;
    client.service(now);
    check_sent(link, before, client.link_state(), max_v, max_w);
  }
  SAFEPATH_FUZZ_CHECK(client.link_state() != LinkState::connected && client.link_state() != LinkState::recovering);
  return 0;
}

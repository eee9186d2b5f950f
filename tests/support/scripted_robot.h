// A scripted P2OS robot at the far end of a memory link, for tests and
// fuzz harnesses: it sends what it is told and answers the handshake.
#pragma once

#include <cstdint>

#include "hal/p2os/packet.h"
#include "hal/p2os/sip.h"
#include "port_posix/serial/memory_serial.h"

namespace safepath::testing {

inline void robot_sends(posix::MemorySerialPair& link, hal::p2os::PacketWriter& w) {
  const std::uint8_t* p = w.finish();
  link.b_to_a->insert(link.b_to_a->end(), p, p + w.size());
}

inline void robot_sends_sip(posix::MemorySerialPair& link, const hal::p2os::Sip& sip) {
  hal::p2os::PacketWriter w(0);
  hal::p2os::encode_sip(sip, w);
  robot_sends(link, w);
}

// Echoes SYNC0, SYNC1 and SYNC2 (naming the robot `subclass`), then sends
// one SIP, calling tick(now) 100 ms after each; the client must have been
// told to connect.
template <typename Tick>
void answer_handshake(posix::MemorySerialPair& link, std::uint64_t& now, Tick tick, const char* subclass = "p2dx") {
  for (std::uint8_t step = 0; step < 3; ++step) {
    hal::p2os::PacketWriter echo(step);
    if (step == 2) echo.c_string("robot").c_string("Pioneer").c_string(subclass);
    robot_sends(link, echo);
    now += 100000;
    tick(now);
  }
  robot_sends_sip(link, hal::p2os::Sip{});
  now += 100000;
  tick(now);
}

}  // namespace safepath::testing

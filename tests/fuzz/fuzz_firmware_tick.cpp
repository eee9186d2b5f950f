// The whole firmware tick (P2OS client, sonar health, HIMM, planner,
// follower) fed SIPs whose every field comes from the fuzzer, correctly
// framed so they reach the navigator: the commanded speeds stay within the
// follower's limits, nothing is commanded while the link is down, and the
// navigator's state stays one of its own.
#include <deque>

#include "core/app/firmware_loop.h"
#include "core/nav/navigator.h"
#include "hal/p2os/client.h"
#include "port_posix/serial/memory_serial.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/support/scripted_robot.h"

using namespace safepath;
using namespace safepath::hal::p2os;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::FuzzInput in(data, size);
  posix::MemorySerialPair link;
  P2osClient client(link.a, kP2dx);
  app::FirmwareLoop<Navigator<32, 32>, P2osClient, P2osClient, P2osClient> loop(client);
  NavigatorConfig config;
  if (loop.configure(config) != ParamCheck::ok) __builtin_trap();
  loop.start(0, GridPose{0.55, 0.55, 0.0});
  loop.set_goal(Cell{1 + in.byte() % 30, 1 + in.byte() % 30});
  std::uint64_t now = 0;
  testing::answer_handshake(link, now, [&](std::uint64_t t) { (void)loop.tick(t); });
  Sip sip;
  int guard = 0;
  while (!in.empty() && ++guard < 80) {  // 8 s of robot time per input
    const std::uint8_t control = in.byte();
    if ((control & 0x0F) != 0x0F) {  // one SIP this tick (else: a missing one)
      sip.x_raw = static_cast<std::uint16_t>(sip.x_raw + static_cast<std::int8_t>(in.byte()));
      sip.y_raw = static_cast<std::uint16_t>(sip.y_raw + static_cast<std::int8_t>(in.byte()));
      sip.theta_raw = static_cast<std::int16_t>(sip.theta_raw + static_cast<std::int8_t>(in.byte()));
      sip.left_mm_s = static_cast<std::int16_t>(in.u16());
      sip.right_mm_s = static_cast<std::int16_t>(in.u16());
      sip.stall_bumpers = (control & 0x10) ? in.u16() : 0;
      sip.flags = 1;
      sip.reading_count = in.byte() % 9;
      for (std::size_t k = 0; k < sip.reading_count; ++k) {
        sip.readings[k].disc = static_cast<std::uint8_t>(in.byte() % 20);
        sip.readings[k].range_raw = in.u16();
      }
      testing::robot_sends_sip(link, sip);
    }
    now += 100000;
    const app::FirmwareTick t = loop.tick(now);
    SAFEPATH_FUZZ_CHECK(t.output.translation_mm_s >= 0 && t.output.translation_mm_s <= 250);
    SAFEPATH_FUZZ_CHECK(t.output.rotation_deg_s >= -60 && t.output.rotation_deg_s <= 60);
    if (!t.link_up) SAFEPATH_FUZZ_CHECK(t.output.translation_mm_s == 0 && t.output.rotation_deg_s == 0);
    SAFEPATH_FUZZ_CHECK(static_cast<int>(t.output.state) <= static_cast<int>(NavigatorState::fault));
    link.a_to_b->clear();
  }
  return 0;
}

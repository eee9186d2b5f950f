// The simulated Pioneer fed arbitrary client bytes (and reconnects) at
// arbitrary times: speeds stay within the robot's limits, the robot never
// moves while its motors are off or its link is closed, and what it sends
// is always well-framed.
#include <cmath>

#include "port_posix/maps/map_generators.h"
#include "port_posix/p2sim/robot_sim.h"
#include "tests/fuzz/fuzz_input.h"

using namespace safepath;
using namespace safepath::posix;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const GridMap world = rooms_map(60, 60, 58, 1, 1);
  fuzz::FuzzInput in(data, size);
  SimConfig config;
  config.answer_config = (in.byte() & 1) != 0;
  config.sonar_max_range_mm = 1000.0;  // shorter rays: the protocol, not the ray caster, is under test
  RobotSim sim(world, config, {3.0, 3.0, 0.0});
  std::uint64_t now = 0;
  hal::p2os::PacketParser parser;
  while (!in.empty()) {
    const std::uint8_t control = in.byte();
    if (control == 0xFF) {  // a new client
      sim.reset_link(now);
      SAFEPATH_FUZZ_CHECK(sim.outgoing().empty());
      continue;
    }
    const std::uint8_t* bytes = nullptr;
    const std::size_t n = in.take(control & 0x3F, bytes);
    sim.receive(bytes, n, now);
    const bool could_move = sim.link() == RobotSim::Link::open && sim.motors_enabled();
    const double x0 = sim.pose().x_m, y0 = sim.pose().y_m;
    now += 10000 * (1 + (control >> 6));
    sim.advance(now);
    SAFEPATH_FUZZ_CHECK(std::fabs(sim.speed_mm_s()) <= config.max_trans_mm_s + 1e-9);
    SAFEPATH_FUZZ_CHECK(std::fabs(sim.turn_rate_deg_s()) <= config.max_rot_deg_s + 1e-9);
    SAFEPATH_FUZZ_CHECK(std::isfinite(sim.pose().x_m) && std::isfinite(sim.pose().y_m));
    if (!could_move && sim.link() != RobotSim::Link::open) {
      // Closed (CLOSE stops it at once) or never opened: it must not move.
      SAFEPATH_FUZZ_CHECK(sim.pose().x_m == x0 && sim.pose().y_m == y0);
    }
    for (std::uint8_t b : sim.outgoing()) {
      const auto r = parser.feed(b, now);
      SAFEPATH_FUZZ_CHECK(r != hal::p2os::PacketParser::Result::bad_checksum &&
                          r != hal::p2os::PacketParser::Result::bad_count);
    }
    sim.outgoing().clear();
  }
  return 0;
}

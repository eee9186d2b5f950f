#include "port_posix/p2sim/sim_pump.h"

namespace safepath::posix {

hal::SerialResult feed_robot_sim(RobotSim& sim, hal::SerialPort& port, std::uint64_t now_us, int max_reads) {
  std::uint8_t buffer[4096];
  hal::SerialResult total;
  for (int reads = 0; reads < max_reads; ++reads) {
    const hal::SerialResult r = port.read(buffer, sizeof buffer);
    if (r.bytes > 0) sim.receive(buffer, r.bytes, now_us);
    total.bytes += r.bytes;
    if (r.status != hal::SerialStatus::ok) {
      total.status = r.status;
      break;
    }
    if (r.bytes == 0) break;
  }
  return total;
}

hal::SerialResult drain_robot_sim(RobotSim& sim, hal::SerialPort& port) {
  auto& out = sim.outgoing();
  hal::SerialResult total;
  while (total.bytes < out.size()) {
    const hal::SerialResult w = port.write(out.data() + total.bytes, out.size() - total.bytes);
    total.bytes += w.bytes;
    if (w.status != hal::SerialStatus::ok) {
      total.status = w.status;
      break;
    }
    if (w.bytes == 0) break;  // the port is full for now
  }
  out.erase(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(total.bytes));
  return total;
}

}  // namespace safepath::posix

// The simulated robot's end of a serial link, written once for every
// caller (the demo and campaign experiment, `safepath sim`, the recorder
// of the on-target golden data): what the client sent goes into the
// simulator (feed), the caller advances it (and may look at it), what it
// produced goes back (drain).
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/serial_port.h"
#include "port_posix/p2sim/robot_sim.h"

namespace safepath::posix {

// Hands everything the port holds now (at most max_reads reads) to the
// simulator as received at now_us. Returns the bytes fed and the first
// status that is not ok (else ok).
hal::SerialResult feed_robot_sim(RobotSim& sim, hal::SerialPort& port, std::uint64_t now_us, int max_reads = 16);

// Writes the simulator's outgoing bytes, as many as the port takes now;
// the rest stays queued for the next call. Returns the bytes sent and the
// first status that is not ok (else ok).
hal::SerialResult drain_robot_sim(RobotSim& sim, hal::SerialPort& port);

}  // namespace safepath::posix

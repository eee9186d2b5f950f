// The firmware wired for a POSIX host: the portable P2OS client over any
// serial port, feeding the navigator, in one 0.1 s tick. It runs the host's
// fast planner layout (Planner<W, H>); a microcontroller links the same
// loop, client and navigator with a compact layout (core/app/firmware_config.h),
// whose decisions the on-target tests replay.
#pragma once

#include <chrono>
#include <cstdint>

#include "core/app/firmware_loop.h"
#include "core/nav/navigator.h"
#include "hal/p2os/client.h"

namespace safepath::posix {

constexpr std::uint64_t kTickPeriodUs = app::kTickPeriodUs;

struct TickRecord {
  std::uint64_t time_us = 0;
  GridPose pose{};
  NavigatorOutput output{};
  hal::p2os::LinkState link = hal::p2os::LinkState::disconnected;
  double compute_us = 0.0;  // host time spent in this tick
};

// The freestanding firmware loop (core/app/firmware_loop.h) with host timing.
template <int W, int H>
class RobotFirmware {
 public:
  RobotFirmware(hal::SerialPort& port, const NavigatorConfig& config,
                const hal::p2os::RobotParams& robot = hal::p2os::kP2dx,
                hal::p2os::RobotMatch match = hal::p2os::RobotMatch::same_subclass)
      : client_(port, robot, match), loop_(client_) {
    check_ = loop_.configure(config);
  }
  ParamCheck params_check() const { return check_; }

  void start(std::uint64_t now_us, const GridPose& origin) { loop_.start(now_us, origin); }
  void set_goal(Cell goal) { loop_.set_goal(goal); }
  void shutdown(std::uint64_t now_us) { loop_.shutdown(now_us); }

  TickRecord tick(std::uint64_t now_us) {
    const auto t0 = std::chrono::steady_clock::now();
    const app::FirmwareTick tick = loop_.tick(now_us);
    TickRecord record;
    record.time_us = now_us;
    record.output = tick.output;
    record.pose = loop_.navigator().pose();
    record.link = client_.link_state();
    record.compute_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    return record;
  }

  const Navigator<W, H>& navigator() const { return loop_.navigator(); }
  const hal::p2os::P2osClient& client() const { return client_; }

 private:
  hal::p2os::P2osClient client_;
  app::FirmwareLoop<Navigator<W, H>, hal::p2os::P2osClient, hal::p2os::P2osClient, hal::p2os::P2osClient> loop_;
  ParamCheck check_ = ParamCheck::ok;
};

}  // namespace safepath::posix

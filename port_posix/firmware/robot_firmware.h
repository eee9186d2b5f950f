// The firmware wired for a POSIX host: the portable P2OS client over any
// serial port, feeding the navigator, in one 0.1 s tick. The same objects,
// placed statically, are what a microcontroller build links.
#pragma once

#include <chrono>
#include <cstdint>

#include "core/navigator.h"
#include "hal/p2os/client.h"
#include "hal/p2os/robot_params.h"

namespace safepath::posix {

constexpr std::uint64_t kTickPeriodUs = 100000;  // the paper's 0.1 s decision period

struct TickRecord {
  std::uint64_t time_us = 0;
  GridPose pose{};
  NavigatorOutput output{};
  hal::p2os::LinkState link = hal::p2os::LinkState::disconnected;
  double compute_us = 0.0;  // host time spent in this tick
};

template <int W, int H>
class RobotFirmware {
 public:
  RobotFirmware(hal::SerialPort& port, const NavigatorConfig& config)
      : client_(port, hal::p2os::kP2dx) {
    check_ = navigator_.configure(config);
  }
  ParamCheck params_check() const { return check_; }

  void start(std::uint64_t now_us, const GridPose& origin) {
    navigator_.set_origin(origin);
    client_.connect(now_us);
  }
  void set_goal(Cell goal) { navigator_.set_goal(goal); }
  void shutdown(std::uint64_t now_us) {
    (void)client_.stop();
    client_.tick(now_us);
    client_.close(now_us);
  }

  TickRecord tick(std::uint64_t now_us) {
    const auto t0 = std::chrono::steady_clock::now();
    client_.tick(now_us);
    hal::SonarReading readings[Navigator<W, H>::kMaxReadingsPerTick];
    std::size_t count = 0;
    (void)client_.take_readings(readings, Navigator<W, H>::kMaxReadingsPerTick, count);
    NavigatorInput in;
    in.now_us = now_us;
    in.link_up = client_.link_state() == hal::p2os::LinkState::connected;
    in.drive = client_.state();
    in.readings = readings;
    in.reading_count = count;
    in.mounts = hal::p2os::kP2dx.sonar;
    in.mount_count = hal::p2os::kP2dx.sonar_count;
    TickRecord record;
    record.time_us = now_us;
    record.output = navigator_.tick(in);
    record.pose = navigator_.pose();
    record.link = client_.link_state();
    if (in.link_up) (void)client_.set_velocity(record.output.translation_mm_s, record.output.rotation_deg_s);
    client_.tick(now_us);  // send the command now, not one period later
    record.compute_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    return record;
  }

  const Navigator<W, H>& navigator() const { return navigator_; }
  const hal::p2os::P2osClient& client() const { return client_; }

 private:
  hal::p2os::P2osClient client_;
  Navigator<W, H> navigator_;
  ParamCheck check_ = ParamCheck::ok;
};

}  // namespace safepath::posix

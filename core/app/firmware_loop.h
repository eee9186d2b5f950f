// One 0.1 s control tick of the robot firmware: the P2OS client reads the
// robot's bytes, the navigator senses, maps, plans and decides, and the
// client sends the command the same tick. Freestanding, no clock of its
// own (the caller passes the time and measures the tick), so the same
// object runs on a microcontroller, in the POSIX port and in the on-target
// tests that replay recorded robot bytes.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/nav/navigator.h"
#include "hal/p2os/client.h"
#include "hal/p2os/robot_params.h"

namespace safepath::app {

constexpr std::uint64_t kTickPeriodUs = 100000;  // the paper's 0.1 s decision period

struct FirmwareTick {
  NavigatorOutput output{};
  hal::p2os::LinkState link = hal::p2os::LinkState::disconnected;
  bool link_up = false;            // the navigator saw a connected robot this tick
  DriveState drive{};              // what the client decoded from the robot
  SonarReading readings[32] = {};  // the readings handed to the navigator
  std::size_t reading_count = 0;
};

template <int W, int H, typename PlannerT = Planner<W, H>>
class FirmwareLoop {
 public:
  using NavigatorType = Navigator<W, H, PlannerT>;
  static_assert(NavigatorType::kMaxReadingsPerTick <= 32, "FirmwareTick holds 32 readings");

  FirmwareLoop(hal::SerialPort& port, const hal::p2os::RobotParams& robot = hal::p2os::kP2dx,
               hal::p2os::RobotMatch match = hal::p2os::RobotMatch::same_subclass)
      : client_(port, robot, match), robot_(robot) {}

  ParamCheck configure(const NavigatorConfig& config) { return navigator_.configure(config); }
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

  FirmwareTick tick(std::uint64_t now_us) {
    FirmwareTick result;
    client_.tick(now_us);
    (void)client_.take_readings(result.readings, NavigatorType::kMaxReadingsPerTick, result.reading_count);
    NavigatorInput in;
    in.now_us = now_us;
    // Only a connected client drives: link_lost and recovering send stops
    // of their own, and the navigator commands nothing until it is back.
    in.link_up = client_.link_state() == hal::p2os::LinkState::connected;
    in.drive = client_.state();
    in.readings = result.readings;
    in.reading_count = result.reading_count;
    in.mounts = robot_.sonar;
    in.mount_count = robot_.sonar_count;
    result.link_up = in.link_up;
    result.drive = in.drive;
    result.output = navigator_.tick(in);
    result.link = client_.link_state();
    if (in.link_up) (void)client_.set_velocity(result.output.translation_mm_s, result.output.rotation_deg_s);
    client_.tick(now_us);  // send the command now, not one period later
    return result;
  }

  const NavigatorType& navigator() const { return navigator_; }
  const hal::p2os::P2osClient& client() const { return client_; }

 private:
  hal::p2os::P2osClient client_;
  const hal::p2os::RobotParams& robot_;
  NavigatorType navigator_;
};

}  // namespace safepath::app

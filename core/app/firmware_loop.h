// One 0.1 s control tick of the robot firmware: the robot link takes what
// the robot sent, the navigator senses, maps, plans and decides, and the
// command goes out the same tick. The loop knows the robot only through
// hal::RobotLink, hal::Sonar and hal::Drive (the P2OS client is one
// implementation; a robot with its own sonar driver and motor controller
// is another), and has no clock of its own: the caller passes the time and
// measures the tick. So the same object runs on a microcontroller, in the
// POSIX port and in the on-target tests that replay recorded robot bytes.
//
// The device types are template parameters so that a final implementation
// is called directly (no virtual call in the tick); the defaults, the
// interfaces themselves, take any implementation at run time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "core/nav/navigator.h"
#include "hal/drive.h"
#include "hal/robot_link.h"
#include "hal/sonar.h"

namespace safepath::app {

constexpr std::uint64_t kTickPeriodUs = 100000;  // the paper's 0.1 s decision period
constexpr std::size_t kMaxSonarDiscs = 32;

struct FirmwareTick {
  NavigatorOutput output{};
  bool link_up = false;                        // the robot was ready to be driven this tick
  DriveState drive{};                          // what the drive reported
  SonarReading readings[kMaxSonarDiscs] = {};  // the readings handed to the navigator
  std::size_t reading_count = 0;
};

template <typename NavigatorT, typename LinkT = hal::RobotLink, typename SonarT = hal::Sonar,
          typename DriveT = hal::Drive>
class FirmwareLoop {
 public:
  using NavigatorType = NavigatorT;
  static_assert(std::is_base_of<hal::RobotLink, LinkT>::value, "LinkT implements hal::RobotLink");
  static_assert(std::is_base_of<hal::Sonar, SonarT>::value, "SonarT implements hal::Sonar");
  static_assert(std::is_base_of<hal::Drive, DriveT>::value, "DriveT implements hal::Drive");
  static_assert(NavigatorType::kMaxReadingsPerTick <= kMaxSonarDiscs, "FirmwareTick holds kMaxSonarDiscs readings");

  FirmwareLoop(LinkT& link, SonarT& sonar, DriveT& drive) : link_(link), sonar_(sonar), drive_(drive) {}
  // One device that is the link, the sonar and the drive (the P2OS client).
  template <typename Robot>
  explicit FirmwareLoop(Robot& robot) : FirmwareLoop(robot, robot, robot) {}

  ParamCheck configure(const NavigatorConfig& config) { return navigator_.configure(config); }
  // Takes the sonar geometry (at most kMaxSonarDiscs discs) and opens the link.
  void start(std::uint64_t now_us, const GridPose& origin) {
    const std::size_t discs = sonar_.disc_count();
    mount_count_ = discs < kMaxSonarDiscs ? discs : kMaxSonarDiscs;
    mounts_ = sonar_.mounts();
    navigator_.set_origin(origin);
    link_.open(now_us);
  }
  void set_goal(Cell goal) { navigator_.set_goal(goal); }
  void shutdown(std::uint64_t now_us) {
    (void)drive_.stop();
    link_.service(now_us);
    link_.close(now_us);
  }

  FirmwareTick tick(std::uint64_t now_us) { return tick(now_us, NoTickObserver{}); }
  // The same, calling observe(TickPhase) as each part of the tick ends
  // (navigator.h, TickPhase).
  template <typename TickObserver>
  FirmwareTick tick(std::uint64_t now_us, TickObserver&& observe) {
    FirmwareTick result;
    link_.service(now_us);
    (void)sonar_.take_readings(result.readings, NavigatorType::kMaxReadingsPerTick, result.reading_count);
    NavigatorInput in;
    in.now_us = now_us;
    // Only a ready link drives: while it is not, the implementation keeps
    // the robot stopped and the navigator commands nothing.
    in.link_up = link_.ready();
    in.drive = drive_.state();
    in.readings = result.readings;
    in.reading_count = result.reading_count;
    in.mounts = mounts_;
    in.mount_count = mount_count_;
    result.link_up = in.link_up;
    result.drive = in.drive;
    observe(TickPhase::link_in);
    result.output = navigator_.tick(in, observe);
    if (in.link_up) (void)drive_.set_velocity(result.output.translation_mm_s, result.output.rotation_deg_s);
    observe(TickPhase::decide);
    link_.service(now_us);  // send the command now, not one period later
    observe(TickPhase::link_out);
    return result;
  }

  const NavigatorType& navigator() const { return navigator_; }

 private:
  LinkT& link_;
  SonarT& sonar_;
  DriveT& drive_;
  const SonarMount* mounts_ = nullptr;
  std::size_t mount_count_ = 0;
  NavigatorType navigator_;
};

}  // namespace safepath::app

// The firmware loop on a robot that is not a Pioneer: a directly wired
// robot whose link, sonar ring and motor controller are three separate
// objects behind hal::RobotLink, hal::Sonar and hal::Drive, called through
// the interfaces (the loop's default template arguments). It proves the
// seam: nothing in the loop needs P2OS.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/app/firmware_loop.h"
#include "core/nav/grid_pose.h"
#include "core/nav/navigator.h"
#include "tests/support/catch.h"

namespace {

using namespace safepath;

constexpr double kCellM = 0.1;

// A 4 m x 3 m room with a wall across it and a 1 m gap at its lower end.
struct WiredWorld {
  std::vector<std::string> rows;
  GridPose origin{0.55, 0.55, 0.0};  // map pose where odometry reads (0, 0, 0)
  Pose odometry{};                   // the truth, in the odometry frame
  double translation_mm_s = 0.0;
  double rotation_deg_s = 0.0;
  std::uint64_t time_us = 0;
  bool started = false;
  bool wheels_stuck = false;  // the wheels turn on the spot but the robot does not move

  // boxed: no wall across, but a closed box around cells 27..35, 16..24.
  explicit WiredWorld(bool boxed = false) {
    for (int y = 0; y < 30; ++y) {
      std::string row(40, '.');
      for (int x = 0; x < 40; ++x) {
        const bool border = x == 0 || y == 0 || x == 39 || y == 29;
        const bool wall = !boxed && x == 20 && y < 19;
        const bool box_side = (x == 26 || x == 36) && y >= 15 && y <= 25;
        const bool box_end = (y == 15 || y == 25) && x >= 26 && x <= 36;
        const bool box = boxed && (box_side || box_end);
        if (border || wall || box) row[static_cast<std::size_t>(x)] = '#';
      }
      rows.push_back(row);
    }
  }
  bool blocked(double x_m, double y_m) const {
    const int x = static_cast<int>(std::floor(x_m / kCellM));
    const int y = static_cast<int>(std::floor(y_m / kCellM));
    if (x < 0 || y < 0 || x >= 40 || y >= 30) return true;
    return rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] == '#';
  }
  GridPose pose() const { return from_odometry(origin, odometry.x_mm, odometry.y_mm, odometry.theta_deg); }
  void advance(std::uint64_t now_us) {
    if (started && now_us > time_us && !wheels_stuck) {
      const double dt_s = static_cast<double>(now_us - time_us) * 1e-6;
      const double theta = odometry.theta_deg * kPiValue / 180.0;
      odometry.x_mm += translation_mm_s * dt_s * std::cos(theta);
      odometry.y_mm += translation_mm_s * dt_s * std::sin(theta);
      odometry.theta_deg += rotation_deg_s * dt_s;
    }
    started = true;
    time_us = now_us;
  }
  // Disc edge to the nearest obstacle cell, in metres.
  double clearance_m(double radius_m) const {
    const GridPose p = pose();
    double best = 1e9;
    for (int y = 0; y < 30; ++y) {
      for (int x = 0; x < 40; ++x) {
        if (rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] != '#') continue;
        const double dx = std::max({x * kCellM - p.x_m, 0.0, p.x_m - (x + 1) * kCellM});
        const double dy = std::max({y * kCellM - p.y_m, 0.0, p.y_m - (y + 1) * kCellM});
        best = std::min(best, std::hypot(dx, dy) - radius_m);
      }
    }
    return best;
  }
};

class WiredLink final : public hal::RobotLink {
 public:
  explicit WiredLink(WiredWorld& world) : world_(world) {}
  void open(std::uint64_t now_us) override {
    opened_ = true;
    ready_at_us_ = now_us + 300000;  // the motor driver's power-up
  }
  void service(std::uint64_t now_us) override {
    ++services;
    world_.advance(now_us);
    ready_ = opened_ && now_us >= ready_at_us_;
  }
  bool ready() const override { return ready_; }
  void close(std::uint64_t) override {
    opened_ = ready_ = false;
    closed = true;
  }
  int services = 0;
  bool closed = false;

 private:
  WiredWorld& world_;
  bool opened_ = false;
  bool ready_ = false;
  std::uint64_t ready_at_us_ = 0;
};

// Twelve discs around a 0.2 m ring (not a Pioneer's sixteen), one reading
// each per call, cast against the world.
class WiredSonar final : public hal::Sonar {
 public:
  explicit WiredSonar(const WiredWorld& world) : world_(world) {
    for (std::size_t disc = 0; disc < kDiscs; ++disc) {
      const double heading_deg = -150.0 + 300.0 * static_cast<double>(disc) / (kDiscs - 1);
      const double a = heading_deg * kPiValue / 180.0;
      mounts_[disc] = SonarMount{static_cast<std::int16_t>(std::lround(200.0 * std::cos(a))),
                                 static_cast<std::int16_t>(std::lround(200.0 * std::sin(a))),
                                 static_cast<std::int16_t>(heading_deg)};
    }
  }
  hal::SonarStatus take_readings(SonarReading* out, std::size_t capacity, std::size_t& count) override {
    const GridPose p = world_.pose();
    count = 0;
    for (std::size_t d = 0; d < kDiscs && count < capacity; ++d) {
      const SonarMount m = mounts_[d];
      const GridPose sensor =
          from_odometry(p, m.x_mm, m.y_mm, static_cast<double>(m.heading_deg));  // the disc's pose in the map
      double range_m = 0.0;
      while (range_m < 5.0 && !world_.blocked(sensor.x_m + range_m * std::cos(sensor.heading_rad),
                                              sensor.y_m + range_m * std::sin(sensor.heading_rad))) {
        range_m += 0.01;
      }
      out[count++] = SonarReading{static_cast<std::uint8_t>(d),
                                  static_cast<std::uint16_t>(std::lround(range_m * 1000.0)), world_.time_us, true};
    }
    return hal::SonarStatus::ok;
  }
  std::size_t disc_count() const override { return kDiscs; }
  const SonarMount* mounts() const override {
    ++mount_calls;
    return mounts_;
  }
  static constexpr std::size_t kDiscs = 12;
  mutable int mount_calls = 0;

 private:
  const WiredWorld& world_;
  SonarMount mounts_[kDiscs] = {};
};

class WiredDrive final : public hal::Drive {
 public:
  WiredDrive(WiredWorld& world, const WiredLink& link) : world_(world), link_(link) {}
  hal::DriveStatus set_velocity(std::int16_t translation_mm_s, std::int16_t rotation_deg_s) override {
    if (!link_.ready()) {
      ++commands_while_not_ready;
      return hal::DriveStatus::not_connected;
    }
    world_.translation_mm_s = translation_mm_s;
    world_.rotation_deg_s = rotation_deg_s;
    return hal::DriveStatus::ok;
  }
  hal::DriveStatus stop() override {
    world_.translation_mm_s = world_.rotation_deg_s = 0.0;
    return hal::DriveStatus::ok;
  }
  DriveState state() const override {
    DriveState s;
    s.odometry = world_.odometry;
    s.motors_enabled = link_.ready();
    s.time_us = world_.time_us;
    return s;
  }
  int commands_while_not_ready = 0;

 private:
  WiredWorld& world_;
  const WiredLink& link_;
};

}  // namespace

TEST_CASE("Firmware loop drives a directly wired robot through the HAL interfaces", "[app][loop]") {
  WiredWorld world;
  WiredLink link(world);
  WiredSonar sonar(world);
  WiredDrive drive(world, link);
  app::FirmwareLoop<Navigator<40, 30>> loop(link, sonar, drive);  // hal::RobotLink&, hal::Sonar&, hal::Drive&
  NavigatorConfig config;
  REQUIRE(loop.configure(config) == ParamCheck::ok);
  loop.start(0, world.origin);
  CHECK(sonar.mount_calls == 1);  // the geometry is taken once, at start
  loop.set_goal(Cell{34, 24});    // beyond the wall, through the gap

  const double radius_m = config.robot_radius_mm * 1e-3;
  double closest_m = 1e9;
  NavigatorState end = NavigatorState::navigating;
  std::uint64_t now_us = 0;
  bool drove_before_ready = false;
  for (int tick = 1; tick <= 1500 && end == NavigatorState::navigating; ++tick) {
    now_us = static_cast<std::uint64_t>(tick) * app::kTickPeriodUs;
    const app::FirmwareTick t = loop.tick(now_us);
    if (now_us < 300000) {
      CHECK_FALSE(t.link_up);
      drove_before_ready = drove_before_ready || t.output.translation_mm_s != 0 || t.output.rotation_deg_s != 0;
    } else {
      REQUIRE(t.link_up);
      REQUIRE(t.reading_count == WiredSonar::kDiscs);
      end = t.output.state;
    }
    closest_m = std::min(closest_m, world.clearance_m(radius_m));
  }
  CHECK_FALSE(drove_before_ready);
  CHECK(drive.commands_while_not_ready == 0);
  CHECK(end == NavigatorState::arrived);
  const GridPose at = world.pose();
  CHECK(std::hypot(at.x_m - 3.45, at.y_m - 2.45) < 0.3);
  CHECK(closest_m > 0.0);         // never a contact
  CHECK(link.services >= 2 * 3);  // before and after each decision

  loop.shutdown(now_us + app::kTickPeriodUs);
  CHECK(link.closed);
  CHECK(world.translation_mm_s == 0.0);
}

// The patience durations are times, not tick counts: at 50 ms and 120 ms
// periods the robot gives up on a goal inside a closed box after as long
// as at 100 ms (twice and 0.83 times the ticks).
TEST_CASE("Firmware loop: giving up takes the same time at any control period", "[app][loop]") {
  // The patience rules count time, not ticks. With the wheels stuck the
  // robot sees the same scene at every period, so only the rules' timing
  // can differ; a driving robot explores a different route at each period
  // (tens of seconds apart), so there it only has to end.
  for (const bool stuck : {true, false}) {
    double gave_up_s[3] = {0.0, 0.0, 0.0};
    const std::uint64_t periods_us[3] = {100000, 50000, 120000};
    for (int run = 0; run < 3; ++run) {
      WiredWorld world(true);
      world.wheels_stuck = stuck;
      WiredLink link(world);
      WiredSonar sonar(world);
      WiredDrive drive(world, link);
      app::FirmwareLoop<Navigator<40, 30>> loop(link, sonar, drive);
      NavigatorConfig config;
      REQUIRE(loop.configure(config) == ParamCheck::ok);
      loop.start(0, world.origin);
      loop.set_goal(Cell{31, 20});
      const double radius_m = config.robot_radius_mm * 1e-3;
      NavigatorState end = NavigatorState::navigating;
      std::uint64_t now_us = 0;
      while (end == NavigatorState::navigating && now_us < 300000000) {
        now_us += periods_us[run];
        const app::FirmwareTick t = loop.tick(now_us);
        if (t.link_up) end = t.output.state;
        REQUIRE(world.clearance_m(radius_m) > 0.0);
      }
      INFO("wheels stuck " << stuck << ", period " << periods_us[run] << " us");
      REQUIRE(end == NavigatorState::no_path);
      gave_up_s[run] = static_cast<double>(now_us) * 1e-6;
    }
    INFO("wheels stuck " << stuck << ": gave up after " << gave_up_s[0] << " s at 100 ms, " << gave_up_s[1]
                         << " s at 50 ms, " << gave_up_s[2] << " s at 120 ms");
    if (stuck) {
      CHECK(gave_up_s[1] == Approx(gave_up_s[0]).margin(0.5));
      CHECK(gave_up_s[2] == Approx(gave_up_s[0]).margin(0.5));
    }
  }
}

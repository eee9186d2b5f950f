// A simulated Pioneer 2-DX: the P2OS server side of the serial protocol
// (handshake with the quirks of real clients, commands, SIPs every 100 ms,
// the 2 s watchdog) over a differential-drive robot in a grid world with
// 16 ray-cast sonar discs. Transport-free: bytes in, bytes out, time passed
// in, so the same simulator serves a pty, a TCP socket or a test.
// Protocol facts: README, "The P2OS link".
#pragma once

#include <cstdint>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include "core/nav/grid_pose.h"
#include "hal/p2os/packet.h"
#include "hal/p2os/robot_params.h"
#include "hal/p2os/sip.h"
#include "port_posix/maps/grid_map.h"

namespace safepath::posix {

// Faults of real sonar, each a fraction of readings (none by default).
struct SonarFaults {
  double spurious_short_rate = 0.0;  // an echo from nothing, 0.2-1.0 m
  double lost_rate = 0.0;            // no echo at all (the reading is the maximum range)
  double crosstalk_rate = 0.0;       // the echo of a neighbouring disc's beam
  bool any() const { return spurious_short_rate > 0 || lost_rate > 0 || crosstalk_rate > 0; }
  // --sonar-faults: 3% spurious short, 3% lost, 2% crosstalk.
  static SonarFaults harsh() { return SonarFaults{0.03, 0.03, 0.02}; }
};

struct SimConfig {
  double resolution_m = 0.1;          // metres per map cell
  bool answer_config = false;         // reply to CONFIG #18 (ARIA carries on without)
  std::string name = "safepath-sim";  // SYNC2 name; the class is Pioneer
  const hal::p2os::RobotParams* robot = &hal::p2os::kP2dx;
  double sonar_noise_mm = 10.0;  // uniform noise on each range
  double sonar_max_range_mm = 5000.0;
  double sonar_beam_deg = 30.0;
  std::uint64_t sip_period_us = 100000;
  std::uint64_t sonar_period_us = 40000;  // one disc per array
  std::uint64_t watchdog_us = 2000000;
  double trans_accel_mm_s2 = 300.0;
  double trans_decel_mm_s2 = 300.0;
  double rot_accel_deg_s2 = 100.0;
  double max_trans_mm_s = 2200.0;
  double max_rot_deg_s = 500.0;
  std::uint32_t seed = 1;
  SonarFaults sonar_faults{};
  int stuck_disc = -1;  // a broken transducer for tests: this disc always reads stuck_range_mm
  double stuck_range_mm = 0.0;
};

// Ground truth, in the world frame (core/nav/grid_pose.h): metres, X east
// (map column), Y north, theta counter-clockwise from east;
// world_to_map(pose, height * resolution) is the map pose.
using TruePose = WorldPose;

struct NearestObstacle {
  double distance_m = 0.0;  // 2.0 when nothing is within 2 m
  double x_m = 0.0;
  double y_m = 0.0;
  // The obstacle cell it lies on (column, row from the top; outside the
  // world for its border): a corner point is shared by four cells.
  int cell_x = -1;
  int cell_y = -1;
};

class RobotSim {
 public:
  enum class Link : unsigned char { waiting, open };

  RobotSim(const GridMap& world, const SimConfig& config, TruePose start);

  // Bytes from the client, received at now_us.
  void receive(const std::uint8_t* data, std::size_t size, std::uint64_t now_us);
  // Runs the robot up to now_us (physics in 10 ms steps, sonar, SIPs).
  void advance(std::uint64_t now_us);
  // Bytes for the client produced so far; the caller sends and clears them.
  std::vector<std::uint8_t>& outgoing() { return out_; }
  // A new client at now_us: back to the wait state with nothing of the
  // previous connection left (half-parsed packet, unsent bytes, commanded
  // motion, motors, limits); the robot stays where it is, standing, and
  // the simulation clock continues from now_us (each connection may bring
  // its own clock).
  void reset_link(std::uint64_t now_us = 0);

  Link link() const { return link_; }
  bool close_requested() const { return close_requested_; }  // CLOSE seen (a TCP server hangs up)
  const TruePose& pose() const { return pose_; }
  double speed_mm_s() const { return v_mm_s_; }
  double turn_rate_deg_s() const { return w_deg_s_; }
  // Heading in the odometry frame (since the last SETO), degrees in (-180, 180].
  double odometry_heading_deg() const;
  // Distance from the odometry origin (since the last SETO), mm.
  double odometry_distance_mm() const;
  std::uint64_t sim_time_us() const { return sim_time_us_; }
  // Time of the first SIP sent in this connection (0: none yet).
  std::uint64_t first_sip_us() const { return first_sip_us_; }
  std::uint32_t contacts() const { return contacts_; }  // moves stopped by an obstacle
  std::uint32_t watchdog_trips() const { return watchdog_trips_; }
  bool motors_enabled() const { return motors_enabled_; }
  // Clearance of the robot's disc to the nearest obstacle cell edge (m).
  double clearance_m() const;
  // The true world's obstacle point nearest the robot's centre (searched
  // within 2 m; the world's edge counts): distance and point, simulator frame.
  NearestObstacle nearest_obstacle() const;
  const std::vector<std::uint8_t>& commands_seen() const { return commands_seen_; }

 private:
  void handle(const hal::p2os::Packet& p, std::uint64_t now_us);
  void handle_waiting(const hal::p2os::Packet& p);
  void handle_open(const hal::p2os::Packet& p, std::uint64_t now_us);
  void physics_step(double dt_s);
  void steer(double dt_s, double& target_v, double& target_w) const;
  void stop_targets();
  void fire_sonar(std::uint64_t now_us);
  void send_sip();
  void send(hal::p2os::PacketWriter& w);
  bool collides(double x_m, double y_m) const;
  double cast_ray(double x_m, double y_m, double heading_rad, double off_axis_rad) const;
  double beam_range_m(std::size_t disc) const;
  bool blocked_at(double x_m, double y_m) const;

  const GridMap& world_;
  SimConfig config_;
  hal::p2os::PacketParser parser_;
  std::vector<std::uint8_t> out_;
  Link link_ = Link::waiting;
  int sync_stage_ = 0;  // SYNC steps answered in the wait state
  bool close_requested_ = false;
  TruePose pose_;
  TruePose odometry_origin_;  // SETO resets the encoders here
  double v_mm_s_ = 0.0;
  double w_deg_s_ = 0.0;
  double target_v_mm_s_ = 0.0;
  double target_w_deg_s_ = 0.0;
  // P2OS position modes: MOVE drives a distance, HEAD/DHEAD/DCHEAD turn to
  // a heading; VEL, RVEL, VEL2 and the stops return to velocity mode.
  bool moving_to_distance_ = false;
  double move_remaining_mm_ = 0.0;  // signed, along the heading
  bool turning_to_heading_ = false;
  double heading_setpoint_rad_ = 0.0;  // world frame
  double max_v_mm_s_ = 0.0;
  double max_w_deg_s_ = 0.0;
  double trans_accel_ = 0.0;
  double trans_decel_ = 0.0;
  double rot_accel_ = 0.0;
  bool motors_enabled_ = false;
  bool sonar_on_ = true;
  bool watchdog_stopped_ = false;
  bool stalled_ = false;
  std::uint16_t bumpers_ = 0;
  std::uint64_t last_command_us_ = 0;
  std::uint64_t sim_time_us_ = 0;
  std::uint64_t next_sip_us_ = 0;
  std::uint64_t next_sonar_us_ = 0;
  std::uint64_t first_sip_us_ = 0;
  int sonar_index_ = 0;  // position in each array's firing order
  std::uint32_t contacts_ = 0;
  std::uint32_t watchdog_trips_ = 0;
  std::vector<hal::p2os::SipSonarReading> pending_readings_;
  std::vector<std::uint8_t> commands_seen_;
  std::mt19937 rng_;
};

}  // namespace safepath::posix

// The connection to the robot's low-level controller (a serial protocol, a
// bus, or nothing for directly wired devices): opened once, serviced once
// per control tick with the time, closed at the end. Sonar and Drive say
// what the robot senses and does; this says whether it can be driven.
#pragma once

#include <cstdint>

namespace safepath::hal {

class RobotLink {
 public:
  RobotLink() = default;
  RobotLink(const RobotLink&) = delete;
  RobotLink& operator=(const RobotLink&) = delete;

  // Starts connecting (a handshake, enabling the motor driver).
  virtual void open(std::uint64_t now_us) = 0;
  // One tick of I/O at now_us: takes what the robot sent, sends what was
  // commanded since. Called before and after the navigator's decision.
  virtual void service(std::uint64_t now_us) = 0;
  // The robot answers and takes velocity commands. While false the loop
  // commands nothing; the implementation keeps the robot stopped.
  virtual bool ready() const = 0;
  // Stops the robot and releases the link.
  virtual void close(std::uint64_t now_us) = 0;

 protected:
  // Not virtual: implementations are never deleted through the interface,
  // and a virtual destructor would make every image link operator delete.
  ~RobotLink() = default;
};

}  // namespace safepath::hal

// A hal::SerialPort that opens its device (a serial port, a pty or a TCP
// address) again when the other end goes away, with back-off: the P2OS
// client sees a closed port once, then a quiet one until the new
// connection carries its handshake.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "hal/clock.h"
#include "port_posix/serial/fd_serial.h"

namespace safepath::posix {

class ReopeningPort final : public hal::SerialPort {
 public:
  using Opener = std::function<OpenResult()>;
  static constexpr std::uint64_t kFirstBackoffUs = 500000;
  static constexpr std::uint64_t kMaxBackoffUs = 5000000;

  // `first` is the connection already open (its fd, or -1 to open at once).
  ReopeningPort(Opener opener, hal::Clock& clock, OpenResult first);

  hal::SerialResult read(std::uint8_t* buffer, std::size_t capacity) override;
  hal::SerialResult write(const std::uint8_t* data, std::size_t size) override;

  std::uint32_t reopens() const { return reopens_; }
  const std::string& last_error() const { return last_error_; }

 private:
  // Returns the status to report for a dead port: closed once, then ok.
  hal::SerialResult lost(hal::SerialResult r);
  void try_reopen();

  Opener opener_;
  hal::Clock& clock_;
  std::unique_ptr<FdSerialPort> port_;
  std::uint64_t next_try_us_ = 0;
  std::uint64_t backoff_us_ = kFirstBackoffUs;
  std::uint32_t reopens_ = 0;
  bool reported_ = false;
  std::string last_error_;
};

}  // namespace safepath::posix

// hal::SerialPort over a POSIX file descriptor (a tty, a pseudo-terminal or
// a TCP socket), non-blocking, plus the ways to open one.
#pragma once

#include <string>

#include "hal/serial_port.h"

namespace safepath::posix {

class FdSerialPort final : public hal::SerialPort {
 public:
  explicit FdSerialPort(int fd);
  ~FdSerialPort();
  FdSerialPort(FdSerialPort&& other) noexcept : fd_(other.fd_), is_tty_(other.is_tty_) { other.fd_ = -1; }

  hal::SerialResult read(std::uint8_t* buffer, std::size_t capacity) override;
  hal::SerialResult write(const std::uint8_t* data, std::size_t size) override;
  int fd() const { return fd_; }

 private:
  int fd_;
  bool is_tty_ = false;
};

struct OpenResult {
  int fd = -1;
  std::string error;  // one line
  std::string path;   // the slave path of a pty
};

// A real serial device: raw, 8N1, no flow control, at `baud` (9600, 19200,
// 38400, 57600 or 115200).
OpenResult open_serial_device(const std::string& path, int baud);
// A pseudo-terminal pair: returns the master fd and the slave's path.
OpenResult open_pty_master();
// A TCP client connection (MobileSim-style robots on port 8101).
OpenResult connect_tcp(const std::string& host, int port);
// A listening TCP socket bound to host:port.
OpenResult listen_tcp(const std::string& host, int port);

}  // namespace safepath::posix

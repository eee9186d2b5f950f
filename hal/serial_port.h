// A byte stream to the robot (UART, pseudo-terminal or TCP socket), used
// non-blocking from the fixed-period loop.
#pragma once

#include <cstddef>
#include <cstdint>

namespace safepath::hal {

enum class SerialStatus : unsigned char {
  ok,
  closed,  // the other end went away
  error,   // an I/O error; the port is unusable
};

struct SerialResult {
  SerialStatus status = SerialStatus::ok;
  std::size_t bytes = 0;  // bytes read or written (may be fewer than asked)
};

class SerialPort {
 public:
  SerialPort() = default;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Reads what is available now, at most `capacity` bytes; never blocks.
  [[nodiscard]] virtual SerialResult read(std::uint8_t* buffer, std::size_t capacity) = 0;
  // Queues up to `size` bytes; never blocks.
  [[nodiscard]] virtual SerialResult write(const std::uint8_t* data, std::size_t size) = 0;

 protected:
  // Not virtual: implementations are never deleted through the interface,
  // and a virtual destructor would make every image link operator delete.
  ~SerialPort() = default;
};

}  // namespace safepath::hal

#include "port_posix/serial/fd_serial.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <pty.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace safepath::posix {
namespace {

OpenResult fail(const std::string& what) {
  OpenResult r;
  r.error = what + ": " + std::strerror(errno);
  return r;
}

bool set_nonblocking(int fd) {
  const int flags = fcntl(fd, F_GETFL, 0);
  return flags >= 0 && fcntl(fd, F_SETFL, flags | O_NONBLOCK) == 0;
}

bool make_raw(int fd, speed_t speed) {
  termios t{};
  if (tcgetattr(fd, &t) != 0) return false;
  cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  t.c_cflag = (t.c_cflag & ~static_cast<tcflag_t>(CSIZE)) | CS8;
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  if (cfsetispeed(&t, speed) != 0 || cfsetospeed(&t, speed) != 0) return false;
  return tcsetattr(fd, TCSANOW, &t) == 0;
}

}  // namespace

FdSerialPort::FdSerialPort(int fd) : fd_(fd), is_tty_(fd >= 0 && ::isatty(fd) == 1) {}

FdSerialPort::~FdSerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

hal::SerialResult FdSerialPort::read(std::uint8_t* buffer, std::size_t capacity) {
  const ssize_t n = ::read(fd_, buffer, capacity);
  if (n > 0) return {hal::SerialStatus::ok, static_cast<std::size_t>(n)};
  // End of file on a socket or pipe; a raw tty with VMIN = 0 returns 0
  // when it has nothing, which is not a hang-up.
  if (n == 0) return {is_tty_ ? hal::SerialStatus::ok : hal::SerialStatus::closed, 0};
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return {hal::SerialStatus::ok, 0};
  if (errno == EIO) return {hal::SerialStatus::closed, 0};  // pty peer gone
  return {hal::SerialStatus::error, 0};
}

hal::SerialResult FdSerialPort::write(const std::uint8_t* data, std::size_t size) {
  const ssize_t n = ::send(fd_, data, size, MSG_NOSIGNAL);
  if (n >= 0) return {hal::SerialStatus::ok, static_cast<std::size_t>(n)};
  if (errno == ENOTSOCK) {  // a tty or pty
    const ssize_t w = ::write(fd_, data, size);
    if (w >= 0) return {hal::SerialStatus::ok, static_cast<std::size_t>(w)};
  }
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return {hal::SerialStatus::ok, 0};
  if (errno == EPIPE || errno == ECONNRESET || errno == EIO) return {hal::SerialStatus::closed, 0};
  return {hal::SerialStatus::error, 0};
}

OpenResult open_serial_device(const std::string& path, int baud) {
  speed_t speed;
  switch (baud) {
    case 9600:
      speed = B9600;
      break;
    case 19200:
      speed = B19200;
      break;
    case 38400:
      speed = B38400;
      break;
    case 57600:
      speed = B57600;
      break;
    case 115200:
      speed = B115200;
      break;
    default: {
      OpenResult r;
      r.error = "unsupported baud rate " + std::to_string(baud) + " (9600, 19200, 38400, 57600, 115200)";
      return r;
    }
  }
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return fail("cannot open " + path);
  if (!make_raw(fd, speed)) {
    OpenResult r = fail("cannot configure " + path);
    ::close(fd);
    return r;
  }
  OpenResult r;
  r.fd = fd;
  r.path = path;
  return r;
}

OpenResult open_pty_master() {
  int master = -1;
  int slave = -1;
  char name[256] = {};
  if (openpty(&master, &slave, name, nullptr, nullptr) != 0) return fail("openpty");
  // Raw on both sides so the kernel line discipline never alters bytes.
  make_raw(slave, B9600);
  ::close(slave);  // the client opens it by path
  set_nonblocking(master);
  OpenResult r;
  r.fd = master;
  r.path = name;
  return r;
}

OpenResult connect_tcp(const std::string& host, int port) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found) != 0 || !found) {
    OpenResult r;
    r.error = "cannot resolve " + host;
    return r;
  }
  int fd = -1;
  for (addrinfo* a = found; a; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    if (::connect(fd, a->ai_addr, a->ai_addrlen) == 0) break;
    ::close(fd);
    fd = -1;
  }
  freeaddrinfo(found);
  if (fd < 0) return fail("cannot connect to " + host + ":" + std::to_string(port));
  const int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  set_nonblocking(fd);
  OpenResult r;
  r.fd = fd;
  return r;
}

OpenResult listen_tcp(const std::string& host, int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return fail("socket");
  const int one = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  if (inet_pton(AF_INET, host.c_str(), &address.sin_addr) != 1) {
    ::close(fd);
    OpenResult r;
    r.error = "not an IPv4 address: " + host;
    return r;
  }
  if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || ::listen(fd, 8) != 0) {
    OpenResult r = fail("cannot listen on " + host + ":" + std::to_string(port));
    ::close(fd);
    return r;
  }
  set_nonblocking(fd);
  OpenResult r;
  r.fd = fd;
  return r;
}

}  // namespace safepath::posix

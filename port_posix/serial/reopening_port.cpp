#include "port_posix/serial/reopening_port.h"

namespace safepath::posix {

ReopeningPort::ReopeningPort(Opener opener, hal::Clock& clock, OpenResult first)
    : opener_(std::move(opener)), clock_(clock) {
  if (first.fd >= 0) {
    port_ = std::make_unique<FdSerialPort>(first.fd);
  } else {
    last_error_ = first.error;
    next_try_us_ = clock_.now_us();
  }
}

void ReopeningPort::try_reopen() {
  const std::uint64_t now = clock_.now_us();
  if (now < next_try_us_) return;
  OpenResult r = opener_();
  if (r.fd < 0) {
    last_error_ = r.error;
    next_try_us_ = now + backoff_us_;
    backoff_us_ = backoff_us_ * 2 > kMaxBackoffUs ? kMaxBackoffUs : backoff_us_ * 2;
    return;
  }
  port_ = std::make_unique<FdSerialPort>(r.fd);
  ++reopens_;
  backoff_us_ = kFirstBackoffUs;
  reported_ = false;
}

hal::SerialResult ReopeningPort::lost(hal::SerialResult r) {
  port_.reset();
  next_try_us_ = clock_.now_us() + backoff_us_;
  if (reported_) return {hal::SerialStatus::ok, 0};
  reported_ = true;
  return {r.status, 0};
}

hal::SerialResult ReopeningPort::read(std::uint8_t* buffer, std::size_t capacity) {
  if (!port_) try_reopen();
  if (!port_) return {hal::SerialStatus::ok, 0};
  const hal::SerialResult r = port_->read(buffer, capacity);
  return r.status == hal::SerialStatus::ok ? r : lost(r);
}

hal::SerialResult ReopeningPort::write(const std::uint8_t* data, std::size_t size) {
  if (!port_) try_reopen();
  if (!port_) return {hal::SerialStatus::ok, 0};  // nothing to send on: the link is down
  const hal::SerialResult r = port_->write(data, size);
  return r.status == hal::SerialStatus::ok ? r : lost(r);
}

}  // namespace safepath::posix

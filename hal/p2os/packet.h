// P2OS/ARCOS packet framing, both directions: FA FB, a count byte (bytes
// after it, checksum included, at most 200), the type or command byte, the
// data, and a 16-bit checksum sent high byte first. Data fields are
// little-endian. Framing: README, "The P2OS link".
#pragma once

#include <cstddef>
#include <cstdint>

namespace safepath::hal::p2os {

constexpr std::uint8_t kHeader0 = 0xFA;
constexpr std::uint8_t kHeader1 = 0xFB;
constexpr std::size_t kMaxCount = 200;                  // P2OS ignores larger packets
constexpr std::size_t kMaxPacketBytes = 3 + kMaxCount;  // header + count + body
constexpr std::size_t kMaxDataBytes = kMaxCount - 3;    // minus type and checksum

// Sum of big-endian 16-bit words over type + data; an odd last byte is
// XORed into the low byte.
constexpr std::uint16_t checksum(const std::uint8_t* bytes, std::size_t size) {
  std::uint32_t sum = 0;
  std::size_t i = 0;
  for (; i + 1 < size; i += 2) sum = (sum + ((static_cast<std::uint32_t>(bytes[i]) << 8) | bytes[i + 1])) & 0xFFFFu;
  if (i < size) sum ^= bytes[i];
  return static_cast<std::uint16_t>(sum);
}

// Argument type bytes of client commands.
constexpr std::uint8_t kArgPositive = 0x3B;
constexpr std::uint8_t kArgNegative = 0x1B;  // followed by the magnitude
constexpr std::uint8_t kArgString = 0x2B;

// A decoded packet: its type (robot -> client) or command (client -> robot)
// and the data bytes between it and the checksum.
struct Packet {
  std::uint8_t type = 0;
  std::uint8_t data[kMaxDataBytes] = {};
  std::size_t size = 0;

  // Little-endian readers; return 0 past the end (missing trailing fields
  // read as 0, as ARIA does).
  std::uint8_t u8(std::size_t at) const { return at < size ? data[at] : 0; }
  std::uint16_t u16(std::size_t at) const { return static_cast<std::uint16_t>(u8(at) | (u8(at + 1) << 8)); }
  std::int16_t s16(std::size_t at) const { return static_cast<std::int16_t>(u16(at)); }

  // The integer argument of a command (0x3B / 0x1B forms); false when the
  // packet carries none.
  bool int_argument(std::int32_t& value) const {
    if (size < 3 || (data[0] != kArgPositive && data[0] != kArgNegative)) return false;
    const std::int32_t magnitude = static_cast<std::int32_t>(u16(1));
    value = data[0] == kArgNegative ? -magnitude : magnitude;
    return true;
  }
  bool has_argument() const { return size > 0; }
};

// Builds one packet in a fixed buffer.
class PacketWriter {
 public:
  explicit PacketWriter(std::uint8_t type) { begin(type); }
  void begin(std::uint8_t type) {
    bytes_[0] = kHeader0;
    bytes_[1] = kHeader1;
    bytes_[3] = type;
    size_ = 4;
    overflow_ = false;
  }
  PacketWriter& u8(std::uint8_t v) {
    if (size_ + 2 >= kMaxPacketBytes) {  // room for the checksum
      overflow_ = true;
      return *this;
    }
    bytes_[size_++] = v;
    return *this;
  }
  PacketWriter& u16(std::uint16_t v) {
    return u8(static_cast<std::uint8_t>(v & 0xFF)).u8(static_cast<std::uint8_t>(v >> 8));
  }
  PacketWriter& s16(std::int16_t v) { return u16(static_cast<std::uint16_t>(v)); }
  // A command's signed integer argument: type byte + magnitude.
  PacketWriter& int_argument(std::int32_t v) {
    const std::int32_t magnitude = v < 0 ? -v : v;
    return u8(v < 0 ? kArgNegative : kArgPositive)
        .u16(static_cast<std::uint16_t>(magnitude > 0xFFFF ? 0xFFFF : magnitude));
  }
  // NUL-terminated string (SYNC2 and CONFIG replies).
  PacketWriter& c_string(const char* s) {
    for (; *s; ++s) u8(static_cast<std::uint8_t>(*s));
    return u8(0);
  }
  // Finishes count and checksum; the packet is bytes()[0 .. size()).
  const std::uint8_t* finish() {
    const std::size_t body = size_ - 3;  // type + data
    bytes_[2] = static_cast<std::uint8_t>(body + 2);
    const std::uint16_t sum = checksum(bytes_ + 3, body);
    bytes_[size_] = static_cast<std::uint8_t>(sum >> 8);
    bytes_[size_ + 1] = static_cast<std::uint8_t>(sum & 0xFF);
    finished_size_ = size_ + 2;
    return bytes_;
  }
  std::size_t size() const { return finished_size_; }
  bool overflow() const { return overflow_; }

 private:
  std::uint8_t bytes_[kMaxPacketBytes] = {};
  std::size_t size_ = 0;
  std::size_t finished_size_ = 0;
  bool overflow_ = false;
};

// Incremental parser that resynchronises after garbage: it scans for FA FB,
// drops packets with a bad checksum or an impossible count, and drops a
// packet whose bytes stall for longer than kByteTimeoutUs (as ARIA does).
// Unlike ARIA, the bytes of a packet that failed its checksum are scanned
// again for a header: a corrupted count byte would otherwise swallow the
// packets that follow it (up to 200 bytes, four SIPs).
class PacketParser {
 public:
  static constexpr std::uint64_t kByteTimeoutUs = 100000;

  enum class Result : unsigned char { need_more, packet, bad_checksum, bad_count };

  // Feeds one byte received at now_us; on Result::packet, packet() holds it
  // until the next call. At most one packet per call: bytes being scanned
  // again are consumed before the new one, one packet per call.
  Result feed(std::uint8_t byte, std::uint64_t now_us) {
    if (state_ != State::seek_header0 && now_us > last_byte_us_ + kByteTimeoutUs) state_ = State::seek_header0;
    last_byte_us_ = now_us;
    if (rescan_at_ == rescan_size_) return step(byte);
    if (rescan_size_ < kRescanCapacity) rescan_[rescan_size_++] = byte;  // cannot overflow: see drain()
    return drain();
  }

  // Drops a half-received packet (a new connection starts clean); the
  // counters are kept.
  void reset() {
    state_ = State::seek_header0;
    rescan_at_ = rescan_size_ = 0;
  }

  const Packet& packet() const { return packet_; }
  std::uint32_t bad_checksums() const { return bad_checksums_; }
  std::uint32_t bad_counts() const { return bad_counts_; }

 private:
  enum class State : unsigned char { seek_header0, seek_header1, count, body };
  // A failed packet's count and body, plus the bytes that arrive while
  // they are scanned again (drain() consumes at least one byte per call).
  static constexpr std::size_t kRescanCapacity = 2 * kMaxPacketBytes;

  Result step(std::uint8_t byte) {
    switch (state_) {
      case State::seek_header0:
        if (byte == kHeader0) state_ = State::seek_header1;
        return Result::need_more;
      case State::seek_header1:
        state_ = byte == kHeader1 ? State::count : (byte == kHeader0 ? State::seek_header1 : State::seek_header0);
        return Result::need_more;
      case State::count:
        if (byte < 3 || byte > kMaxCount) {
          state_ = byte == kHeader0 ? State::seek_header1 : State::seek_header0;
          ++bad_counts_;
          return Result::bad_count;
        }
        count_ = byte;
        received_ = 0;
        state_ = State::body;
        return Result::need_more;
      case State::body:
        body_[received_++] = byte;
        if (received_ < count_) return Result::need_more;
        state_ = State::seek_header0;
        return finish_body();
    }
    return Result::need_more;
  }

  // Consumes queued bytes until a packet comes out or none are left.
  Result drain() {
    Result last = Result::need_more;
    while (rescan_at_ < rescan_size_) {
      last = step(rescan_[rescan_at_++]);
      if (last == Result::packet) break;
    }
    if (rescan_at_ == rescan_size_) rescan_at_ = rescan_size_ = 0;
    return last;
  }

  Result finish_body() {
    const std::size_t body = count_ - 2;  // type + data
    const std::uint16_t expected = static_cast<std::uint16_t>((body_[body] << 8) | body_[body + 1]);
    if (checksum(body_, body) != expected) {
      ++bad_checksums_;
      queue_for_rescan();
      return Result::bad_checksum;
    }
    packet_.type = body_[0];
    packet_.size = body - 1;
    for (std::size_t i = 0; i < packet_.size; ++i) packet_.data[i] = body_[1 + i];
    return Result::packet;
  }

  // Puts the failed packet's count byte and body in front of the queued
  // bytes: the next header may be among them. Each rescan starts at least
  // three bytes further on in the stream, so it ends.
  void queue_for_rescan() {
    const std::size_t failed = 1 + count_;
    const std::size_t queued = rescan_size_ - rescan_at_;
    if (failed + queued > kRescanCapacity) return;  // never with the sizes above; dropping is safe
    if (failed > rescan_at_) {                      // overlapping move: copy from the end
      for (std::size_t i = queued; i > 0; --i) rescan_[failed + i - 1] = rescan_[rescan_at_ + i - 1];
    } else {
      for (std::size_t i = 0; i < queued; ++i) rescan_[failed + i] = rescan_[rescan_at_ + i];
    }
    rescan_[0] = static_cast<std::uint8_t>(count_);
    for (std::size_t i = 0; i < count_; ++i) rescan_[1 + i] = body_[i];
    rescan_at_ = 0;
    rescan_size_ = failed + queued;
  }

  State state_ = State::seek_header0;
  std::uint8_t body_[kMaxCount] = {};
  std::size_t count_ = 0;
  std::size_t received_ = 0;
  std::uint64_t last_byte_us_ = 0;
  std::uint32_t bad_checksums_ = 0;
  std::uint32_t bad_counts_ = 0;
  Packet packet_{};
  std::uint8_t rescan_[kRescanCapacity] = {};
  std::size_t rescan_at_ = 0;
  std::size_t rescan_size_ = 0;
};

}  // namespace safepath::hal::p2os

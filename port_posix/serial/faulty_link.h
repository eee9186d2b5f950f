// A hal::SerialPort wrapper that injects link faults with a seed: byte
// corruption, drops, duplicates, bursts of garbage, delays with jitter, and
// timed cuts of one direction or both. It also taps both directions to
// measure what the client did around each cut (when the last SIP got
// through, when the first stop went out, whether any motion command was
// sent while the link was down).
#pragma once

#include <cstdint>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include "hal/clock.h"
#include "hal/p2os/packet.h"
#include "hal/serial_port.h"

namespace safepath::posix {

enum class CutDirection : unsigned char {
  both,        // nothing either way
  to_robot,    // the robot hears nothing; SIPs still arrive
  from_robot,  // no SIPs arrive; the robot still hears the client
};

constexpr const char* to_string(CutDirection d) {
  return d == CutDirection::both ? "both" : (d == CutDirection::to_robot ? "tx" : "rx");
}

struct LinkCut {
  double start_s = 0.0;
  double duration_s = 0.0;
  CutDirection direction = CutDirection::both;
};

struct LinkFaultSpec {
  double corrupt_rate = 0.0;    // per byte, each direction: one random bit flipped
  double drop_rate = 0.0;       // per byte
  double duplicate_rate = 0.0;  // per byte
  double burst_rate = 0.0;      // per byte: a burst of 8-32 random bytes inserted
  double delay_ms = 0.0;        // added latency, each direction
  double jitter_ms = 0.0;       // uniform 0..jitter on top (order is kept)
  std::vector<LinkCut> cuts;
  std::uint32_t seed = 1;

  bool any() const {
    return corrupt_rate > 0 || drop_rate > 0 || duplicate_rate > 0 || burst_rate > 0 || delay_ms > 0 || jitter_ms > 0 ||
           !cuts.empty();
  }
};

// Parses "corrupt=0.01,drop=0.001,dup=0.001,burst=0.0001,delay-ms=20,
// jitter-ms=10,cut=30+2,cut-rx=60+10,cut-tx=90+5,seed=7" (rates are
// fractions of bytes; cut=START+DURATION in seconds; cut cuts both ways,
// cut-rx only the robot's bytes, cut-tx only the client's). Returns an
// empty string or a one-line error.
std::string parse_link_faults(const std::string& text, LinkFaultSpec& spec);

// What the tap saw around one cut.
struct CutOutcome {
  LinkCut cut;
  double last_sip_s = -1.0;           // last valid SIP delivered before the cut ended the flow
  double first_stop_s = -1.0;         // first E_STOP the client sent after that SIP
  double link_back_s = -1.0;          // first valid SIP delivered after the cut
  std::uint32_t motion_commands = 0;  // motion commands sent between the last SIP and link_back
};

struct LinkFaultStats {
  std::uint64_t bytes_corrupted = 0;
  std::uint64_t bytes_dropped = 0;
  std::uint64_t bytes_duplicated = 0;
  std::uint64_t bursts = 0;
  std::uint64_t bytes_cut = 0;
};

class FaultyLink final : public hal::SerialPort {
 public:
  FaultyLink(hal::SerialPort& inner, hal::Clock& clock, const LinkFaultSpec& spec);

  hal::SerialResult read(std::uint8_t* buffer, std::size_t capacity) override;
  hal::SerialResult write(const std::uint8_t* data, std::size_t size) override;
  // Moves bytes whose delay has passed; call as often as the loop runs.
  void pump();

  const LinkFaultStats& stats() const { return stats_; }
  // One outcome per cut that has started (ended or not).
  std::vector<CutOutcome> cut_outcomes() const;

 private:
  struct TimedByte {
    std::uint64_t release_us;
    std::uint8_t byte;
  };
  struct Direction {
    std::deque<TimedByte> queue;
    std::uint64_t last_release_us = 0;
  };
  void inject(Direction& d, std::uint8_t byte, std::uint64_t now_us, bool cut);
  bool cut_now(CutDirection blocked, std::uint64_t now_us) const;
  void tap_from_robot(const std::uint8_t* data, std::size_t size, std::uint64_t now_us);
  void tap_to_robot(const std::uint8_t* data, std::size_t size, std::uint64_t now_us);

  hal::SerialPort& inner_;
  hal::Clock& clock_;
  LinkFaultSpec spec_;
  std::mt19937 rng_;
  Direction to_robot_;
  Direction from_robot_;
  std::vector<std::uint8_t> pending_write_;  // released but not yet accepted by the inner port
  LinkFaultStats stats_;
  hal::p2os::PacketParser rx_tap_;
  hal::p2os::PacketParser tx_tap_;
  std::vector<double> sip_times_s_;
  std::vector<double> stop_times_s_;
  std::vector<double> motion_times_s_;
};

}  // namespace safepath::posix

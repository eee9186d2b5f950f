#include "port_posix/serial/faulty_link.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "hal/p2os/commands.h"

namespace safepath::posix {
namespace {

bool parse_number(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && out >= 0.0 && out < 1e9;
}

}  // namespace

std::string parse_link_faults(const std::string& text, LinkFaultSpec& spec) {
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) return "link fault '" + item.substr(0, 40) + "' needs NAME=VALUE";
    const std::string name = item.substr(0, eq), value = item.substr(eq + 1);
    double v = 0;
    if (name == "cut" || name == "cut-rx" || name == "cut-tx") {
      const auto plus = value.find('+');
      LinkCut cut;
      if (plus == std::string::npos || !parse_number(value.substr(0, plus), cut.start_s) ||
          !parse_number(value.substr(plus + 1), cut.duration_s) || cut.duration_s <= 0) {
        return name + " needs START+DURATION in seconds, e.g. " + name + "=30+2";
      }
      cut.direction =
          name == "cut" ? CutDirection::both : (name == "cut-rx" ? CutDirection::from_robot : CutDirection::to_robot);
      spec.cuts.push_back(cut);
      continue;
    }
    if (!parse_number(value, v)) return "link fault " + name.substr(0, 40) + " needs a number";
    const bool rate = name == "corrupt" || name == "drop" || name == "dup" || name == "burst";
    if (rate && v > 0.5) return "link fault rate " + name + " must be at most 0.5";
    if (name == "corrupt") {
      spec.corrupt_rate = v;
    } else if (name == "drop") {
      spec.drop_rate = v;
    } else if (name == "dup") {
      spec.duplicate_rate = v;
    } else if (name == "burst") {
      spec.burst_rate = v;
    } else if (name == "delay-ms") {
      spec.delay_ms = v;
    } else if (name == "jitter-ms") {
      spec.jitter_ms = v;
    } else if (name == "seed") {
      if (v > 4294967295.0 || v != static_cast<double>(static_cast<std::uint32_t>(v)))
        return "link fault seed needs a whole number";
      spec.seed = static_cast<std::uint32_t>(v);
    } else {
      return "unknown link fault '" + name.substr(0, 40) +
             "' (corrupt, drop, dup, burst, delay-ms, jitter-ms, cut, cut-rx, cut-tx, seed)";
    }
  }
  std::sort(spec.cuts.begin(), spec.cuts.end(),
            [](const LinkCut& a, const LinkCut& b) { return a.start_s < b.start_s; });
  return "";
}

FaultyLink::FaultyLink(hal::SerialPort& inner, hal::Clock& clock, const LinkFaultSpec& spec)
    : inner_(inner), clock_(clock), spec_(spec), rng_(spec.seed) {}

bool FaultyLink::cut_now(CutDirection blocked, std::uint64_t now_us) const {
  const double t = static_cast<double>(now_us) * 1e-6;
  for (const LinkCut& c : spec_.cuts) {
    if (t < c.start_s || t >= c.start_s + c.duration_s) continue;
    if (c.direction == CutDirection::both || c.direction == blocked) return true;
  }
  return false;
}

void FaultyLink::inject(Direction& d, std::uint8_t byte, std::uint64_t now_us, bool cut) {
  if (cut) {
    ++stats_.bytes_cut;
    return;
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto release = [&] {
    const double jitter = spec_.jitter_ms > 0 ? unit(rng_) * spec_.jitter_ms : 0.0;
    const std::uint64_t at = now_us + static_cast<std::uint64_t>((spec_.delay_ms + jitter) * 1000.0);
    d.last_release_us = std::max(d.last_release_us, at);  // a serial line keeps the order
    return d.last_release_us;
  };
  if (spec_.burst_rate > 0 && unit(rng_) < spec_.burst_rate) {
    ++stats_.bursts;
    const int n = 8 + static_cast<int>(unit(rng_) * 25.0);
    for (int i = 0; i < n; ++i) d.queue.push_back({release(), static_cast<std::uint8_t>(rng_())});
  }
  if (spec_.drop_rate > 0 && unit(rng_) < spec_.drop_rate) {
    ++stats_.bytes_dropped;
    return;
  }
  if (spec_.corrupt_rate > 0 && unit(rng_) < spec_.corrupt_rate) {
    ++stats_.bytes_corrupted;
    byte = static_cast<std::uint8_t>(byte ^ (1u << (rng_() % 8)));
  }
  d.queue.push_back({release(), byte});
  if (spec_.duplicate_rate > 0 && unit(rng_) < spec_.duplicate_rate) {
    ++stats_.bytes_duplicated;
    d.queue.push_back({release(), byte});
  }
}

void FaultyLink::pump() {
  const std::uint64_t now = clock_.now_us();
  while (!to_robot_.queue.empty() && to_robot_.queue.front().release_us <= now) {
    pending_write_.push_back(to_robot_.queue.front().byte);
    to_robot_.queue.pop_front();
  }
  if (!pending_write_.empty()) {
    const hal::SerialResult w = inner_.write(pending_write_.data(), pending_write_.size());
    pending_write_.erase(pending_write_.begin(), pending_write_.begin() + static_cast<std::ptrdiff_t>(w.bytes));
  }
  std::uint8_t buffer[512];
  for (int reads = 0; reads < 16; ++reads) {
    const hal::SerialResult r = inner_.read(buffer, sizeof buffer);
    if (r.bytes == 0) break;
    const bool cut = cut_now(CutDirection::from_robot, now);
    for (std::size_t i = 0; i < r.bytes; ++i) inject(from_robot_, buffer[i], now, cut);
  }
}

hal::SerialResult FaultyLink::read(std::uint8_t* buffer, std::size_t capacity) {
  pump();
  const std::uint64_t now = clock_.now_us();
  std::size_t n = 0;
  while (n < capacity && !from_robot_.queue.empty() && from_robot_.queue.front().release_us <= now) {
    buffer[n++] = from_robot_.queue.front().byte;
    from_robot_.queue.pop_front();
  }
  tap_from_robot(buffer, n, now);
  return {hal::SerialStatus::ok, n};
}

hal::SerialResult FaultyLink::write(const std::uint8_t* data, std::size_t size) {
  const std::uint64_t now = clock_.now_us();
  tap_to_robot(data, size, now);
  const bool cut = cut_now(CutDirection::to_robot, now);
  for (std::size_t i = 0; i < size; ++i) inject(to_robot_, data[i], now, cut);
  pump();
  return {hal::SerialStatus::ok, size};
}

void FaultyLink::tap_from_robot(const std::uint8_t* data, std::size_t size, std::uint64_t now_us) {
  for (std::size_t i = 0; i < size; ++i) {
    if (rx_tap_.feed(data[i], now_us) != hal::p2os::PacketParser::Result::packet) continue;
    const std::uint8_t type = rx_tap_.packet().type;
    if (type == hal::p2os::packet_type::kSipStopped || type == hal::p2os::packet_type::kSipMoving) {
      sip_times_s_.push_back(static_cast<double>(now_us) * 1e-6);
    }
  }
}

void FaultyLink::tap_to_robot(const std::uint8_t* data, std::size_t size, std::uint64_t now_us) {
  namespace cmd = hal::p2os::command;
  for (std::size_t i = 0; i < size; ++i) {
    if (tx_tap_.feed(data[i], now_us) != hal::p2os::PacketParser::Result::packet) continue;
    const hal::p2os::Packet& p = tx_tap_.packet();
    std::int32_t arg = 0;
    const bool has_arg = p.int_argument(arg);
    const double t = static_cast<double>(now_us) * 1e-6;
    if (p.type == cmd::kEStop) stop_times_s_.push_back(t);
    if (hal::p2os::is_motion_command(p.type, has_arg, arg)) motion_times_s_.push_back(t);
  }
}

std::vector<CutOutcome> FaultyLink::cut_outcomes() const {
  std::vector<CutOutcome> out;
  const double now = static_cast<double>(clock_.now_us()) * 1e-6;
  for (const LinkCut& c : spec_.cuts) {
    if (c.start_s > now) continue;
    CutOutcome o;
    o.cut = c;
    const double end = c.start_s + c.duration_s;
    for (double t : sip_times_s_) {
      if (t <= c.start_s + 1e-9) o.last_sip_s = t;
      if (t >= end && o.link_back_s < 0) o.link_back_s = t;
    }
    if (o.last_sip_s >= 0) {
      for (double t : stop_times_s_) {
        if (t >= o.last_sip_s) {
          o.first_stop_s = t;
          break;
        }
      }
    }
    const double until = o.link_back_s >= 0 ? o.link_back_s : now;
    const double from = o.first_stop_s >= 0 ? o.first_stop_s : c.start_s;
    for (double t : motion_times_s_)
      if (t > from && t < until) ++o.motion_commands;
    out.push_back(o);
  }
  return out;
}

}  // namespace safepath::posix

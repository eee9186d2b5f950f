// A mission for the firmware: from its start cell to a goal and back, each
// leg within a time limit. It comes as a command line (the semihosting
// arguments under QEMU, argv on a host), and is followed tick by tick from
// the navigator's state: a leg ends when the robot arrives, the mission
// when every leg is done or one fails (no path, a contact fault, the time
// limit). Parsing and following are pure functions of their inputs, so the
// boards and the host tests run the same code.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/nav/navigator.h"
#include "core/plan/grid.h"

namespace safepath::app {

struct MissionSpec {
  Cell start{5, 5};  // the robot's cell at the start, facing +x (the map's origin pose)
  Cell goal{88, 78};
  int legs = 2;  // 1: start to goal; 2: and back; more: back and forth
  std::uint32_t leg_time_limit_s = 600;
  std::uint32_t connect_time_limit_s = 15;  // no robot completed the handshake by then: give up
};

enum class MissionParse : unsigned char {
  ok,
  empty,  // no options: the image runs its self-check instead
  unknown_option,
  bad_value,
};

struct MissionParseResult {
  MissionParse status = MissionParse::ok;
  const char* option = "";  // the option at fault (points into the command line), up to a space
};

namespace mission_detail {

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
inline const char* skip_spaces(const char* p) {
  while (*p != '\0' && is_space(*p)) ++p;
  return p;
}
inline const char* token_end(const char* p) {
  while (*p != '\0' && !is_space(*p)) ++p;
  return p;
}
inline bool token_is(const char* begin, const char* end, const char* word) {
  for (const char* p = begin; p != end; ++p, ++word) {
    if (*word == '\0' || *word != *p) return false;
  }
  return *word == '\0';
}
// A decimal number below `limit` from [begin, end); the whole range.
inline bool parse_count(const char* begin, const char* end, std::uint32_t limit, std::uint32_t& value) {
  if (begin == end) return false;
  std::uint32_t v = 0;
  for (const char* p = begin; p != end; ++p) {
    if (*p < '0' || *p > '9') return false;
    const auto digit = static_cast<std::uint32_t>(*p - '0');
    if (v > (limit - digit) / 10) return false;
    v = v * 10 + digit;
  }
  value = v;
  return true;
}
// "X,Y" with each coordinate below 65536.
inline bool parse_cell(const char* begin, const char* end, Cell& cell) {
  const char* comma = begin;
  while (comma != end && *comma != ',') ++comma;
  std::uint32_t x = 0, y = 0;
  if (comma == end || !parse_count(begin, comma, 65535, x) || !parse_count(comma + 1, end, 65535, y)) return false;
  cell = Cell{static_cast<std::int32_t>(x), static_cast<std::int32_t>(y)};
  return true;
}

}  // namespace mission_detail

// Options: --start X,Y, --goal X,Y, --legs N (1 to 16), --leg-time S and
// --connect-time S (1 to 86400). A first word that is not an option is the image's name and is
// skipped. Cells are checked against the map by the caller (it knows the
// map's size); the spec is changed only by a line that parses.
inline MissionParseResult parse_mission(const char* command_line, MissionSpec& spec) {
  using namespace mission_detail;
  MissionSpec parsed = spec;
  const char* p = skip_spaces(command_line);
  if (*p != '\0' && !(p[0] == '-' && p[1] == '-')) p = skip_spaces(token_end(p));
  if (*p == '\0') return {MissionParse::empty, ""};
  // Bounded: each round consumes one option and its value, so no more
  // rounds than the line has characters.
  while (*p != '\0') {
    const char* name = p;
    const char* name_end = token_end(p);
    const char* value = skip_spaces(name_end);
    const char* value_end = token_end(value);
    std::uint32_t number = 0;
    if (token_is(name, name_end, "--start")) {
      if (!parse_cell(value, value_end, parsed.start)) return {MissionParse::bad_value, name};
    } else if (token_is(name, name_end, "--goal")) {
      if (!parse_cell(value, value_end, parsed.goal)) return {MissionParse::bad_value, name};
    } else if (token_is(name, name_end, "--legs")) {
      if (!parse_count(value, value_end, 16, number) || number < 1) return {MissionParse::bad_value, name};
      parsed.legs = static_cast<int>(number);
    } else if (token_is(name, name_end, "--leg-time")) {
      if (!parse_count(value, value_end, 86400, number) || number < 1) return {MissionParse::bad_value, name};
      parsed.leg_time_limit_s = number;
    } else if (token_is(name, name_end, "--connect-time")) {
      if (!parse_count(value, value_end, 86400, number) || number < 1) return {MissionParse::bad_value, name};
      parsed.connect_time_limit_s = number;
    } else {
      return {MissionParse::unknown_option, name};
    }
    p = skip_spaces(value_end);
  }
  spec = parsed;
  return {MissionParse::ok, ""};
}

// Why a mission ended.
enum class MissionEnd : unsigned char { running, completed, no_path, fault, time_limit, no_robot };

constexpr const char* to_string(MissionEnd e) {
  switch (e) {
    case MissionEnd::running:
      return "running";
    case MissionEnd::completed:
      return "completed";
    case MissionEnd::no_path:
      return "no_path";
    case MissionEnd::fault:
      return "fault";
    case MissionEnd::time_limit:
      return "time_limit";
    case MissionEnd::no_robot:
      return "no_robot";
  }
  return "unknown";
}

struct MissionStep {
  bool new_goal = false;  // the caller sets `goal` on the navigator
  Cell goal{0, 0};
  bool leg_ended = false;  // a leg was reached this tick (legs_reached() counts it)
};

// Follows a mission from the navigator's state after each tick. A link
// that is down keeps the leg running (the client reconnects); its time
// still counts. A robot that never answers ends it after the connect limit.
class MissionProgress {
 public:
  static constexpr int kMaxLegs = 16;

  // The first leg's goal (the caller sets it on the navigator).
  Cell begin(const MissionSpec& spec, std::uint64_t now_us) {
    spec_ = spec;
    reached_ = 0;
    end_ = MissionEnd::running;
    leg_start_us_ = now_us;
    begin_us_ = now_us;
    connected_ = false;
    return goal_of(0);
  }

  MissionStep step(NavigatorState state, bool link_up, std::uint64_t now_us) {
    MissionStep out;
    if (end_ != MissionEnd::running) return out;
    connected_ = connected_ || link_up;
    if (!connected_) {
      if (now_us - begin_us_ > static_cast<std::uint64_t>(spec_.connect_time_limit_s) * 1000000u)
        end_ = MissionEnd::no_robot;
      return out;
    }
    if (state == NavigatorState::arrived) {
      if (reached_ < kMaxLegs) leg_time_us_[reached_] = now_us - leg_start_us_;
      ++reached_;
      out.leg_ended = true;
      if (reached_ >= spec_.legs) {
        end_ = MissionEnd::completed;
        return out;
      }
      leg_start_us_ = now_us;
      out.new_goal = true;
      out.goal = goal_of(reached_);  // the next leg's
      return out;
    }
    if (state == NavigatorState::no_path) {
      end_ = MissionEnd::no_path;
    } else if (state == NavigatorState::fault) {
      end_ = MissionEnd::fault;
    } else if (now_us - leg_start_us_ > static_cast<std::uint64_t>(spec_.leg_time_limit_s) * 1000000u) {
      end_ = MissionEnd::time_limit;
    }
    return out;
  }

  MissionEnd end() const { return end_; }
  bool running() const { return end_ == MissionEnd::running; }
  int legs_reached() const { return reached_; }
  // The time leg k took (k < legs_reached()).
  std::uint64_t leg_time_us(int k) const { return k >= 0 && k < reached_ && k < kMaxLegs ? leg_time_us_[k] : 0; }
  Cell goal_of(int leg) const { return leg % 2 == 0 ? spec_.goal : spec_.start; }

 private:
  MissionSpec spec_{};
  int reached_ = 0;
  MissionEnd end_ = MissionEnd::running;
  std::uint64_t leg_start_us_ = 0;
  std::uint64_t begin_us_ = 0;
  bool connected_ = false;
  std::uint64_t leg_time_us_[kMaxLegs] = {};
};

}  // namespace safepath::app

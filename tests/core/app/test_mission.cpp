#include <catch2/catch.hpp>
#include <string>

#include "core/app/mission.h"

using safepath::Cell;
using safepath::NavigatorState;
using safepath::app::MissionEnd;
using safepath::app::MissionParse;
using safepath::app::MissionProgress;
using safepath::app::MissionSpec;
using safepath::app::parse_mission;

TEST_CASE("a mission line: options after the image name, every value checked", "[mission]") {
  MissionSpec spec;
  REQUIRE(parse_mission("build/safepath-firmware.elf --start 3,4 --goal 60,70 --legs 1 --leg-time 90 --connect-time 5",
                        spec)
              .status == MissionParse::ok);
  CHECK(spec.start.x == 3);
  CHECK(spec.start.y == 4);
  CHECK(spec.goal.x == 60);
  CHECK(spec.goal.y == 70);
  CHECK(spec.legs == 1);
  CHECK(spec.leg_time_limit_s == 90);
  CHECK(spec.connect_time_limit_s == 5);

  SECTION("no image name, extra spaces") {
    MissionSpec s;
    REQUIRE(parse_mission("  --goal   7,8  ", s).status == MissionParse::ok);
    CHECK(s.goal.x == 7);
    CHECK(s.goal.y == 8);
    CHECK(s.legs == 2);  // the default: there and back
  }
  SECTION("no options: the self-check") {
    MissionSpec s;
    CHECK(parse_mission("safepath-firmware.elf", s).status == MissionParse::empty);
    CHECK(parse_mission("", s).status == MissionParse::empty);
    CHECK(parse_mission("   ", s).status == MissionParse::empty);
  }
  SECTION("a bad line changes nothing and names the option") {
    const MissionSpec before = spec;
    const char* lines[] = {"x --goal 1",           "x --goal 1,",        "x --goal ,2",         "x --goal -1,2",
                           "x --goal 1,2,3",       "x --goal 99999,1",   "x --legs 0",          "x --legs 17",
                           "x --leg-time 0",       "x --leg-time 86401", "x --goal 1,2 --legs", "x --start a,b",
                           "x --goal 4294967297,1"};
    for (const char* line : lines) {
      MissionSpec s = before;
      const auto r = parse_mission(line, s);
      INFO(line);
      CHECK(r.status == MissionParse::bad_value);
      CHECK(std::string(r.option).rfind("--", 0) == 0);
      CHECK(s.goal.x == before.goal.x);
      CHECK(s.legs == before.legs);
    }
    MissionSpec s = before;
    const auto r = parse_mission("x --goal 1,2 --speed 3", s);
    CHECK(r.status == MissionParse::unknown_option);
    CHECK(std::string(r.option) == "--speed 3");
    CHECK(s.goal.x == before.goal.x);
  }
}

TEST_CASE("a mission follows the navigator: goal, back to the start, and every way it can end", "[mission]") {
  MissionSpec spec;
  spec.start = Cell{5, 5};
  spec.goal = Cell{40, 30};
  spec.legs = 2;
  spec.leg_time_limit_s = 10;
  spec.connect_time_limit_s = 2;
  MissionProgress progress;
  const Cell first = progress.begin(spec, 1000000);
  CHECK(first.x == 40);
  CHECK(first.y == 30);

  SECTION("there and back") {
    CHECK_FALSE(progress.step(NavigatorState::link_lost, false, 1500000).new_goal);
    CHECK_FALSE(progress.step(NavigatorState::navigating, true, 2000000).new_goal);
    const auto there = progress.step(NavigatorState::arrived, true, 6000000);
    CHECK(there.leg_ended);
    REQUIRE(there.new_goal);
    CHECK(there.goal.x == 5);
    CHECK(there.goal.y == 5);
    CHECK(progress.leg_time_us(0) == 5000000);
    CHECK(progress.running());
    // A link loss on the way back keeps the leg running.
    CHECK_FALSE(progress.step(NavigatorState::link_lost, false, 8000000).leg_ended);
    CHECK(progress.running());
    const auto back = progress.step(NavigatorState::arrived, true, 9000000);
    CHECK(back.leg_ended);
    CHECK_FALSE(back.new_goal);
    CHECK(progress.end() == MissionEnd::completed);
    CHECK(progress.legs_reached() == 2);
    CHECK(progress.leg_time_us(1) == 3000000);
    // Finished: nothing more happens.
    CHECK_FALSE(progress.step(NavigatorState::arrived, true, 9100000).leg_ended);
    CHECK(progress.legs_reached() == 2);
  }
  SECTION("no robot answers") {
    CHECK(progress.running());
    (void)progress.step(NavigatorState::link_lost, false, 2900000);
    CHECK(progress.running());
    (void)progress.step(NavigatorState::link_lost, false, 3100000);
    CHECK(progress.end() == MissionEnd::no_robot);
  }
  SECTION("no path, a contact, the time limit") {
    MissionProgress a = progress, b = progress, c = progress;
    (void)a.step(NavigatorState::no_path, true, 2000000);
    CHECK(a.end() == MissionEnd::no_path);
    (void)b.step(NavigatorState::fault, true, 2000000);
    CHECK(b.end() == MissionEnd::fault);
    (void)c.step(NavigatorState::navigating, true, 11000000);
    CHECK(c.running());
    (void)c.step(NavigatorState::navigating, true, 11000001);
    CHECK(c.end() == MissionEnd::time_limit);
    CHECK(c.legs_reached() == 0);
  }
}

// The firmware's mission line (core/app/mission.h: what QEMU's -append or a
// debugger hands the image) from arbitrary bytes, then followed through
// arbitrary navigator states and times: parsing never reads past the line,
// a line that parses gives values within their limits and one that does
// not leaves the spec as it was and names an option inside the line; the
// mission never counts more legs than it has, and ends once.
#include <cstring>

#include "core/app/mission.h"
#include "tests/fuzz/fuzz_input.h"

using namespace safepath;
using namespace safepath::app;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  safepath::fuzz::FuzzInput in(data, size);
  char line[257];
  const std::uint8_t* bytes = nullptr;
  const std::size_t n = in.take(in.byte() % 257, bytes);
  if (n > 0) std::memcpy(line, bytes, n);
  line[n] = '\0';
  MissionSpec spec;
  const MissionSpec before = spec;
  const MissionParseResult r = parse_mission(line, spec);
  const std::size_t length = std::strlen(line);
  if (r.status == MissionParse::ok) {
    SAFEPATH_FUZZ_CHECK(spec.legs >= 1 && spec.legs <= 16);
    SAFEPATH_FUZZ_CHECK(spec.start.x >= 0 && spec.start.x <= 65535 && spec.start.y >= 0 && spec.start.y <= 65535);
    SAFEPATH_FUZZ_CHECK(spec.goal.x >= 0 && spec.goal.x <= 65535 && spec.goal.y >= 0 && spec.goal.y <= 65535);
    SAFEPATH_FUZZ_CHECK(spec.leg_time_limit_s >= 1 && spec.leg_time_limit_s <= 86400);
    SAFEPATH_FUZZ_CHECK(spec.connect_time_limit_s >= 1 && spec.connect_time_limit_s <= 86400);
  } else {
    SAFEPATH_FUZZ_CHECK(spec.goal.x == before.goal.x && spec.goal.y == before.goal.y && spec.legs == before.legs);
    if (r.status != MissionParse::empty) {
      SAFEPATH_FUZZ_CHECK(r.option >= line && r.option < line + length);
      SAFEPATH_FUZZ_CHECK(r.option[0] != '\0');
    }
  }
  MissionProgress progress;
  std::uint64_t now_us = 0;
  (void)progress.begin(spec, now_us);
  bool ended = false;
  while (!in.empty()) {
    const std::uint8_t b = in.byte();
    now_us += static_cast<std::uint64_t>(b & 0x1F) * 3000000u;  // up to 93 s a step
    const auto state = static_cast<NavigatorState>((b >> 5) % 6);
    const MissionStep step = progress.step(state, (b & 0x10) != 0, now_us);
    SAFEPATH_FUZZ_CHECK(progress.legs_reached() <= spec.legs);
    if (ended) SAFEPATH_FUZZ_CHECK(!step.leg_ended && !step.new_goal && !progress.running());
    if (step.new_goal) SAFEPATH_FUZZ_CHECK(progress.running());
    ended = !progress.running();
  }
  return 0;
}

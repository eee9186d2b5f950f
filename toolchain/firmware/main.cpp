// safepath-firmware.elf: the whole robot firmware for a 100 x 100 map,
// placed statically: the P2OS client on the board's UART0 (a CMSDK APB
// UART, interrupt-driven), the navigator, and the 0.1 s control loop timed
// by SysTick. Under QEMU the mission comes from the semihosting command
// line (-append "--goal X,Y ..."), the robot on -serial (safepath sim
// --listen), and states and a summary go to the semihosting console:
//
//   safepath-firmware: t 0.0 s: state navigating
//   safepath-firmware: summary end completed legs 2/2 ...
//
// Without a mission the image runs its self-check: 20 ticks with no robot
// on the line (the client keeps trying to connect), then exits; CTest runs
// it that way. README, "Firmware in the loop".
#include "core/app/firmware_config.h"
#include "core/app/mission.h"
#include "toolchain/drivers/cmsdk_uart.h"
#include "toolchain/firmware/text_line.h"
#include "toolchain/startup/interrupts.h"
#include "toolchain/startup/semihosting.h"
#include "toolchain/startup/systick_clock.h"

#ifndef SAFEPATH_PART_CLOCK_MHZ
#error "SAFEPATH_PART_CLOCK_MHZ: the part's clock, from the toolchain file"
#endif
#ifndef SAFEPATH_TICK_BUDGET
#error "SAFEPATH_TICK_BUDGET: the tick budget in instructions, from the toolchain file"
#endif

namespace {

using safepath::board::kInstructionsPerSysTickCount;
using safepath::board::kSysTickHz;
using safepath::firmware::TextLine;

constexpr std::uint32_t kBaud = 9600;                // P2OS's default rate
constexpr std::uint32_t kClockTicksPerSecond = 100;  // SysTick every 10 ms: fits 24 bits at any part's clock
constexpr std::uint64_t kClockTicksPerControlTick = kClockTicksPerSecond * safepath::app::kTickPeriodUs / 1000000;
// The period in the part's instructions: what a tick must fit on the real
// core (QEMU's virtual cpu runs at 1 GHz, faster than any of them).
constexpr std::uint64_t kPeriodInstructions =
    static_cast<std::uint64_t>(SAFEPATH_PART_CLOCK_MHZ) * safepath::app::kTickPeriodUs;
constexpr std::uint64_t kTickBudgetInstructions = SAFEPATH_TICK_BUDGET;

safepath::board::CmsdkUart g_uart(safepath::board::kMps2Uart0Base, safepath::board::kMps2Uart0RxIrq,
                                  safepath::board::kMps2Uart0TxIrq);
safepath::firmware::FirmwareRobot g_robot(g_uart, safepath::hal::p2os::kP2dx);
safepath::firmware::FirmwareLoop g_firmware(g_robot);
char g_command_line[256];

// The one call site of the control tick: the self-check and the mission
// share it, so the inlined tick is in the image once (64 KiB of flash).
// The set-up around it (app_main, self_check, run_mission) runs once and is
// gnu::cold, built for size; GCC would pass that on to a function only they
// call, so the tick is marked hot to stay built for speed (its budget).
// Each part of the last tick in SysTick counts (FirmwareLoop's observer:
// link in, mapping, EDT, BFS, sweeps, path, decide, link out).
std::uint32_t g_tick_parts[safepath::kTickPhaseCount];

__attribute__((noinline, hot)) safepath::app::FirmwareTick control_tick(std::uint64_t now_us) {
  for (std::uint32_t& part : g_tick_parts) part = 0;
  std::uint64_t part_start = safepath::board::systick_counts();
  return g_firmware.tick(now_us, [&part_start](safepath::TickPhase phase) {
    const std::uint64_t now = safepath::board::systick_counts();
    g_tick_parts[static_cast<int>(phase)] = static_cast<std::uint32_t>(now - part_start);
    part_start = now;
  });
}

void say(const TextLine& line) {
  safepath::board::semihost_write("safepath-firmware: ");
  safepath::board::semihost_write(line.c_str());
  safepath::board::semihost_write("\n");
}

std::uint64_t now_us() { return safepath::board::systick_us(); }
// Counts the summary prints (a tick's instructions fit 32 bits many times over).
std::uint32_t u32(std::uint64_t v) { return v < 0xFFFFFFFFu ? static_cast<std::uint32_t>(v) : 0xFFFFFFFFu; }

// The map size, for the size report's bytes per cell.
void write_map_cells() {
  TextLine line;
  line.text("firmware_map_cells: ")
      .number(static_cast<std::uint32_t>(safepath::firmware::kMapCells) * safepath::firmware::kMapCells)
      .text("\n");
  safepath::board::semihost_write(line.c_str());
}

bool inside_map(safepath::Cell c) {
  return c.x >= 0 && c.y >= 0 && c.x < safepath::firmware::kMapCells && c.y < safepath::firmware::kMapCells;
}

[[gnu::cold]] int self_check() {
  const safepath::NavigatorConfig config = safepath::firmware::firmware_navigator_config();
  if (g_firmware.configure(config) != safepath::ParamCheck::ok) {
    say(TextLine().text("invalid configuration"));
    return 1;
  }
  g_uart.begin(safepath::board::kMps2UartClockHz, kBaud);
  g_firmware.start(0, safepath::firmware::firmware_origin(config));
  g_firmware.set_goal(safepath::Cell{88, 78});
  for (std::uint64_t tick = 1; tick <= 20; ++tick) (void)control_tick(tick * safepath::app::kTickPeriodUs);
  const bool waiting = g_robot.link_state() != safepath::hal::p2os::LinkState::connected;
  const std::uint32_t sent = g_uart.counters().bytes_sent;
  say(TextLine()
          .text(waiting ? "self-check: 20 ticks, no robot on the UART (as expected), "
                        : "self-check: unexpected link, ")
          .number(sent)
          .text(" bytes sent"));
  return waiting && sent > 0 ? 0 : 1;
}

struct TickStats {
  std::uint64_t count = 0;
  std::uint64_t sum_instructions = 0;
  std::uint64_t worst_instructions = 0;
  std::uint64_t worst_at_us = 0;
  std::uint64_t over_budget = 0;                              // ticks above the preset's budget
  std::uint64_t over_period = 0;                              // ticks longer than the period on the part's clock
  std::uint64_t late = 0;                                     // control ticks that started a period late (virtual time)
  std::uint32_t worst_parts[safepath::kTickPhaseCount] = {};  // the worst tick's parts, in SysTick counts

  void add(std::uint64_t instructions, std::uint64_t at_us) {
    ++count;
    sum_instructions += instructions;
    if (instructions > worst_instructions) {
      worst_instructions = instructions;
      worst_at_us = at_us;
      for (int p = 0; p < safepath::kTickPhaseCount; ++p) worst_parts[p] = g_tick_parts[p];
    }
    if (instructions > kTickBudgetInstructions) ++over_budget;
    if (instructions > kPeriodInstructions) ++over_period;
  }
};

const char* mission_error(safepath::app::MissionParse status) {
  return status == safepath::app::MissionParse::unknown_option
             ? "unknown option (mission options: --start X,Y --goal X,Y --legs N --leg-time S)"
             : "bad value";
}

[[gnu::cold]] int run_mission(const safepath::app::MissionSpec& spec) {
  using safepath::NavigatorState;
  const safepath::NavigatorConfig config = safepath::firmware::firmware_navigator_config();
  if (!inside_map(spec.start) || !inside_map(spec.goal)) {
    say(TextLine().text("error: --start and --goal must be cells of the 100 x 100 map"));
    return 2;
  }
  if (g_firmware.configure(config) != safepath::ParamCheck::ok) {
    say(TextLine().text("error: invalid configuration"));
    return 2;
  }
  safepath::board::systick_start(kSysTickHz / kClockTicksPerSecond - 1);
  g_uart.begin(safepath::board::kMps2UartClockHz, kBaud);
  const double res = config.resolution_m;
  g_firmware.start(now_us(), safepath::GridPose{(spec.start.x + 0.5) * res, (spec.start.y + 0.5) * res, 0.0});
  safepath::app::MissionProgress progress;
  g_firmware.set_goal(progress.begin(spec, now_us()));
  say(TextLine()
          .text("mission start ")
          .pair(spec.start.x, spec.start.y)
          .text(" goal ")
          .pair(spec.goal.x, spec.goal.y)
          .text(" legs ")
          .number(static_cast<std::uint32_t>(spec.legs))
          .text(", part clock ")
          .number(SAFEPATH_PART_CLOCK_MHZ)
          .text(" MHz, tick budget ")
          .number(u32(kTickBudgetInstructions))
          .text(" instructions"));
  TickStats stats;
  NavigatorState last_state = NavigatorState::idle;
  safepath::hal::p2os::LinkState last_link = safepath::hal::p2os::LinkState::disconnected;
  std::uint64_t next_clock_tick = kClockTicksPerControlTick;
  // Bounded by the legs' time limits (the mission ends at the latest when
  // the last leg's limit passes).
  while (progress.running()) {
    while (safepath::board::systick_wraps() < next_clock_tick) safepath::board::wait_for_interrupt();
    const std::uint64_t start_counts = safepath::board::systick_counts();
    const std::uint64_t t_us = now_us();
    const safepath::app::FirmwareTick tick = control_tick(t_us);
    const std::uint64_t instructions =
        (safepath::board::systick_counts() - start_counts) * kInstructionsPerSysTickCount;
    stats.add(instructions, t_us);
    const NavigatorState state = tick.output.state;
    if (g_robot.link_state() != last_link) {
      last_link = g_robot.link_state();
      say(TextLine().text("t ").seconds(t_us).text(" s: link ").text(safepath::hal::p2os::to_string(last_link)));
    }
    if (state != last_state) {
      last_state = state;
      say(TextLine().text("t ").seconds(t_us).text(" s: state ").text(safepath::to_string(state)));
    }
    const safepath::app::MissionStep step = progress.step(state, tick.link_up, t_us);
    if (step.leg_ended) {
      const int leg = progress.legs_reached() - 1;
      say(TextLine()
              .text("leg ")
              .number(static_cast<std::uint32_t>(leg + 1))
              .text(" reached in ")
              .seconds(progress.leg_time_us(leg))
              .text(" s"));
    }
    if (step.new_goal) g_firmware.set_goal(step.goal);
    next_clock_tick += kClockTicksPerControlTick;
    const std::uint64_t wraps = safepath::board::systick_wraps();
    if (wraps >= next_clock_tick) {  // the tick overran its period: start the next on the next boundary
      ++stats.late;
      next_clock_tick = wraps - wraps % kClockTicksPerControlTick + kClockTicksPerControlTick;
    }
  }
  // Stop the robot and close the link, then let the transmit ring drain
  // (at most half a second).
  g_firmware.shutdown(now_us());
  const std::uint64_t drain_until = safepath::board::systick_wraps() + kClockTicksPerSecond / 2;
  while (g_uart.tx_pending() > 0 && safepath::board::systick_wraps() < drain_until)
    safepath::board::wait_for_interrupt();
  const safepath::board::UartCounters& uart = g_uart.counters();
  say(TextLine()
          .text("summary end ")
          .text(safepath::app::to_string(progress.end()))
          .text(" legs ")
          .number(static_cast<std::uint32_t>(progress.legs_reached()))
          .text("/")
          .number(static_cast<std::uint32_t>(spec.legs))
          .text(" time_s ")
          .seconds(now_us())
          .text(" ticks ")
          .number(u32(stats.count)));
  say(TextLine()
          .text("summary worst_tick_instructions ")
          .number(u32(stats.worst_instructions))
          .text(" at_s ")
          .seconds(stats.worst_at_us)
          .text(" mean_tick_instructions ")
          .number(stats.count ? u32(static_cast<std::uint64_t>(static_cast<double>(stats.sum_instructions) /
                                                               static_cast<double>(stats.count)))
                              : 0)
          .text(" over_budget ")
          .number(u32(stats.over_budget))
          .text(" over_period ")
          .number(u32(stats.over_period))
          .text(" late ")
          .number(u32(stats.late)));
  TextLine parts;
  parts.text("summary worst_tick_parts");
  const char* names[safepath::kTickPhaseCount] = {" link_in ", " mapping ", " edt ",    " bfs ",
                                                  " sweeps ",  " path ",    " decide ", " link_out "};
  for (int p = 0; p < safepath::kTickPhaseCount; ++p)
    parts.text(names[p]).number(u32(static_cast<std::uint64_t>(stats.worst_parts[p]) * kInstructionsPerSysTickCount));
  say(parts);
  say(TextLine()
          .text("summary uart received ")
          .number(uart.bytes_received)
          .text(" sent ")
          .number(uart.bytes_sent)
          .text(" rx_dropped ")
          .number(uart.rx_dropped)
          .text(" tx_dropped ")
          .number(uart.tx_dropped));
  for (int leg = 0; leg < progress.legs_reached(); ++leg) {
    say(TextLine()
            .text("summary leg ")
            .number(static_cast<std::uint32_t>(leg + 1))
            .text(" time_s ")
            .seconds(progress.leg_time_us(leg)));
  }
  if (progress.end() == safepath::app::MissionEnd::no_robot) return 3;
  return progress.end() == safepath::app::MissionEnd::completed ? 0 : 1;
}

}  // namespace

extern "C" void Uart0Rx_Handler() { g_uart.on_rx_interrupt(); }
extern "C" void Uart0Tx_Handler() { g_uart.on_tx_interrupt(); }

extern "C" [[gnu::cold]] int app_main() {
  write_map_cells();
  safepath::app::MissionSpec spec;
  const bool have_line = safepath::board::semihost_command_line(g_command_line, sizeof g_command_line);
  const safepath::app::MissionParseResult parsed =
      have_line ? safepath::app::parse_mission(g_command_line, spec)
                : safepath::app::MissionParseResult{safepath::app::MissionParse::empty, ""};
  if (parsed.status == safepath::app::MissionParse::empty) return self_check();
  if (parsed.status != safepath::app::MissionParse::ok) {
    say(TextLine().text("error: ").text(mission_error(parsed.status)).text(" at '").text(parsed.option).text("'"));
    return 2;
  }
  return run_mission(spec);
}

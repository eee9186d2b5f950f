// The on-target test image (run under QEMU by CTest): the real core on the
// target, checked against golden data the host build recorded
// (tests/target/data, see record_target_data.cpp):
//   1. the planner on built-in 100 x 100 worlds: the same status, sweeps and
//      path cell for cell as on the host;
//   2. the P2OS client decoding the recorded robot bytes: the same odometry
//      and sonar readings, tick by tick;
//   3. the full firmware tick (client, HIMM, planner, follower) on the
//      recorded run: the same decisions and the same bytes on the wire.
// Prints instruction counts per phase (SysTick under -icount shift=0) and
// `tick_instructions_max: N` for the worst firmware tick. Exit status 0
// when everything matched.
#include <cstddef>
#include <cstdint>

#include "core/app/firmware_config.h"
// The paths and the recorded run of this core's potential (firmware_config.h).
#if SAFEPATH_FIRMWARE_FPU
#include "tests/target/data/fpu/planner_cases.h"
#include "tests/target/data/fpu/recorded_run.h"
#else
#include "tests/target/data/fixed_point/planner_cases.h"
#include "tests/target/data/fixed_point/recorded_run.h"
#endif
#include "tests/target/replay_port.h"
#include "toolchain/startup/instruction_counter.h"
#include "toolchain/startup/semihosting.h"

using namespace safepath;
using safepath::board::instruction_counter_start;
using safepath::board::instructions_elapsed;
namespace golden = safepath::target::data;

namespace {

// ---- output without printf (newlib's allocates) ---------------------------
void print(const char* text) { board::semihost_write(text); }
void print_number(std::uint64_t value) {
  char text[24];
  int n = 22;
  text[23] = '\0';
  do {
    text[n--] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value != 0 && n >= 0);
  print(text + n + 1);
}
void print_signed(std::int64_t value) {
  if (value < 0) print("-");
  print_number(static_cast<std::uint64_t>(value < 0 ? -value : value));
}

int g_failures = 0;
void fail(const char* phase, const char* what, std::size_t where) {
  ++g_failures;
  if (g_failures > 20) return;
  print("FAIL ");
  print(phase);
  print(": ");
  print(what);
  print(" at ");
  print_number(where);
  print("\n");
}

constexpr std::size_t kTickCount = sizeof(golden::kTicks) / sizeof(golden::kTicks[0]);

// ---- 1. planner ------------------------------------------------------------
firmware::FirmwarePlanner g_planner;

// The planner's map: exactly the case's world.
bool blocked_in(const target::PlannerCase& pc, int i) { return (pc.blocked_bits[i / 8] & (1u << (i % 8))) != 0; }
void load_world(const target::PlannerCase& pc) {
  g_planner.clear_map();
  for (int i = 0; i < firmware::kMapCells * firmware::kMapCells; ++i) {
    if (blocked_in(pc, i)) (void)g_planner.set_obstacle(Cell{i % firmware::kMapCells, i / firmware::kMapCells}, true);
  }
}

void check_planner() {
  std::uint64_t total = 0;
  for (std::size_t c = 0; c < sizeof(golden::kPlannerCases) / sizeof(golden::kPlannerCases[0]); ++c) {
    const target::PlannerCase& pc = golden::kPlannerCases[c];
    load_world(pc);
    SweepBudget budget;
    budget.sweeps = pc.sweeps;
    budget.until_converged = pc.sweeps == 0;
    instruction_counter_start();
    const PlanStatus status = g_planner.plan(pc.start, pc.goal, budget);
    const std::uint64_t instructions = instructions_elapsed();
    total += instructions;
    if (status != pc.status) fail("planner", "status", c);
    if (g_planner.last_sweeps().sweeps_run != pc.sweeps_run) fail("planner", "sweeps run", c);
    if (g_planner.path().size() != pc.path_size) {
      fail("planner", "path size", c);
    } else {
      for (std::size_t i = 0; i < pc.path_size; ++i) {
        const Cell cell = g_planner.path_cell(i);
        if (cell.x != pc.path_xy[2 * i] || cell.y != pc.path_xy[2 * i + 1]) {
          fail("planner", "path cell", c);
          break;
        }
      }
    }
    print("planner ");
    print(pc.name);
    print(": ");
    print(status == pc.status ? "ok" : "MISMATCH");
    print(", path ");
    print_number(g_planner.path().size());
    print(" cells, ");
    print_number(instructions);
    print(" instructions\n");
  }
  // The first world again, phase by phase (a full replan).
  const target::PlannerCase& pc = golden::kPlannerCases[0];
  load_world(pc);
  // Each phase's count from the end of the one before (the observer's own
  // few instructions included).
  std::uint64_t phase_instructions[4] = {0, 0, 0, 0};
  instruction_counter_start();
  (void)g_planner.plan(pc.start, pc.goal, SweepBudget{}, [&](PlanPhase phase) {
    phase_instructions[static_cast<std::size_t>(phase)] = instructions_elapsed();
    instruction_counter_start();
  });
  const std::uint64_t edt = phase_instructions[0];
  const std::uint64_t cdt = phase_instructions[1];
  const std::uint64_t sweeps = phase_instructions[2];
  const std::uint64_t path = phase_instructions[3];
  print("phase planner_office_instructions: edt+cspace ");
  print_number(edt);
  print(", cdt+reset ");
  print_number(cdt);
  print(", 2 sweeps ");
  print_number(sweeps);
  print(" (");
  print_number(sweeps / 2 / (g_planner.reachable_count() ? g_planner.reachable_count() : 1));
  print(" per cell), path ");
  print_number(path);
  print("\n");
  print("phase planner_worlds_instructions: ");
  print_number(total);
  print("\n");
}

// ---- 2. P2OS client decoding -------------------------------------------------
target::ReplayPort g_client_port;
hal::p2os::P2osClient g_client(g_client_port, hal::p2os::kP2dx);

bool same_readings(const SonarReading* got, std::size_t count, const target::RecordedTick& t) {
  if (count != t.reading_count) return false;
  for (std::size_t k = 0; k < count; ++k) {
    const target::RecordedReading& r = golden::kReadings[t.reading_offset + k];
    if (got[k].disc != r.disc || got[k].range_mm != r.range_mm || (got[k].valid ? 1 : 0) != r.valid) return false;
  }
  return true;
}

void check_client_decoding() {
  g_client.open(0);
  std::uint64_t total = 0;
  for (std::size_t k = 0; k < kTickCount; ++k) {
    const target::RecordedTick& t = golden::kTicks[k];
    if (!g_client_port.feed(golden::kRobotBytes + t.robot_offset, t.robot_count)) fail("p2os", "replay queue full", k);
    instruction_counter_start();
    g_client.service(t.time_us);
    SonarReading readings[32];
    std::size_t count = 0;
    (void)g_client.take_readings(readings, firmware::FirmwareLoop::NavigatorType::kMaxReadingsPerTick, count);
    const DriveState drive = g_client.state();
    total += instructions_elapsed();
    const bool link_up = g_client.link_state() == hal::p2os::LinkState::connected;
    if (link_up != (t.link_up != 0)) fail("p2os", "link state", k);
    if (drive.odometry.x_mm != t.x_mm || drive.odometry.y_mm != t.y_mm || drive.odometry.theta_deg != t.theta_deg) {
      fail("p2os", "odometry", k);
    }
    if (!same_readings(readings, count, t)) fail("p2os", "sonar readings", k);
  }
  print("phase p2os_decode_instructions: ");
  print_number(total);
  print(" over ");
  print_number(kTickCount);
  print(" ticks\n");
}

// ---- 3. the firmware tick ------------------------------------------------------
void print_parts(const std::uint64_t (&parts)[kTickPhaseCount]) {
  const char* names[kTickPhaseCount] = {" link_in ", ", mapping ", ", edt ",    ", bfs ",
                                        ", sweeps ", ", path ",    ", decide ", ", link_out "};
  for (int p = 0; p < kTickPhaseCount; ++p) {
    print(names[p]);
    print_number(parts[p]);
  }
}

target::ReplayPort g_port;
firmware::FirmwareRobot g_robot(g_port, hal::p2os::kP2dx);
firmware::FirmwareLoop g_firmware(g_robot);
std::uint32_t g_tick_instructions[kTickCount];

void check_firmware_ticks() {
  const NavigatorConfig config = firmware::firmware_navigator_config();
  if (g_firmware.configure(config) != ParamCheck::ok) fail("tick", "configuration", 0);
  g_firmware.start(0, firmware::firmware_origin(config));
  g_firmware.set_goal(golden::kRunGoal);
  std::uint64_t total = 0, worst = 0;
  std::size_t worst_tick = 0, worst_swept = 0, worst_map_cells = 0, worst_changed = 0;
  std::uint64_t worst_parts[kTickPhaseCount] = {};       // each part's worst over the run
  std::uint64_t worst_tick_parts[kTickPhaseCount] = {};  // the parts of the worst tick
  for (std::size_t k = 0; k < kTickCount; ++k) {
    const target::RecordedTick& t = golden::kTicks[k];
    if (!g_port.feed(golden::kRobotBytes + t.robot_offset, t.robot_count)) fail("tick", "replay queue full", k);
    g_port.clear_written();
    // Each part's count from the end of the one before (the observer's own
    // few instructions included).
    std::uint64_t parts[kTickPhaseCount] = {};
    std::uint64_t part_start = 0;
    instruction_counter_start();
    const app::FirmwareTick r = g_firmware.tick(t.time_us, [&](TickPhase phase) {
      const std::uint64_t now = instructions_elapsed();
      parts[static_cast<int>(phase)] = now - part_start;
      part_start = now;
    });
    const std::uint64_t instructions = instructions_elapsed();
    g_tick_instructions[k] = static_cast<std::uint32_t>(instructions);
    total += instructions;
    for (int p = 0; p < kTickPhaseCount; ++p) {
      if (parts[p] > worst_parts[p]) worst_parts[p] = parts[p];
    }
    if (instructions > worst) {
      for (int p = 0; p < kTickPhaseCount; ++p) worst_tick_parts[p] = parts[p];
      worst = instructions;
      worst_tick = k;
      worst_swept = g_firmware.navigator().planner().reachable_count();
      worst_map_cells = g_firmware.navigator().planner().last_map_update_cells();
      worst_changed = r.output.cells_changed;
    }
    if (r.output.translation_mm_s != t.translation_mm_s || r.output.rotation_deg_s != t.rotation_deg_s) {
      fail("tick", "wheel command", k);
    }
    if (r.output.state != t.state || r.output.plan_status != t.plan_status) fail("tick", "navigator state", k);
    if (r.output.cells_changed != t.cells_changed) fail("tick", "map cells changed", k);
    if (!same_readings(r.readings, r.reading_count, t)) fail("tick", "sonar readings", k);
    bool same_bytes = !g_port.written_overflowed() && g_port.written_count() == t.client_count;
    for (std::size_t i = 0; same_bytes && i < t.client_count; ++i) {
      same_bytes = g_port.written()[i] == golden::kClientBytes[t.client_offset + 1 + i];
    }
    if (!same_bytes) fail("tick", "bytes sent to the robot", k);
  }
  // Median by counting sort over a coarse scale would lose precision; the
  // run is a few hundred ticks, so a bounded insertion sort is cheap.
  for (std::size_t i = 1; i < kTickCount; ++i) {
    const std::uint32_t v = g_tick_instructions[i];
    std::size_t j = i;
    for (; j > 0 && g_tick_instructions[j - 1] > v; --j) g_tick_instructions[j] = g_tick_instructions[j - 1];
    g_tick_instructions[j] = v;
  }
  const bool arrived = g_firmware.navigator().state() == NavigatorState::arrived;
  if (!arrived) fail("tick", "the replayed run did not arrive", kTickCount);
  print("phase firmware_tick_instructions: ");
  print_number(total);
  print(" over ");
  print_number(kTickCount);
  print(" ticks, median ");
  print_number(g_tick_instructions[kTickCount / 2]);
  print(", worst at tick ");
  print_number(worst_tick);
  print(" (");
  print_number(worst_changed);
  print(" map cells changed, ");
  print_number(worst_map_cells);
  print(" cells of map update, ");
  print_number(worst_swept);
  print(" cells swept)");
  print("\nphase tick_parts_worst:");
  print_parts(worst_parts);
  print("\nphase worst_tick_parts:");
  print_parts(worst_tick_parts);
  print("\ntick_instructions_max: ");
  print_number(worst);
  print("\n");
}

// ---- 4. a goal change on the fully known office ------------------------------
// The robot has driven to a goal with the whole office mapped (the EDT and
// C-space done, the field warm) and is sent back: the decision after the
// goal change sweeps a cleared field over the whole map, the worst case a
// user meets on a known map. The planner's part of that tick, with the
// navigator's parameters and budget.
void check_goal_change() {
  const NavigatorConfig config = firmware::firmware_navigator_config();
  const target::PlannerCase& pc = golden::kPlannerCases[0];
  if (g_planner.set_params(navigator_planner_params(config)) != ParamCheck::ok) fail("goal change", "parameters", 0);
  load_world(pc);
  g_planner.commit_map_edits();
  const Cell there = golden::kRunGoal;
  const Cell back = firmware::kFirmwareStart;
  for (int decision = 0; decision < 8; ++decision) {
    if (g_planner.plan(back, there, config.budget) != PlanStatus::ok) fail("goal change", "the way there", 0);
  }
  std::uint64_t phase_instructions[4] = {0, 0, 0, 0};
  instruction_counter_start();
  const PlanStatus status = g_planner.plan(there, back, config.budget, [&](PlanPhase phase) {
    phase_instructions[static_cast<std::size_t>(phase)] = instructions_elapsed();
    instruction_counter_start();
  });
  if (status != PlanStatus::ok && status != PlanStatus::path_too_long) fail("goal change", "the way back", 0);
  const std::uint64_t total =
      phase_instructions[0] + phase_instructions[1] + phase_instructions[2] + phase_instructions[3];
  print("phase goal_change_office_instructions: map ");
  print_number(phase_instructions[0]);
  print(", cdt+clear ");
  print_number(phase_instructions[1]);
  print(", ");
  print_number(g_planner.last_sweeps().sweeps_run);
  print(" sweeps ");
  print_number(phase_instructions[2]);
  print(" over ");
  print_number(g_planner.reachable_count());
  print(" cells, path ");
  print_number(phase_instructions[3]);
  print("\ngoal_change_instructions: ");
  print_number(total);
  print("\n");

  // A large map edit on the way back: the navigator's forgetting (a search
  // that failed clears what was mapped within 1 m, then 2 m, ...) here
  // clears every obstacle within 2 m of the robot, and the next decision
  // redoes the EDT window, the BFS and a cold field. Measured after a few
  // decisions on the way back, with the robot where it started them.
  for (int decision = 0; decision < 4; ++decision) (void)g_planner.plan(there, back, config.budget);
  std::size_t cleared = 0;
  for (int y = there.y - 20; y <= there.y + 20; ++y) {
    for (int x = there.x - 20; x <= there.x + 20; ++x) {
      const int i = y * firmware::kMapCells + x;
      const bool inside = x >= 0 && y >= 0 && x < firmware::kMapCells && y < firmware::kMapCells;
      if (!inside || (x - there.x) * (x - there.x) + (y - there.y) * (y - there.y) > 400) continue;
      if (blocked_in(pc, i)) {
        (void)g_planner.set_obstacle(Cell{x, y}, false);
        ++cleared;
      }
    }
  }
  std::uint64_t edit_phases[4] = {0, 0, 0, 0};
  instruction_counter_start();
  const PlanStatus edit_status = g_planner.plan(there, back, config.budget, [&](PlanPhase phase) {
    edit_phases[static_cast<std::size_t>(phase)] = instructions_elapsed();
    instruction_counter_start();
  });
  if (edit_status != PlanStatus::ok && edit_status != PlanStatus::path_too_long) fail("map edit", "the way back", 0);
  print("phase map_edit_office_instructions: ");
  print_number(cleared);
  print(" obstacle cells cleared within 2 m, map ");
  print_number(edit_phases[0]);
  print(", cdt+reset ");
  print_number(edit_phases[1]);
  print(", sweeps ");
  print_number(edit_phases[2]);
  print(", path ");
  print_number(edit_phases[3]);
  print("\nmap_edit_instructions: ");
  print_number(edit_phases[0] + edit_phases[1] + edit_phases[2] + edit_phases[3]);
  print("\n");
}

}  // namespace

extern "C" int app_main() {
  print("safepath on-target tests (" __VERSION__ ")\n");
  check_planner();
  check_client_decoding();
  check_firmware_ticks();
  check_goal_change();
  print(g_failures == 0 ? "RESULT: PASS\n" : "RESULT: FAIL (");
  if (g_failures != 0) {
    print_signed(g_failures);
    print(" mismatches)\n");
  }
  return g_failures == 0 ? 0 : 1;
}

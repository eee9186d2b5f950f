// Compiled with -fno-exceptions -fno-rtti: every core header must build so.
#include "core/math/elementary.h"
#include "core/plan/cdt.h"
#include "core/plan/distance_transform.h"
#include "core/plan/ext_float.h"
#include "core/plan/grid.h"
#include "core/plan/hnn_field.h"
#include "core/plan/hnn_params.h"
#include "core/plan/path.h"
#include "core/plan/planner.h"
#include "core/plan/status.h"

namespace {
// Instantiate the templates so their bodies are compiled, not only parsed.
safepath::Planner<16, 12> g_planner;
}  // namespace

int safepath_freestanding_check() {
  const auto status = g_planner.plan({0, 0}, {15, 11}, safepath::SweepBudget{});
  return static_cast<int>(status);
}

#include "hal/clock.h"
#include "hal/drive.h"
#include "hal/p2os/client.h"
#include "hal/p2os/commands.h"
#include "hal/p2os/packet.h"
#include "hal/p2os/robot_params.h"
#include "hal/p2os/sip.h"
#include "hal/serial_port.h"
#include "hal/sonar.h"

namespace {
class NullPort final : public safepath::hal::SerialPort {
 public:
  safepath::hal::SerialResult read(std::uint8_t*, std::size_t) override { return {}; }
  safepath::hal::SerialResult write(const std::uint8_t*, std::size_t size) override {
    return {safepath::hal::SerialStatus::ok, size};
  }
};
NullPort g_port;
safepath::hal::p2os::P2osClient g_client(g_port, safepath::hal::p2os::kP2dx);
}  // namespace

int safepath_freestanding_client_check() {
  g_client.open(0);
  g_client.service(1000);
  return static_cast<int>(g_client.link_state());
}

#include "core/app/firmware_loop.h"
#include "core/app/mission.h"
#include "core/nav/follower.h"
#include "core/nav/grid_pose.h"
#include "core/nav/navigator.h"
#include "core/nav/occupancy_grid.h"
#include "core/nav/proximity_guard.h"

namespace {
safepath::Navigator<24, 24> g_navigator;
}

int safepath_freestanding_navigator_check() {
  g_navigator.configure(safepath::NavigatorConfig{});
  g_navigator.set_goal({20, 20});
  safepath::NavigatorInput in;
  in.link_up = true;
  return static_cast<int>(g_navigator.tick(in).state);
}

int safepath_freestanding_mission_check() {
  safepath::app::MissionSpec spec;
  (void)safepath::app::parse_mission("image --goal 3,4", spec);
  safepath::app::MissionProgress progress;
  (void)progress.begin(spec, 0);
  return static_cast<int>(progress.step(safepath::NavigatorState::arrived, true, 1).new_goal);
}

#include "core/app/firmware_config.h"
#include "port_posix/explore/grid_explorer.h"

namespace {
// The firmware's own configurations (compact planners, fixed-point and
// paged-float potentials).
safepath::Planner<24, 24, 64, 15, safepath::PlannerMemory::compact> g_compact_planner;
safepath::Planner<24, 24, 64, 15, safepath::PlannerMemory::compact_fpu> g_compact_fpu_planner;
safepath::GridExplorer<24, 24> g_explorer;
}  // namespace

int safepath_freestanding_compact_check() {
  const auto status = g_compact_planner.plan({1, 1}, {20, 20}, safepath::SweepBudget{});
  const auto fpu_status = g_compact_fpu_planner.plan({1, 1}, {20, 20}, safepath::SweepBudget{});
  return static_cast<int>(status) + static_cast<int>(fpu_status) +
         static_cast<int>(sizeof(safepath::firmware::FirmwarePlanner) > 0);
}

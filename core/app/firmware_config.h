// The microcontroller configuration: the paper's 10 m x 10 m at 0.1 m as
// 100 x 100 cells, a compact planner (the paged-float potential on cores
// with a single-precision FPU, the fixed-point one elsewhere), a 1024-cell
// path buffer (the follower needs only the first cells; a longer path is
// followed by its prefix). The firmware image, the on-target tests and the
// host program that records their golden data (for both potentials) all
// use these types.
#pragma once

#include "core/app/firmware_loop.h"
#include "core/nav/navigator.h"
#include "core/plan/planner.h"
#include "hal/p2os/client.h"

namespace safepath::firmware {

constexpr int kMapCells = 100;
constexpr std::size_t kMaxPathCells = 1024;
constexpr int kMaxSafeDistanceCells = 15;
// __ARM_FP bit 2: single-precision hardware floating point (ACLE).
#if defined(__ARM_FP) && (__ARM_FP & 4)
#define SAFEPATH_FIRMWARE_FPU 1
constexpr PlannerMemory kFirmwareMemory = PlannerMemory::compact_fpu;
#else
#define SAFEPATH_FIRMWARE_FPU 0
constexpr PlannerMemory kFirmwareMemory = PlannerMemory::compact;
#endif
template <PlannerMemory Memory>
using FirmwarePlannerFor = Planner<kMapCells, kMapCells, kMaxPathCells, kMaxSafeDistanceCells, Memory>;
// The robot: a Pioneer 2 over P2OS on one serial port (the client is the
// link, the sonar and the drive). Another robot replaces this type.
using FirmwareRobot = hal::p2os::P2osClient;
// The unseen-space speed limit (core/nav/unseen_space.h) and the heading
// sweep with a front disc dead (NavigatorConfig::dead_front_scan_deg_s) are
// built in everywhere but the Cortex-M0+ (compact): they need about 2.2 KB
// and 300 B of flash there, where 76 B are left (README, "Budgets").
template <PlannerMemory Memory>
using FirmwareNavigatorFor = Navigator<kMapCells, kMapCells, FirmwarePlannerFor<Memory>,
                                       Memory != PlannerMemory::compact, Memory != PlannerMemory::compact>;
template <PlannerMemory Memory>
using FirmwareLoopFor = app::FirmwareLoop<FirmwareNavigatorFor<Memory>, FirmwareRobot, FirmwareRobot, FirmwareRobot>;
using FirmwarePlanner = FirmwarePlannerFor<kFirmwareMemory>;
using FirmwareLoop = FirmwareLoopFor<kFirmwareMemory>;

// The navigator's settings on the microcontrollers: the defaults, but
//  - the paper's network (ku = 0): the firmware planner is built without
//    the unknown-space weights (Planner's UnknownCost), whose second
//    coefficient half read by each cell's proven bit cost the M4F's first
//    plan on an unknown office 2.49 M instructions with ku = 1 (README,
//    "The way back"); the host keeps ku = 1;
//  - one sweep per decision (the host keeps the paper's 2): the field is
//    kept between ticks and has no local maxima after one sweep, and it
//    brought the worst tick within budget on both cores (README, "Budgets").
inline NavigatorConfig firmware_navigator_config() {
  NavigatorConfig config;
  config.hnn.ku = 0.0;
  config.budget.sweeps = 1;
  return config;
}

// The paper's S: the robot starts at cell (5, 5), facing +x.
constexpr Cell kFirmwareStart{5, 5};
inline GridPose firmware_origin(const NavigatorConfig& config) {
  return GridPose{(kFirmwareStart.x + 0.5) * config.resolution_m, (kFirmwareStart.y + 0.5) * config.resolution_m, 0.0};
}

}  // namespace safepath::firmware

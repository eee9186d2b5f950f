// The microcontroller configuration: the paper's 10 m x 10 m at 0.1 m as
// 100 x 100 cells, the compact (fixed-point) planner, a 1024-cell path
// buffer (the follower needs only the first cells; a longer path is
// followed by its prefix). The firmware image, the on-target tests and the
// host program that records their golden data all use these types.
#pragma once

#include "core/planner.h"
#include "hal/firmware_loop.h"

namespace safepath::firmware {

constexpr int kMapCells = 100;
constexpr std::size_t kMaxPathCells = 1024;
constexpr int kMaxSafeDistanceCells = 15;
using FirmwarePlanner = Planner<kMapCells, kMapCells, kMaxPathCells, kMaxSafeDistanceCells, PlannerMemory::compact>;
using FirmwareLoop = hal::FirmwareLoop<kMapCells, kMapCells, FirmwarePlanner>;

// The paper's S: the robot starts at cell (5, 5), facing +x.
inline GridPose firmware_origin(const NavigatorConfig& config) {
  return GridPose{5.5 * config.resolution_m, 5.5 * config.resolution_m, 0.0};
}

}  // namespace safepath::firmware

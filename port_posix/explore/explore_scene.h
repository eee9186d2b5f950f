// Pictures of an exploration: the true world, what the robot learned, and
// each leg's trajectory in its own colour.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/plan/grid.h"
#include "port_posix/maps/grid_map.h"
#include "port_posix/output/svg_scene.h"

namespace safepath::posix {

// known(c): the robot's own map says obstacle. leg_starts[k]: index in
// `trajectory` where leg k begins.
SvgScene explore_scene(const GridMap& world, const std::function<bool(Cell)>& known,
                       const std::vector<Cell>& trajectory, const std::vector<std::size_t>& leg_starts, Cell start,
                       Cell goal, const std::string& title);

// The true world's obstacle distance per cell (exact EDT, border as wall).
std::vector<double> world_clearance(const GridMap& world);

}  // namespace safepath::posix

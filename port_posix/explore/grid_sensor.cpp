#include "port_posix/explore/grid_sensor.h"

#include <cmath>
#include <cstdlib>

namespace safepath::posix {

GridSensor::GridSensor(const GridMap& world, double radius_cells, SenseMode mode)
    : world_(world), radius_(radius_cells), mode_(mode) {}

// Bresenham line from cell centre to cell centre: `to` is visible when no
// cell strictly between them is an obstacle.
bool GridSensor::visible(Cell from, Cell to) const {
  int x = from.x;
  int y = from.y;
  const int dx = std::abs(to.x - from.x);
  const int dy = -std::abs(to.y - from.y);
  const int sx = from.x < to.x ? 1 : -1;
  const int sy = from.y < to.y ? 1 : -1;
  int error = dx + dy;
  for (;;) {
    if (x == to.x && y == to.y) return true;
    if ((x != from.x || y != from.y) && world_.is_blocked(x, y)) return false;
    const int e2 = 2 * error;
    if (e2 >= dy) {
      error += dy;
      x += sx;
    }
    if (e2 <= dx) {
      error += dx;
      y += sy;
    }
  }
}

const std::vector<CellObservation>& GridSensor::sense(Cell at) {
  observations_.clear();
  const int reach = static_cast<int>(std::floor(radius_));
  const double radius_sq = radius_ * radius_;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const Cell c{at.x + dx, at.y + dy};
      if (c.x < 0 || c.y < 0 || c.x >= world_.width || c.y >= world_.height) continue;
      if (static_cast<double>(dx * dx + dy * dy) > radius_sq) continue;
      if (mode_ == SenseMode::line_of_sight && !visible(at, c)) continue;
      observations_.push_back({c, world_.is_blocked(c.x, c.y)});
    }
  }
  return observations_;
}

}  // namespace safepath::posix

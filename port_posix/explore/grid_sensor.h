// Simulated range sensing on the true world for `safepath explore`: every
// cell within a radius, either in line of sight (a wall hides what is behind
// it) or through walls (a disc).
#pragma once

#include <vector>

#include "port_posix/explore/grid_explorer.h"
#include "port_posix/maps/grid_map.h"

namespace safepath::posix {

enum class SenseMode { line_of_sight, disc };

class GridSensor {
 public:
  GridSensor(const GridMap& world, double radius_cells, SenseMode mode);
  // What the robot at `at` senses now (true occupancy of each sensed cell).
  const std::vector<CellObservation>& sense(Cell at);

 private:
  bool visible(Cell from, Cell to) const;

  const GridMap& world_;
  double radius_;
  SenseMode mode_;
  std::vector<CellObservation> observations_;
};

}  // namespace safepath::posix

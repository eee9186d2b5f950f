// The paper's Fig. 2 style picture of a plan: obstacles, the potential ln(x)
// as a colour map with contour lines, start, goal and the path.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/plan/grid.h"
#include "port_posix/output/svg_scene.h"

namespace safepath::posix {

constexpr int kContourLevels = 24;

template <typename P>
SvgScene field_scene(const P& planner, Cell start, Cell goal, const std::string& title) {
  SvgScene scene;
  scene.width_cells = planner.width();
  scene.height_cells = planner.height();
  scene.title = title;
  const std::size_t cells = static_cast<std::size_t>(scene.width_cells) * scene.height_cells;
  std::vector<double> values(cells, -HUGE_VAL);
  double low = HUGE_VAL;
  double high = -HUGE_VAL;
  for (int y = 0; y < scene.height_cells; ++y) {
    for (int x = 0; x < scene.width_cells; ++x) {
      const double v = planner.log_potential(Cell{x, y});
      values[static_cast<std::size_t>(y) * scene.width_cells + x] = v;
      if (std::isfinite(v)) {
        low = std::min(low, v);
        high = std::max(high, v);
      }
    }
  }
  scene.raster_rgb.resize(cells * 3);
  for (int y = 0; y < scene.height_cells; ++y) {
    for (int x = 0; x < scene.width_cells; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * scene.width_cells + x;
      std::uint8_t* rgb = &scene.raster_rgb[i * 3];
      const Cell c{x, y};
      if (planner.obstacle(c)) {
        rgb[0] = rgb[1] = rgb[2] = 20;
      } else if (planner.blocked(c)) {
        rgb[0] = rgb[1] = rgb[2] = 110;  // grown C-space
      } else if (!std::isfinite(values[i]) || !(high > low)) {
        rgb[0] = rgb[1] = rgb[2] = 200;  // free but not connected to the goal
      } else {
        colour_ramp((values[i] - low) / (high - low), rgb);
      }
    }
  }
  if (high > low) {
    std::vector<double> levels;
    for (int k = 1; k < kContourLevels; ++k) levels.push_back(low + (high - low) * k / kContourLevels);
    scene.contours = contour_segments(scene.width_cells, scene.height_cells, values, levels);
  }
  SvgScene::Polyline path;
  path.colour = "#e8202a";
  path.label = "path";
  for (std::size_t i = 0; i < planner.path().size(); ++i) {
    const Cell c = planner.path_cell(i);
    path.points.push_back({c.x + 0.5, c.y + 0.5});
  }
  scene.polylines.push_back(path);
  scene.markers.push_back({{start.x + 0.5, start.y + 0.5}, "#30d030", "S"});
  scene.markers.push_back({{goal.x + 0.5, goal.y + 0.5}, "#ff8c00", "G"});
  return scene;
}

}  // namespace safepath::posix

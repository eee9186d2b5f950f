#include "port_posix/explore/explore_scene.h"

#include "port_posix/cli/planner_capacity.h"

namespace safepath::posix {

SvgScene explore_scene(const GridMap& world, const std::function<bool(Cell)>& known,
                       const std::vector<Cell>& trajectory, const std::vector<std::size_t>& leg_starts, Cell start,
                       Cell goal, const std::string& title) {
  static const char* kLegColours[] = {"#e8202a", "#1f6fd6", "#2aa84a", "#d67b1f", "#8e44ad", "#17a2b8"};
  SvgScene scene;
  scene.width_cells = world.width;
  scene.height_cells = world.height;
  scene.title = title;
  scene.raster_rgb.resize(static_cast<std::size_t>(world.width) * world.height * 3);
  for (int y = 0; y < world.height; ++y) {
    for (int x = 0; x < world.width; ++x) {
      std::uint8_t* rgb = &scene.raster_rgb[(static_cast<std::size_t>(y) * world.width + x) * 3];
      const bool learned = known(Cell{x, y});
      const bool real = world.is_blocked(x, y);
      std::uint8_t v = 255;
      if (learned)
        v = 25;  // learned obstacle
      else if (real)
        v = 190;  // obstacle the robot never saw
      rgb[0] = rgb[1] = rgb[2] = v;
      if (learned && !real) {  // a false obstacle (not in simulation, but shown if it happens)
        rgb[0] = 200;
        rgb[1] = 40;
        rgb[2] = 40;
      }
    }
  }
  for (std::size_t leg = 0; leg < leg_starts.size(); ++leg) {
    const std::size_t begin = leg_starts[leg];
    const std::size_t end = leg + 1 < leg_starts.size() ? leg_starts[leg + 1] + 1 : trajectory.size();
    SvgScene::Polyline line;
    line.colour = kLegColours[leg % 6];
    line.label = "leg " + std::to_string(leg + 1);
    line.width_cells = 0.35;
    for (std::size_t i = begin; i < end && i < trajectory.size(); ++i) {
      line.points.push_back({trajectory[i].x + 0.5, trajectory[i].y + 0.5});
    }
    scene.polylines.push_back(line);
  }
  scene.markers.push_back({{start.x + 0.5, start.y + 0.5}, "#30d030", "S"});
  scene.markers.push_back({{goal.x + 0.5, goal.y + 0.5}, "#ff8c00", "G"});
  return scene;
}

std::vector<double> world_clearance(const GridMap& world) {
  return with_planner_for(world.width, world.height, [&](auto& planner) {
    planner.keep_exact_distances(true);  // clearances far from walls too
    load_obstacles(planner, world);
    planner.commit_map_edits();
    std::vector<double> out(static_cast<std::size_t>(world.width) * world.height);
    for (int y = 0; y < world.height; ++y)
      for (int x = 0; x < world.width; ++x)
        out[static_cast<std::size_t>(y) * world.width + x] = planner.clearance(Cell{x, y});
    return out;
  });
}

}  // namespace safepath::posix

#include "port_posix/explore/exploration.h"

namespace safepath::posix {

double LegReport::replan_us_median() const {
  if (replan_us.empty()) return 0.0;
  std::vector<double> v = replan_us;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double LegReport::replan_us_max() const {
  return replan_us.empty() ? 0.0 : *std::max_element(replan_us.begin(), replan_us.end());
}

std::string explore_status_name(PlanStatus status) {
  switch (status) {
    case PlanStatus::no_path:
      return "unreachable";
    case PlanStatus::start_blocked:
      return "start_blocked";
    case PlanStatus::goal_blocked:
      return "goal_blocked";
    case PlanStatus::bad_params:
      return "bad_params";
    case PlanStatus::out_of_bounds:
      return "out_of_bounds";
    case PlanStatus::path_too_long:
      return "path_too_long";
    case PlanStatus::ok:
      return "reached";
  }
  return "unknown";
}

int move_direction(Cell from, Cell to) {
  for (int k = 0; k < kNeighbourCount; ++k) {
    if (from.x + kDirectionDx[k] == to.x && from.y + kDirectionDy[k] == to.y) return k;
  }
  return -1;
}

}  // namespace safepath::posix

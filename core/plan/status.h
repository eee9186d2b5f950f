// Outcome of a planning request, returned as a value (no exceptions in core/).
#pragma once

namespace safepath {

enum class PlanStatus : unsigned char {
  ok,             // a path from start to goal is in the path buffer
  no_path,        // start and goal are free but not connected
  start_blocked,  // start cell is an obstacle or inside the grown C-space
  goal_blocked,   // goal cell is an obstacle or inside the grown C-space
  out_of_bounds,  // start or goal lies outside the grid
  bad_params,     // HNN parameters rejected; see ParamCheck for the rule
  path_too_long,  // the path exists but does not fit the path buffer
};

constexpr const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::ok:
      return "ok";
    case PlanStatus::no_path:
      return "no_path";
    case PlanStatus::start_blocked:
      return "start_blocked";
    case PlanStatus::goal_blocked:
      return "goal_blocked";
    case PlanStatus::out_of_bounds:
      return "out_of_bounds";
    case PlanStatus::bad_params:
      return "bad_params";
    case PlanStatus::path_too_long:
      return "path_too_long";
  }
  return "unknown";
}

}  // namespace safepath

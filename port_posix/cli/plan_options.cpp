#include "port_posix/cli/plan_options.h"

#include "port_posix/cli/commands.h"

namespace safepath::posix {

bool parse_hnn_option(const std::string& option, Arguments& args, HnnParams& params, MapLoadOptions& map_options) {
  double* target = nullptr;
  if (option == "--A")
    target = &params.A;
  else if (option == "--m")
    target = &params.m;
  else if (option == "--I")
    target = &params.I;
  else if (option == "--ks")
    target = &params.ks;
  else if (option == "--dsafe")
    target = &params.dsafe_cells;
  else if (option == "--ku")
    target = &params.ku;
  else if (option == "--robot-radius")
    target = &params.robot_radius_cells;
  else if (option == "--pgm-threshold")
    target = &map_options.pgm_threshold;
  if (!target) return false;
  std::string text;
  if (!args.value_of(option, text)) return true;
  if (!parse_double(text, *target)) args.fail(option + " needs a number, got '" + text + "'");
  if (target == &map_options.pgm_threshold && !(*target > 0.0 && *target <= 1.0)) {
    args.fail("--pgm-threshold must be in (0, 1]");
  }
  return true;
}

bool parse_query_option(const std::string& option, Arguments& args, MapQuery& query) {
  if (option == "--map") {
    args.value_of(option, query.map_path);
    return true;
  }
  if (option != "--start" && option != "--goal") return false;
  const bool is_start = option == "--start";
  std::string value;
  if (!args.value_of(option, value)) return true;
  if (!parse_cell(value, is_start ? query.start : query.goal))
    args.fail(option + " needs X,Y integers, got '" + value + "'");
  (is_start ? query.have_start : query.have_goal) = true;
  return true;
}

std::string missing_query_part(const MapQuery& query) {
  if (query.map_path.empty()) return "--map is required";
  if (!query.have_start) return "--start is required";
  if (!query.have_goal) return "--goal is required";
  return {};
}

int query_options_outcome(const Arguments& args, const MapQuery& query, const char* command) {
  if (args.help_shown()) return kExitOk;
  if (!args.error().empty()) return command_usage_error(command, args.error());
  const std::string missing = missing_query_part(query);
  if (!missing.empty()) return command_usage_error(command, missing);
  return -1;
}

// The network's gains, shared by every command that takes them.
#define SAFEPATH_NETWORK_GAINS_HELP                                                                              \
  "  --A a              negative feedback gain (default 32; must exceed 8*m)\n"                                  \
  "  --m m              lateral gain (default 1)\n"                                                              \
  "  --I i              external input at the goal (default 1)\n"                                                \
  "  --ks k             safety strength, extra cost ~ ks/d per cell near walls (default 5; 0 = shortest path)\n" \
  "  --dsafe d          safety acts within d cells of an obstacle (default 5)\n"                                 \
  "  --ku u             unknown-space strength: a cell the robot has not driven through\n"

const char* hnn_options_help() {
  return SAFEPATH_NETWORK_GAINS_HELP
      "                     costs about (1 + u) times as much (default 1 where a robot drives:\n"
      "                     demo, run; 0 for plan, bench and explore, which have no trail)\n"
      "  --robot-radius r   block cells closer than r cells to an obstacle (default 0)\n"
      "  --pgm-threshold t  PGM pixels darker than t*maxval are obstacles (default 0.5)\n";
}

const char* network_options_help() {
  return SAFEPATH_NETWORK_GAINS_HELP
      "                     costs about (1 + u) times as much (default 1; 0 with --firmware-config)\n";
}
#undef SAFEPATH_NETWORK_GAINS_HELP

bool wants_firmware_config(int argc, char** argv, int first) {
  for (int k = first; k < argc; ++k) {
    if (std::string(argv[k]) == "--firmware-config") return true;
  }
  return false;
}

namespace {
// The value of an option from 0 to `largest` into `target`; on a bad
// value `target` is left as it was and the error recorded ("needs 0 to
// <largest><unit>").
void read_bounded(const std::string& option, Arguments& args, double largest, const char* unit, double& target) {
  std::string value;
  double number = 0;
  if (!args.value_of(option, value)) return;
  if (!parse_double(value, number) || number < 0 || number > largest) {
    args.fail(option + " needs 0 to " + std::to_string(static_cast<int>(largest)) + unit);
    return;
  }
  target = number;
}
}  // namespace

bool parse_robot_option(const std::string& option, Arguments& args, NavigatorConfig& navigator) {
  if (option == "--margin-to-surface") {
    navigator.margin_to_surface = true;
  } else if (option == "--margin-to-centre") {
    navigator.margin_to_surface = false;
  } else if (option == "--margin-mm") {
    read_bounded(option, args, 500, "", navigator.clearance_margin_mm);
  } else if (option == "--margin-strength") {
    read_bounded(option, args, 100, " (extra steps per cell)", navigator.surface_margin_strength);
  } else if (option == "--guard-mm") {
    read_bounded(option, args, 500, "", navigator.guard.guard_margin_mm);
  } else if (option == "--unseen-speed") {
    read_bounded(option, args, 1000, " (mm/s)", navigator.unseen.speed_mm_s);
  } else if (option == "--trail-credit-m") {
    read_bounded(option, args, 10, " (m)", navigator.trail_credit_m);
  } else if (option == "--himm-threshold") {
    std::string value;
    unsigned long threshold = 0;
    if (!args.value_of(option, value)) return true;
    if (!parse_unsigned(value, threshold) || threshold < 1 || threshold > 15) {
      args.fail("--himm-threshold needs 1 to 15");
      return true;
    }
    navigator.himm.obstacle_threshold = static_cast<std::uint8_t>(threshold);
  } else {
    return false;
  }
  return true;
}

}  // namespace safepath::posix

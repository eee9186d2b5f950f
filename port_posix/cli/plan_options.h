// Options shared by the subcommands that plan on a map (plan, bench, explore).
#pragma once

#include <string>

#include "core/nav/navigator.h"
#include "core/plan/hnn_params.h"
#include "core/plan/planner.h"
#include "port_posix/cli/arguments.h"
#include "port_posix/maps/grid_map.h"

namespace safepath::posix {

// --map FILE --start X,Y --goal X,Y, as every map subcommand takes them.
struct MapQuery {
  std::string map_path;
  Cell start{-1, -1};
  Cell goal{-1, -1};
  bool have_start = false;
  bool have_goal = false;
};

// Consumes --map, --start or --goal if `option` is one; true when it was.
bool parse_query_option(const std::string& option, Arguments& args, MapQuery& query);
// The first missing piece of a query ("--map is required"), or empty.
std::string missing_query_part(const MapQuery& query);
// After a map-query command's option loop: the exit status when it must
// stop now (0 after --help, the usage status after an error or a missing
// part, reported as `safepath COMMAND: ...`), else -1 to go on.
int query_options_outcome(const Arguments& args, const MapQuery& query, const char* command);

// Consumes one HNN or map option if `option` is one (--A --m --I --ks --dsafe --ku
// --robot-radius --pgm-threshold); true when it was.
bool parse_hnn_option(const std::string& option, Arguments& args, HnnParams& params, MapLoadOptions& map_options);
// The network's options alone (no --robot-radius, which the navigator
// sets from the robot, and no --pgm-threshold): for eval, whose worlds are
// generated.
const char* network_options_help();
const char* hnn_options_help();

// --firmware-config, for the commands that drive the robot (demo, eval):
// start from the microcontroller images' navigator settings
// (firmware::firmware_navigator_config) instead of the host's. Looked for
// before the option loop, so the other options adjust it in any order.
bool wants_firmware_config(int argc, char** argv, int first);
// Its help lines (a macro: the help texts are single literals).
#define SAFEPATH_FIRMWARE_CONFIG_HELP                                                    \
  "  --firmware-config  the microcontroller images' navigator settings (ku 0, 1 sweep\n" \
  "                     per decision: core/app/firmware_config.h) on the host's planner\n"

// The robot's safety options, for the commands that drive it (demo, eval):
// --margin-mm, --margin-to-surface, --margin-to-centre, --margin-strength,
// --guard-mm, --unseen-speed, --trail-credit-m, --himm-threshold. True when
// `option` was one.
bool parse_robot_option(const std::string& option, Arguments& args, NavigatorConfig& navigator);
#define SAFEPATH_ROBOT_OPTIONS_HELP                                                             \
  "  --margin-mm D      clearance added to the 250 mm robot radius (default 50)\n"              \
  "  --margin-to-surface keep the margin to the nearest point of each obstacle cell wherever\n" \
  "                     there is room (the default): C-space to cell centres, the cells\n"      \
  "                     between a keep-out zone the path avoids unless the way round is\n"      \
  "                     longer (README, \"The closed-loop campaign\")\n"                        \
  "  --margin-to-centre the margin to each obstacle cell's centre only (no keep-out zone)\n"    \
  "  --margin-strength S extra steps each cell of the keep-out zone costs (default 10)\n"       \
  "  --guard-mm D       the closest the robot's disc may come to a remembered echo\n"           \
  "                     (the proximity guard; default 50)\n"                                    \
  "  --unseen-speed V   the fastest the robot drives towards space no echo and no pass of\n"    \
  "                     its body has shown free, mm/s (default 100; 0: no such limit)\n"        \
  "  --trail-credit-m L the follower counts up to L metres of path ahead on the robot's\n"      \
  "                     own trail as free (default 3; 0: the sonars alone)\n"                   \
  "  --himm-threshold T HIMM certainty from which a cell is an obstacle (1 to 15, default 4)\n"

}  // namespace safepath::posix

// Options shared by the subcommands that plan on a map (plan, bench, explore).
#pragma once

#include <string>

#include "core/hnn_params.h"
#include "core/planner.h"
#include "port_posix/cli/arguments.h"
#include "port_posix/maps/grid_map.h"

namespace safepath::posix {

// Consumes one HNN or map option if `option` is one (--A --m --I --ks --dsafe
// --robot-radius --pgm-threshold); true when it was.
bool parse_hnn_option(const std::string& option, Arguments& args, HnnParams& params, MapLoadOptions& map_options);
const char* hnn_options_help();

}  // namespace safepath::posix

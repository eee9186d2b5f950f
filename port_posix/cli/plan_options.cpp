#include "port_posix/cli/plan_options.h"

namespace safepath::posix {

bool parse_hnn_option(const std::string& option, Arguments& args, HnnParams& params, MapLoadOptions& map_options) {
  double* target = nullptr;
  if (option == "--A") target = &params.A;
  else if (option == "--m") target = &params.m;
  else if (option == "--I") target = &params.I;
  else if (option == "--ks") target = &params.ks;
  else if (option == "--dsafe") target = &params.dsafe_cells;
  else if (option == "--robot-radius") target = &params.robot_radius_cells;
  else if (option == "--pgm-threshold") target = &map_options.pgm_threshold;
  if (!target) return false;
  std::string text;
  if (!args.value_of(option, text)) return true;
  if (!parse_double(text, *target)) args.fail(option + " needs a number, got '" + text + "'");
  if (target == &map_options.pgm_threshold && !(*target > 0.0 && *target <= 1.0)) {
    args.fail("--pgm-threshold must be in (0, 1]");
  }
  return true;
}

const char* hnn_options_help() {
  return "  --A a              negative feedback gain (default 32; must exceed 8*m)\n"
         "  --m m              lateral gain (default 1)\n"
         "  --I i              external input at the goal (default 1)\n"
         "  --ks k             safety strength, extra cost ~ ks/d per cell near walls (default 5; 0 = shortest path)\n"
         "  --dsafe d          safety acts within d cells of an obstacle (default 5)\n"
         "  --robot-radius r   block cells closer than r cells to an obstacle (default 0)\n"
         "  --pgm-threshold t  PGM pixels darker than t*maxval are obstacles (default 0.5)\n";
}

}  // namespace safepath::posix

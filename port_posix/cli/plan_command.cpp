// safepath plan: one off-line plan on a map file.
#include <cstdio>
#include <fstream>
#include <string>

#include "core/plan/planner.h"
#include "port_posix/cli/arguments.h"
#include "port_posix/cli/commands.h"
#include "port_posix/cli/plan_options.h"
#include "port_posix/cli/planner_capacity.h"
#include "port_posix/cli/timed_plan.h"
#include "port_posix/maps/grid_map.h"
#include "port_posix/output/field_svg.h"
#include "port_posix/output/field_text.h"
#include "port_posix/output/json_writer.h"
#include "port_posix/output/printable.h"

namespace safepath::posix {
namespace {

struct PlanOptions {
  MapQuery query;
  HnnParams params;
  MapLoadOptions map_options;
  SweepBudget budget;
  bool json = false;
  std::string svg_path;
  std::string field_path;
};

void print_plan_help(std::FILE* out) {
  std::fprintf(out,
               "usage: safepath plan --map FILE --start X,Y --goal X,Y [options]\n"
               "\n"
               "Plans a safe path with the HNN planner on a MovingAI .map or PGM file.\n"
               "x = column, y = row, 0-based from the top-left cell.\n"
               "\n"
               "  --map FILE         MovingAI .map ('.', 'G', 'S' free) or PGM (dark = blocked)\n"
               "  --start X,Y        start cell\n"
               "  --goal X,Y         goal cell\n"
               "%s"
               "  --sweeps N         CDTGSIM sweeps (default 2, the paper's setting)\n"
               "  --converge         sweep until no potential rises by more than 1e-6 (relative)\n"
               "  --json             print one JSON object on stdout\n"
               "  --svg FILE         draw obstacles, potential, contours, start, goal and path\n"
               "  --field-out FILE   write ln(x) per cell as H lines of W numbers (-inf where x = 0)\n"
               "  -h, --help         this text\n"
               "\n"
               "Exit status: 0 path found; 1 no path, start or goal blocked; 2 bad usage,\n"
               "parameters or map file.\n",
               hnn_options_help());
}

int usage_error(const std::string& message) { return command_usage_error("plan", message); }

// Parses argv; returns -1 to go on, else the exit code.
int parse_plan_options(int argc, char** argv, PlanOptions& o) {
  Arguments args(argc, argv, 2);
  std::string option;
  while (args.next_option(option, print_plan_help)) {
    std::string value;
    if (parse_hnn_option(option, args, o.params, o.map_options)) continue;
    if (parse_query_option(option, args, o.query)) continue;
    if (option == "--sweeps") {
      unsigned long n = 0;
      if (!args.value_of(option, value)) break;
      if (!parse_unsigned(value, n) || n < 1 || n > 1000000) args.fail("--sweeps needs an integer from 1 to 1000000");
      o.budget.sweeps = static_cast<std::uint32_t>(n);
    } else if (option == "--converge") {
      o.budget.until_converged = true;
    } else if (option == "--json") {
      o.json = true;
    } else if (option == "--svg") {
      args.value_of(option, o.svg_path);
    } else if (option == "--field-out") {
      args.value_of(option, o.field_path);
    } else {
      args.fail("unknown option '" + option + "'");
    }
  }
  return query_options_outcome(args, o.query, "plan");
}

template <typename P>
int plan_on(P& planner, const GridMap& map, const PlanOptions& o) {
  load_obstacles(planner, map);
  const ParamCheck check = planner.set_params(o.params);
  if (check != ParamCheck::ok) {
    std::fprintf(stderr, "safepath plan: bad parameters: %s\n", to_message(check));
    if (o.json) {
      JsonWriter json;
      json.begin_object()
          .key("status")
          .value(to_string(PlanStatus::bad_params))
          .key("error")
          .value(to_message(check))
          .end_object();
      std::printf("%s\n", json.str().c_str());
    }
    return kExitUsage;
  }
  const TimedPlan result = timed_plan(planner, o.query.start, o.query.goal, o.budget);
  const bool found = result.status == PlanStatus::ok;
  if (o.json) {
    JsonWriter json;
    json.begin_object();
    json.key("status").value(to_string(result.status));
    json.key("path").begin_array();
    for (std::size_t i = 0; i < planner.path().size(); ++i) {
      const Cell c = planner.path_cell(i);
      json.begin_array().value(c.x).value(c.y).end_array();
    }
    json.end_array();
    if (found) {
      json.key("length").value(planner.path_length());
      json.key("min_clearance").value(planner.path_min_clearance());
    } else {
      json.key("length").null();
      json.key("min_clearance").null();
    }
    json.key("sweeps").value(static_cast<unsigned>(result.sweeps.sweeps_run));
    json.key("converged").value(result.sweeps.converged);
    json.key("cells").value(static_cast<std::size_t>(map.width) * map.height);
    json.key("reachable")
        .value(result.status == PlanStatus::out_of_bounds || result.status == PlanStatus::start_blocked ||
                       result.status == PlanStatus::goal_blocked
                   ? std::size_t{0}
                   : planner.reachable_count());
    json.key("timing_us").begin_object();
    json.key("edt").value(result.times.edt_us, 1);
    json.key("cdt").value(result.times.cdt_us, 1);
    json.key("sweeps").value(result.times.sweeps_us, 1);
    json.key("path").value(result.times.path_us, 1);
    json.key("total").value(result.times.total_us, 1);
    json.end_object();
    json.end_object();
    std::printf("%s\n", json.str().c_str());
  } else {
    std::printf("status: %s\n", to_string(result.status));
    if (found) {
      std::printf("path: %zu cells, length %.3f (octile), min clearance %.3f cells\n", planner.path().size(),
                  planner.path_length(), planner.path_min_clearance());
    }
    std::printf("sweeps: %u%s, map %dx%d, reachable cells %zu\n", result.sweeps.sweeps_run,
                result.sweeps.converged ? " (converged)" : "", map.width, map.height, planner.reachable_count());
    std::printf("time: edt %.0f us, cdt %.0f us, sweeps %.0f us, path %.0f us, total %.0f us\n", result.times.edt_us,
                result.times.cdt_us, result.times.sweeps_us, result.times.path_us, result.times.total_us);
  }
  std::string error;
  if (!o.svg_path.empty()) {
    std::ofstream svg(o.svg_path, std::ios::binary);
    svg << render_svg(field_scene(planner, o.query.start, o.query.goal, "safepath plan: " + o.query.map_path));
    if (!svg) {
      std::fprintf(stderr, "safepath plan: cannot write SVG file '%s'\n", o.svg_path.c_str());
      return kExitUsage;
    }
  }
  if (!o.field_path.empty() && !write_field_text(planner, o.field_path, error)) {
    std::fprintf(stderr, "safepath plan: %s\n", error.c_str());
    return kExitUsage;
  }
  if (!found) {
    std::fprintf(stderr, "safepath plan: %s\n", to_string(result.status));
    return kExitNoPath;
  }
  return kExitOk;
}

}  // namespace

int run_plan_command(int argc, char** argv) {
  PlanOptions o;
  const int parsed = parse_plan_options(argc, argv, o);
  if (parsed >= 0) return parsed;
  o.map_options.max_width = kLargestCapacity;
  o.map_options.max_height = kLargestCapacity;
  const MapLoadResult loaded = load_map_file(o.query.map_path, o.map_options);
  if (!loaded.ok) {
    std::fprintf(stderr, "safepath plan: %s\n", loaded.error.c_str());
    return kExitUsage;
  }
  const GridMap& map = loaded.map;
  for (const auto& [name, c] :
       {std::pair<const char*, Cell>{"start", o.query.start}, std::pair<const char*, Cell>{"goal", o.query.goal}}) {
    if (c.x < 0 || c.y < 0 || c.x >= map.width || c.y >= map.height) {
      return usage_error(std::string(name) + " " + cell_text(c.x, c.y) + " lies outside the " +
                         std::to_string(map.width) + "x" + std::to_string(map.height) + " map (cells 0.." +
                         std::to_string(map.width - 1) + ", 0.." + std::to_string(map.height - 1) + ")");
    }
  }
  return with_planner_for(loaded.map.width, loaded.map.height,
                          [&](auto& planner) { return plan_on(planner, loaded.map, o); });
}

}  // namespace safepath::posix

// safepath explore: the paper's on-line simulation in an unknown world.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "port_posix/cli/arguments.h"
#include "port_posix/cli/commands.h"
#include "port_posix/cli/plan_options.h"
#include "port_posix/cli/planner_capacity.h"
#include "port_posix/explore/exploration.h"
#include "port_posix/explore/explore_scene.h"
#include "port_posix/output/json_writer.h"

namespace safepath::posix {
namespace {

struct ExploreOptions {
  MapQuery query;
  HnnParams params;
  MapLoadOptions map_options;
  SweepBudget budget;
  ExploreSettings settings;
  bool json = false;
  std::string svg_path;
  std::string frames_dir;
};

void print_explore_help(std::FILE* out) {
  std::fprintf(out,
               "usage: safepath explore --map FILE --start X,Y --goal X,Y [options]\n"
               "\n"
               "Simulates the paper's on-line planning: the map file is the true world, the\n"
               "robot's own map starts empty (unknown = free). Each decision the robot senses\n"
               "every cell within the radius, re-plans with the budgeted CDTGSIM and moves one\n"
               "cell along the steepest-ascent path.\n"
               "\n"
               "  --map FILE          the true world (MovingAI .map or PGM)\n"
               "  --start X,Y         start cell S\n"
               "  --goal X,Y          goal cell G\n"
               "  --radius R          perception radius in cells (default 10)\n"
               "  --sense los|disc    los: walls hide what is behind them (default); disc: sense through walls\n"
               "  --sweeps N          CDTGSIM sweeps per decision (default 2)\n"
               "  --sweep-bound K     sweep only the cells up to K BFS classes beyond the robot's\n"
               "                      (default: every reachable cell, the paper's CDTGSIM)\n"
               "  --round-trip N      N legs: S->G, G->S, S->G, ... keeping the learned map (default 1)\n"
               "  --max-decisions N   give up a leg after N decisions (default 4 * cells)\n"
               "%s"
               "  --json              print one JSON object on stdout\n"
               "  --svg FILE          true world, learned map and each leg's trajectory\n"
               "  --frames DIR        one SVG per decision in DIR (created if missing)\n"
               "  -h, --help          this text\n"
               "\n"
               "Exit status: 0 every leg reached its goal; 1 goal unreachable, blocked or\n"
               "the decision limit hit; 2 bad usage, parameters or map file.\n",
               hnn_options_help());
}

int parse_explore_options(int argc, char** argv, ExploreOptions& o) {
  Arguments args(argc, argv, 2);
  std::string option;
  while (args.next_option(option, print_explore_help)) {
    std::string value;
    if (parse_hnn_option(option, args, o.params, o.map_options)) continue;
    unsigned long n = 0;
    if (parse_query_option(option, args, o.query)) continue;
    if (option == "--radius") {
      if (!args.value_of(option, value)) break;
      if (!parse_double(value, o.settings.radius_cells) || o.settings.radius_cells < 1.0 ||
          o.settings.radius_cells > 200.0) {
        args.fail("--radius needs a number from 1 to 200 (cells)");
      }
    } else if (option == "--sense") {
      if (!args.value_of(option, value)) break;
      if (value == "los")
        o.settings.sense = SenseMode::line_of_sight;
      else if (value == "disc")
        o.settings.sense = SenseMode::disc;
      else
        args.fail("--sense needs 'los' or 'disc'");
    } else if (option == "--sweeps") {
      if (!args.value_of(option, value)) break;
      if (!parse_unsigned(value, n) || n < 1 || n > 100000) args.fail("--sweeps needs an integer from 1 to 100000");
      o.budget.sweeps = static_cast<std::uint32_t>(n);
    } else if (option == "--sweep-bound") {
      if (!args.value_of(option, value)) break;
      if (!parse_unsigned(value, n) || n > 1000000)
        args.fail("--sweep-bound needs an integer from 0 to 1000000 (BFS classes)");
      o.budget.classes_beyond_start = static_cast<std::uint32_t>(n);
    } else if (option == "--round-trip") {
      if (!args.value_of(option, value)) break;
      if (!parse_unsigned(value, n) || n < 1 || n > 1000) args.fail("--round-trip needs an integer from 1 to 1000");
      o.settings.legs = static_cast<int>(n);
    } else if (option == "--max-decisions") {
      if (!args.value_of(option, value)) break;
      if (!parse_unsigned(value, n) || n < 1) args.fail("--max-decisions needs a positive integer");
      o.settings.step_cap = n;
    } else if (option == "--json") {
      o.json = true;
    } else if (option == "--svg") {
      args.value_of(option, o.svg_path);
    } else if (option == "--frames") {
      args.value_of(option, o.frames_dir);
    } else {
      args.fail("unknown option '" + option + "'");
    }
  }
  return query_options_outcome(args, o.query, "explore");
}

template <int W, int H>
int explore_with(const GridMap& world, const ExploreOptions& o) {
  HnnAgent<W, H> agent(o.params, o.budget);
  if (agent.params_check() != ParamCheck::ok) {
    std::fprintf(stderr, "safepath explore: bad parameters: %s\n", to_message(agent.params_check()));
    return kExitUsage;
  }
  const auto inside = [&](Cell c) { return c.x >= 0 && c.y >= 0 && c.x < world.width && c.y < world.height; };
  if (!inside(o.query.start) || !inside(o.query.goal)) {
    std::fprintf(stderr, "safepath explore: start or goal outside the %dx%d map\n", world.width, world.height);
    return kExitNoPath;
  }
  std::string status_override;
  if (world.is_blocked(o.query.start.x, o.query.start.y))
    status_override = "start_blocked";
  else if (world.is_blocked(o.query.goal.x, o.query.goal.y))
    status_override = "goal_blocked";
  const std::vector<double> clearance = world_clearance(world);
  std::vector<std::size_t> leg_starts;
  std::vector<Cell> frame_trajectory = {o.query.start};
  if (!o.frames_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.frames_dir, ec);
    if (ec) {
      std::fprintf(stderr, "safepath explore: cannot create frames directory '%s'\n", o.frames_dir.c_str());
      return kExitUsage;
    }
  }
  std::size_t frame = 0;
  std::size_t current_leg = 0;
  std::vector<std::size_t> frame_leg_starts = {0};
  bool frames_ok = true;
  ExploreReport report;
  if (status_override.empty()) {
    report = explore(world, clearance, o.query.start, o.query.goal, agent, o.settings, [&](const DecisionView& view) {
      if (o.frames_dir.empty() || !frames_ok) return;
      if (view.leg != current_leg) {
        current_leg = view.leg;
        frame_leg_starts.push_back(frame_trajectory.size() - 1);
      }
      if (frame_trajectory.back() != view.position) frame_trajectory.push_back(view.position);
      char name[64];
      std::snprintf(name, sizeof name, "/decision_%06zu.svg", ++frame);
      std::ofstream out(o.frames_dir + name, std::ios::binary);
      out << render_svg(explore_scene(
          world, [&](Cell c) { return agent.obstacle(c); }, frame_trajectory, frame_leg_starts, o.query.start,
          o.query.goal, "decision " + std::to_string(frame)));
      frames_ok = static_cast<bool>(out);
    });
  } else {
    report.status = status_override;
  }
  if (!frames_ok) {
    std::fprintf(stderr, "safepath explore: cannot write frames to '%s'\n", o.frames_dir.c_str());
    return kExitUsage;
  }
  // Leg k starts where leg k-1 ended: find those points in the trajectory.
  leg_starts.clear();
  {
    std::size_t index = 0;
    for (std::size_t k = 0; k < report.legs.size(); ++k) {
      leg_starts.push_back(index);
      while (index + 1 < report.trajectory.size() && report.trajectory[index] != report.legs[k].to) ++index;
    }
  }
  if (o.json) {
    JsonWriter json;
    json.begin_object();
    json.key("status").value(report.status);
    json.key("legs").begin_array();
    for (const auto& leg : report.legs) {
      json.begin_object();
      json.key("from").begin_array().value(leg.from.x).value(leg.from.y).end_array();
      json.key("to").begin_array().value(leg.to.x).value(leg.to.y).end_array();
      json.key("reached").value(leg.reached);
      json.key("decisions").value(leg.decisions);
      json.key("length").value(leg.length, 3);
      json.key("min_clearance").value(leg.min_clearance, 3);
      json.key("replan_us_median").value(leg.replan_us_median(), 1);
      json.key("replan_us_max").value(leg.replan_us_max(), 1);
      json.end_object();
    }
    json.end_array();
    json.key("trajectory").begin_array();
    for (const Cell c : report.trajectory) json.begin_array().value(c.x).value(c.y).end_array();
    json.end_array();
    json.key("collisions").value(report.collisions);
    json.key("illegal_moves").value(report.illegal_moves);
    json.end_object();
    std::printf("%s\n", json.str().c_str());
  } else {
    std::printf("status: %s\n", report.status.c_str());
    for (std::size_t k = 0; k < report.legs.size(); ++k) {
      const auto& leg = report.legs[k];
      std::printf(
          "leg %zu: (%d,%d) -> (%d,%d) %s after %zu decisions, length %.1f cells, min clearance %.2f, "
          "replan median %.0f us, max %.0f us\n",
          k + 1, leg.from.x, leg.from.y, leg.to.x, leg.to.y, leg.reached ? "reached" : "NOT reached", leg.decisions,
          leg.length, leg.min_clearance, leg.replan_us_median(), leg.replan_us_max());
    }
    std::printf("collisions: %zu, illegal moves: %zu\n", report.collisions, report.illegal_moves);
  }
  if (!o.svg_path.empty()) {
    std::ofstream svg(o.svg_path, std::ios::binary);
    svg << render_svg(explore_scene(
        world, [&](Cell c) { return agent.obstacle(c); }, report.trajectory, leg_starts, o.query.start, o.query.goal,
        "safepath explore: " + o.query.map_path));
    if (!svg) {
      std::fprintf(stderr, "safepath explore: cannot write SVG file '%s'\n", o.svg_path.c_str());
      return kExitUsage;
    }
  }
  const bool all_reached = report.status == "reached";
  if (!all_reached) std::fprintf(stderr, "safepath explore: %s\n", report.status.c_str());
  return all_reached ? kExitOk : kExitNoPath;
}

}  // namespace

int run_explore_command(int argc, char** argv) {
  ExploreOptions o;
  const int parsed = parse_explore_options(argc, argv, o);
  if (parsed >= 0) return parsed;
  o.map_options.max_width = o.map_options.max_height = kLargestCapacity;
  const MapLoadResult loaded = load_map_file(o.query.map_path, o.map_options);
  if (!loaded.ok) {
    std::fprintf(stderr, "safepath explore: %s\n", loaded.error.c_str());
    return kExitUsage;
  }
  const GridMap& world = loaded.map;
  return with_capacity_for(world.width, world.height, [&](auto capacity) {
    constexpr int kCells = decltype(capacity)::value;
    return explore_with<kCells, kCells>(world, o);
  });
}

}  // namespace safepath::posix

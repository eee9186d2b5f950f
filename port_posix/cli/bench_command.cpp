// safepath bench: full replans and single sweeps of the HNN planner against
// a textbook A* on the same query, medians over repeated runs in one process.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "port_posix/baselines/astar.h"
#include "port_posix/cli/arguments.h"
#include "port_posix/cli/commands.h"
#include "port_posix/cli/plan_options.h"
#include "port_posix/cli/planner_capacity.h"
#include "port_posix/cli/timed_plan.h"
#include "port_posix/maps/map_generators.h"
#include "port_posix/output/json_writer.h"

namespace safepath::posix {
namespace {

using Clock = std::chrono::steady_clock;

struct BenchCase {
  std::string name;
  GridMap map;
  Cell start;
  Cell goal;
};

struct BenchResult {
  std::string name;
  std::size_t cells = 0;
  std::size_t reachable = 0;
  int repetitions = 0;
  double replan_ms = 0;
  double edt_ms = 0;
  double cdt_ms = 0;
  double sweeps_ms = 0;
  double path_ms = 0;
  double sweep_ns_per_cell = 0;
  double astar_ms = 0;
  double hnn_length = 0;
  double astar_length = 0;
  double hnn_min_clearance = 0;
  std::string status;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

template <typename P>
BenchResult bench_on(P& planner, const BenchCase& c, const HnnParams& params, int repetitions) {
  BenchResult r;
  r.name = c.name;
  r.cells = static_cast<std::size_t>(c.map.width) * c.map.height;
  r.repetitions = repetitions;
  load_obstacles(planner, c.map);
  planner.set_params(params);
  SweepBudget budget;  // 2 sweeps, the paper's per-decision setting
  std::vector<double> replan, edt, cdt, sweeps, path, sweep_ns, astar_ms;
  TimedPlan last;
  for (int i = 0; i < repetitions; ++i) {
    planner.force_full_replan();
    last = timed_plan(planner, c.start, c.goal, budget);
    replan.push_back(last.times.total_us / 1000.0);
    edt.push_back(last.times.edt_us / 1000.0);
    cdt.push_back(last.times.cdt_us / 1000.0);
    sweeps.push_back(last.times.sweeps_us / 1000.0);
    path.push_back(last.times.path_us / 1000.0);
  }
  r.status = to_string(last.status);
  r.reachable = planner.reachable_count();
  if (last.status == PlanStatus::ok) {
    r.hnn_length = planner.path_length();
    r.hnn_min_clearance = planner.path_min_clearance();
  }
  // One more sweep on the settled field each time: the sweep phase of a
  // one-sweep decision (the map and the order are current, so those
  // phases do nothing).
  SweepBudget one;
  one.sweeps = 1;
  for (int i = 0; i < repetitions; ++i) {
    Clock::time_point sweep_start{}, sweep_end{};
    (void)planner.plan(c.start, c.goal, one, [&](PlanPhase phase) {
      if (phase == PlanPhase::order) sweep_start = Clock::now();
      if (phase == PlanPhase::sweeps) sweep_end = Clock::now();
    });
    const double ms = std::chrono::duration<double, std::milli>(sweep_end - sweep_start).count();
    sweep_ns.push_back(ms * 1e6 / static_cast<double>(std::max<std::size_t>(1, r.reachable)));
  }
  AStar astar;
  AStarResult a;
  for (int i = 0; i < repetitions; ++i) {
    const auto t0 = Clock::now();
    a = astar.search(c.map, c.start, c.goal);
    astar_ms.push_back(ms_since(t0));
  }
  r.astar_length = a.found ? a.length : 0.0;
  r.replan_ms = median(replan);
  r.edt_ms = median(edt);
  r.cdt_ms = median(cdt);
  r.sweeps_ms = median(sweeps);
  r.path_ms = median(path);
  r.sweep_ns_per_cell = median(sweep_ns);
  r.astar_ms = median(astar_ms);
  return r;
}

void print_bench_help(std::FILE* out) {
  std::fprintf(out,
               "usage: safepath bench [--map FILE --start X,Y --goal X,Y] [--repeat N] [--json] [HNN options]\n"
               "       safepath bench --explore [--quick] [--json]\n"
               "\n"
               "Without --map runs the fixed suite: a 500x500 map of random obstacles and a\n"
               "100x100 office-like map, default parameters (A=32, m=1, ks=5, Dsafe=5).\n"
               "Per case, medians over N runs (default 21) of: a full replan (EDT + CDT +\n"
               "2 sweeps + path), one sweep in ns per reachable cell, and a textbook A*\n"
               "(binary heap, octile heuristic, same connectivity) on the same query.\n"
               "\n"
               "%s"
               "  --repeat N         repetitions per measurement (default 21)\n"
               "  --explore          on-line runs (radius 10, line of sight, 2 sweeps) on fixed 100x100\n"
               "                     worlds and one 500x500 world: HNN with ks=5, HNN with ks=0, HNN with\n"
               "                     ks=5 and bounded sweeps (4 classes beyond the robot's) and D* Lite,\n"
               "                     per-decision replan median/max and travelled length\n"
               "  --quick            with --explore: skip the 500x500 world\n"
               "  --json             one JSON object per case on stdout\n"
               "  -h, --help         this text\n",
               hnn_options_help());
}

}  // namespace

int run_bench_command(int argc, char** argv) {
  Arguments args(argc, argv, 2);
  HnnParams params;
  MapLoadOptions map_options;
  MapQuery query;
  bool json = false;
  bool explore = false;
  bool quick = false;
  unsigned long repetitions = 21;
  std::string option;
  while (args.next_option(option, print_bench_help)) {
    std::string value;
    if (parse_hnn_option(option, args, params, map_options)) continue;
    if (parse_query_option(option, args, query)) continue;
    if (option == "--repeat") {
      if (!args.value_of(option, value)) break;
      if (!parse_unsigned(value, repetitions) || repetitions < 1 || repetitions > 10000)
        args.fail("--repeat needs 1..10000");
    } else if (option == "--json") {
      json = true;
    } else if (option == "--explore") {
      explore = true;
    } else if (option == "--quick") {
      quick = true;
    } else {
      args.fail("unknown option '" + option + "'");
    }
  }
  if (args.help_shown()) return kExitOk;
  if (args.error().empty() && !query.map_path.empty() && (!query.have_start || !query.have_goal)) {
    args.fail("--map needs --start and --goal");
  }
  if (args.error().empty() && query.map_path.empty() && (query.have_start || query.have_goal))
    args.fail("--start/--goal need --map");
  if (!args.error().empty()) {
    std::fprintf(stderr, "safepath bench: %s (see 'safepath bench --help')\n", args.error().c_str());
    return kExitUsage;
  }
  if (explore) {
    if (!query.map_path.empty()) {
      std::fprintf(stderr, "safepath bench: --explore runs its fixed worlds; it takes no --map\n");
      return kExitUsage;
    }
    return run_bench_explore(json, !quick);
  }
  const ParamCheck check = check_params(params, 32.0, 1024.0 * 1024.0);
  if (check != ParamCheck::ok) {
    std::fprintf(stderr, "safepath bench: bad parameters: %s\n", to_message(check));
    return kExitUsage;
  }
  std::vector<BenchCase> cases;
  if (!query.map_path.empty()) {
    map_options.max_width = map_options.max_height = kLargestCapacity;
    const MapLoadResult loaded = load_map_file(query.map_path, map_options);
    if (!loaded.ok) {
      std::fprintf(stderr, "safepath bench: %s\n", loaded.error.c_str());
      return kExitUsage;
    }
    cases.push_back({query.map_path, loaded.map, query.start, query.goal});
  } else {
    GridMap random = random_blocks_map(500, 500, 0.20, 1);
    cases.push_back({"random500", random, nearest_free(random, 2, 2), nearest_free(random, 497, 497)});
    GridMap office = rooms_map(100, 100, 19, 3, 7);
    cases.push_back({"office100", office, nearest_free(office, 2, 2), nearest_free(office, 97, 97)});
  }
  if (!json) {
    std::printf("%-12s %9s %10s %10s %9s %9s %9s %12s %10s %9s\n", "case", "cells", "replan_ms", "edt_ms", "cdt_ms",
                "sweeps_ms", "path_ms", "sweep_ns/cell", "astar_ms", "ratio");
  }
  int exit_code = kExitOk;
  for (const BenchCase& c : cases) {
    const BenchResult r = with_planner_for(c.map.width, c.map.height, [&](auto& planner) {
      return bench_on(planner, c, params, static_cast<int>(repetitions));
    });
    if (r.status != "ok") exit_code = kExitNoPath;
    const double ratio = r.astar_ms > 0 ? r.replan_ms / r.astar_ms : 0.0;
    if (json) {
      JsonWriter w;
      w.begin_object();
      w.key("case").value(r.name);
      w.key("cells").value(r.cells);
      w.key("replan_ms").value(r.replan_ms, 4);
      w.key("sweep_ns_per_cell").value(r.sweep_ns_per_cell, 3);
      w.key("astar_ms").value(r.astar_ms, 4);
      w.key("ratio_vs_astar").value(ratio, 4);
      w.key("status").value(r.status);
      w.key("reachable").value(r.reachable);
      w.key("repetitions").value(r.repetitions);
      w.key("phases_ms").begin_object();
      w.key("edt")
          .value(r.edt_ms, 4)
          .key("cdt")
          .value(r.cdt_ms, 4)
          .key("sweeps")
          .value(r.sweeps_ms, 4)
          .key("path")
          .value(r.path_ms, 4);
      w.end_object();
      w.key("hnn_length").value(r.hnn_length, 3);
      w.key("astar_length").value(r.astar_length, 3);
      w.key("hnn_min_clearance").value(r.hnn_min_clearance, 3);
      w.end_object();
      std::printf("%s\n", w.str().c_str());
    } else {
      std::printf("%-12s %9zu %10.3f %10.3f %9.3f %9.3f %9.3f %12.2f %10.3f %9.3f\n", r.name.c_str(), r.cells,
                  r.replan_ms, r.edt_ms, r.cdt_ms, r.sweeps_ms, r.path_ms, r.sweep_ns_per_cell, r.astar_ms, ratio);
      std::printf("%-12s status %s, HNN path %.1f cells (min clearance %.2f), A* %.1f cells; medians of %d runs\n", "",
                  r.status.c_str(), r.hnn_length, r.hnn_min_clearance, r.astar_length, r.repetitions);
    }
  }
  return exit_code;
}

}  // namespace safepath::posix

// safepath bench: full replans and single sweeps of the HNN planner against
// the planners a robotics user would pick instead (a navigation function by
// Dijkstra, as ROS's navfn; A* with a fast queue; a textbook A*) on the same
// query, interleaved, with the spread over rounds and over fresh processes.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "port_posix/baselines/astar.h"
#include "port_posix/baselines/fast_astar.h"
#include "port_posix/baselines/grid_graph.h"
#include "port_posix/baselines/navfn_dijkstra.h"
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

// Repeated timings of one method: min, median, max.
struct Spread {
  double min = 0, median = 0, max = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

Spread spread_of(const std::vector<double>& v) {
  Spread s;
  if (v.empty()) return s;
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  s.median = median(v);
  return s;
}

struct BenchResult {
  std::string name;
  std::size_t cells = 0;
  std::size_t reachable = 0;
  int repetitions = 0;
  Spread replan_ms;                                           // EDT + CDT + 2 sweeps + path
  Spread replan_no_edt_ms;                                    // the same without the EDT and C-space phase
  double edt_ms = 0, cdt_ms = 0, sweeps_ms = 0, path_ms = 0;  // medians per phase
  Spread sweep_ns_per_cell;
  Spread navfn_full_ms;      // the navigation function over every reachable cell
  Spread navfn_to_start_ms;  // the same, stopped when the start is settled
  Spread astar_buckets_ms;   // A* on the bucket queue
  Spread astar_ms;           // textbook A* (binary heap)
  double hnn_length = 0, navfn_length = 0, astar_length = 0;
  double hnn_min_clearance = 0;
  double hnn_bytes_per_cell = 0;  // the planner object over the map's cells
  std::string status;
};

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// Every method once per round, in turn, so that all of them meet the same
// machine state (frequency, other load) within a round.
template <typename P>
BenchResult bench_on(P& planner, const BenchCase& c, const HnnParams& params, int repetitions) {
  BenchResult r;
  r.name = c.name;
  r.cells = static_cast<std::size_t>(c.map.width) * c.map.height;
  r.repetitions = repetitions;
  r.hnn_bytes_per_cell = static_cast<double>(sizeof(P)) / static_cast<double>(r.cells);
  load_obstacles(planner, c.map);
  planner.set_params(params);
  // The baselines' costmap: the HNN's safety term's shape, built once
  // (a costmap is an input of navfn, not part of its planning).
  const GridGraph graph = build_grid_graph(c.map, params.ks, params.dsafe_cells);
  NavFnDijkstra navfn;
  FastAStar fast_astar;
  AStar astar;
  SweepBudget budget;  // 2 sweeps, the paper's per-decision setting
  SweepBudget one;
  one.sweeps = 1;
  std::vector<double> replan, no_edt, edt, cdt, sweeps, path, sweep_ns, navfn_full, navfn_start, buckets, binary;
  TimedPlan last;
  NavFnResult nf;
  AStarResult a;
  for (int i = 0; i < repetitions; ++i) {
    planner.force_full_replan();
    last = timed_plan(planner, c.start, c.goal, budget);
    replan.push_back(last.times.total_us / 1000.0);
    no_edt.push_back((last.times.total_us - last.times.edt_us) / 1000.0);
    edt.push_back(last.times.edt_us / 1000.0);
    cdt.push_back(last.times.cdt_us / 1000.0);
    sweeps.push_back(last.times.sweeps_us / 1000.0);
    path.push_back(last.times.path_us / 1000.0);
    // One more sweep on the settled field: the sweep phase of a one-sweep
    // decision (the map and the order are current, so those phases do nothing).
    Clock::time_point sweep_start{}, sweep_end{};
    (void)planner.plan(c.start, c.goal, one, [&](PlanPhase phase) {
      if (phase == PlanPhase::order) sweep_start = Clock::now();
      if (phase == PlanPhase::sweeps) sweep_end = Clock::now();
    });
    const double sweep_ms = std::chrono::duration<double, std::milli>(sweep_end - sweep_start).count();
    sweep_ns.push_back(sweep_ms * 1e6 / static_cast<double>(std::max<std::size_t>(1, planner.reachable_count())));
    auto t0 = Clock::now();
    nf = navfn.plan(graph, c.start, c.goal, false);
    navfn_full.push_back(ms_since(t0));
    t0 = Clock::now();
    (void)navfn.plan(graph, c.start, c.goal, true);
    navfn_start.push_back(ms_since(t0));
    t0 = Clock::now();
    (void)fast_astar.search(graph, c.start, c.goal);
    buckets.push_back(ms_since(t0));
    t0 = Clock::now();
    a = astar.search(c.map, c.start, c.goal);
    binary.push_back(ms_since(t0));
  }
  r.status = to_string(last.status);
  r.reachable = planner.reachable_count();
  if (last.status == PlanStatus::ok) {
    r.hnn_length = planner.path_length();
    r.hnn_min_clearance = planner.path_min_clearance();
  }
  r.navfn_length = nf.found ? octile_path_length(nf.path) : 0.0;
  r.astar_length = a.found ? a.length : 0.0;
  r.replan_ms = spread_of(replan);
  r.replan_no_edt_ms = spread_of(no_edt);
  r.edt_ms = median(edt);
  r.cdt_ms = median(cdt);
  r.sweeps_ms = median(sweeps);
  r.path_ms = median(path);
  r.sweep_ns_per_cell = spread_of(sweep_ns);
  r.navfn_full_ms = spread_of(navfn_full);
  r.navfn_to_start_ms = spread_of(navfn_start);
  r.astar_buckets_ms = spread_of(buckets);
  r.astar_ms = spread_of(binary);
  return r;
}

// The MovingAI scenario with the longest optimal path (start, goal); false
// when the file cannot be read.
bool longest_scenario(const std::string& scen_path, Cell& start, Cell& goal) {
  std::ifstream in(scen_path);
  std::string line;
  double best = -1.0;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string bucket, map_name;
    int w = 0, h = 0, sx = 0, sy = 0, gx = 0, gy = 0;
    double optimal = 0.0;
    if (!(fields >> bucket >> map_name >> w >> h >> sx >> sy >> gx >> gy >> optimal)) continue;
    if (optimal > best) {
      best = optimal;
      start = Cell{sx, sy};
      goal = Cell{gx, gy};
    }
  }
  return best >= 0.0;
}

void print_bench_help(std::FILE* out) {
  std::fprintf(out,
               "usage: safepath bench [--map FILE --start X,Y --goal X,Y] [--repeat N] [--processes N]\n"
               "                      [--data-dir DIR] [--json] [HNN options]\n"
               "       safepath bench --explore [--quick] [--json]\n"
               "\n"
               "Without --map runs the fixed suite: a 500x500 map of random obstacles, a\n"
               "100x100 office-like map and the MovingAI maps lak304d, maze512-2-5,\n"
               "random512-20-0, 64room_000 and Milan_1_1024 (1024x1024; each on its longest\n"
               "scenario), default parameters (A=32, m=1, ks=5, Dsafe=5). Per case, N rounds\n"
               "(default 21), each running every method once in turn: the HNN's full replan\n"
               "(EDT + CDT + 2 sweeps + path) and one more sweep (ns per reachable cell); a\n"
               "navigation function by Dijkstra from the goal (navfn's role, Dial's buckets)\n"
               "over every reachable cell and stopped at the start; A* on the same buckets; a\n"
               "textbook A* (binary heap). The baselines search the same 8-connected grid\n"
               "with a 1 + ks/d costmap built beforehand (as navfn is given a costmap).\n"
               "Times are min / median / max over the rounds; ratios are of medians, and\n"
               "one of the minima (on a shared machine the best rounds are the code's cost).\n"
               "\n"
               "%s"
               "  --repeat N         rounds per case (default 21)\n"
               "  --processes N      run the whole bench in N fresh processes, one after the\n"
               "                     other, and report each median's min / median / max over them\n"
               "                     and the spread (max / min): what a figure means on this machine\n"
               "  --data-dir DIR     where the suite's MovingAI maps are (default: the\n"
               "                     repository's tests/data/movingai)\n"
               "  --explore          on-line runs (radius 10, line of sight, 2 sweeps) on fixed 100x100\n"
               "                     worlds and one 500x500 world: HNN with ks=5, HNN with ks=0, HNN with\n"
               "                     ks=5 and bounded sweeps (4 classes beyond the robot's) and D* Lite,\n"
               "                     per-decision replan median/max, its share of the 0.1 s period, and\n"
               "                     travelled length\n"
               "  --quick            with --explore: skip the 500x500 world\n"
               "  --json             one JSON object per case on stdout\n"
               "  -h, --help         this text\n",
               hnn_options_help());
}

void write_spread(JsonWriter& w, const char* key, const Spread& s) {
  w.key(key).begin_object();
  w.key("min").value(s.min, 4).key("median").value(s.median, 4).key("max").value(s.max, 4);
  w.end_object();
}

void print_row(const char* method, const Spread& s, double navfn_median) {
  std::printf("  %-30s %10.3f %10.3f %10.3f %9.2f\n", method, s.min, s.median, s.max,
              navfn_median > 0 ? s.median / navfn_median : 0.0);
}

// A number after "key": in a JSON line this bench wrote (flat keys, no
// nesting of the same key), or NaN.
double json_number(const std::string& line, const std::string& key) {
  const std::string needle = "\"" + key + "\":";
  const std::size_t at = line.find(needle);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(line.c_str() + at + needle.size(), nullptr);
}
std::string json_text(const std::string& line, const std::string& key) {
  const std::string needle = "\"" + key + "\":\"";
  const std::size_t at = line.find(needle);
  if (at == std::string::npos) return "";
  const std::size_t end = line.find('"', at + needle.size());
  return line.substr(at + needle.size(), end - at - needle.size());
}

// --processes: the bench again in fresh processes (this binary, the same
// options with --json), one at a time; per case and figure, the min,
// median and max of the processes' medians.
int run_in_processes(int argc, char** argv, unsigned long processes, bool json) {
  // This binary by its real path (the shell popen runs would read
  // /proc/self/exe as itself).
  char self[4096];
  const ssize_t self_length = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (self_length <= 0) {
    std::fprintf(stderr, "safepath bench: cannot find its own binary for --processes\n");
    return kExitUsage;
  }
  self[self_length] = '\0';
  const auto quote = [](const std::string& a) {
    std::string quoted = "'";
    for (const char ch : a) quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return quoted + "'";
  };
  std::string command = quote(self);
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--processes") {
      ++k;
      continue;
    }
    if (a == "--json") continue;
    command += " " + quote(a);
  }
  command += " --json";
  const char* figures[] = {"replan_ms",           "navfn_full_ms",
                           "ratio_vs_navfn_full", "ratio_of_minima_vs_navfn_full",
                           "sweep_ns_per_cell",   "astar_buckets_ms"};
  std::vector<std::string> names;
  std::vector<std::vector<std::vector<double>>> values;  // case, figure, process
  for (unsigned long p = 0; p < processes; ++p) {
    std::fprintf(stderr, "safepath bench: process %lu of %lu\n", p + 1, processes);
    std::FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) {
      std::fprintf(stderr, "safepath bench: cannot start %s\n", command.c_str());
      return kExitUsage;
    }
    char buffer[8192];
    while (std::fgets(buffer, sizeof buffer, pipe)) {
      const std::string line = buffer;
      const std::string name = json_text(line, "case");
      if (name.empty()) continue;
      std::size_t c = 0;
      while (c < names.size() && names[c] != name) ++c;
      if (c == names.size()) {
        names.push_back(name);
        values.emplace_back(std::size(figures));
      }
      for (std::size_t f = 0; f < std::size(figures); ++f) values[c][f].push_back(json_number(line, figures[f]));
    }
    if (::pclose(pipe) != 0) std::fprintf(stderr, "safepath bench: process %lu ended with an error\n", p + 1);
  }
  if (!json) std::printf("%-24s %-30s %10s %10s %10s %8s\n", "case", "median of", "min", "median", "max", "max/min");
  for (std::size_t c = 0; c < names.size(); ++c) {
    for (std::size_t f = 0; f < std::size(figures); ++f) {
      const Spread s = spread_of(values[c][f]);
      const double ratio = s.min > 0 ? s.max / s.min : 0.0;
      if (json) {
        JsonWriter w;
        w.begin_object();
        w.key("case").value(names[c]).key("figure").value(figures[f]);
        w.key("processes").value(values[c][f].size());
        w.key("min").value(s.min, 4).key("median").value(s.median, 4).key("max").value(s.max, 4);
        w.key("max_over_min").value(ratio, 3);
        w.end_object();
        std::printf("%s\n", w.str().c_str());
      } else {
        std::printf("%-24s %-30s %10.3f %10.3f %10.3f %8.2f\n", f == 0 ? names[c].c_str() : "", figures[f], s.min,
                    s.median, s.max, ratio);
      }
    }
  }
  return names.empty() ? kExitUsage : kExitOk;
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
  unsigned long processes = 1;
  std::string data_dir = SAFEPATH_MOVINGAI_DIR;
  std::string option;
  while (args.next_option(option, print_bench_help)) {
    std::string value;
    if (parse_hnn_option(option, args, params, map_options)) continue;
    if (parse_query_option(option, args, query)) continue;
    if (option == "--repeat") {
      if (!args.value_of(option, value)) break;
      if (!parse_unsigned(value, repetitions) || repetitions < 1 || repetitions > 10000)
        args.fail("--repeat needs 1..10000");
    } else if (option == "--processes") {
      if (!args.value_of(option, value)) break;
      if (!parse_unsigned(value, processes) || processes < 1 || processes > 100) args.fail("--processes needs 1..100");
    } else if (option == "--data-dir") {
      args.value_of(option, data_dir);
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
  if (args.error().empty() && explore && processes > 1) args.fail("--processes is for replans, not --explore");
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
  if (processes > 1) return run_in_processes(argc, argv, processes, json);
  std::vector<BenchCase> cases;
  map_options.max_width = map_options.max_height = kLargestCapacity;
  if (!query.map_path.empty()) {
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
    for (const char* name : {"lak304d", "maze512-2-5", "random512-20-0", "64room_000", "Milan_1_1024"}) {
      const std::string map_path = data_dir + "/" + name + ".map";
      const MapLoadResult loaded = load_map_file(map_path, map_options);
      Cell start{0, 0}, goal{0, 0};
      if (!loaded.ok || !longest_scenario(map_path + ".scen", start, goal)) {
        std::fprintf(stderr, "safepath bench: skipping %s (no %s or its .scen; --data-dir)\n", name, map_path.c_str());
        continue;
      }
      cases.push_back({name, loaded.map, start, goal});
    }
  }
  if (!json) {
    std::printf("times in ms, min / median / max over rounds; the last column: median / navfn full's median\n");
  }
  int exit_code = kExitOk;
  for (const BenchCase& c : cases) {
    const BenchResult r = with_planner_for(c.map.width, c.map.height, [&](auto& planner) {
      return bench_on(planner, c, params, static_cast<int>(repetitions));
    });
    if (r.status != "ok") exit_code = kExitNoPath;
    const double navfn = r.navfn_full_ms.median;
    const double ratio = navfn > 0 ? r.replan_ms.median / navfn : 0.0;
    const double ratio_astar = r.astar_ms.median > 0 ? r.replan_ms.median / r.astar_ms.median : 0.0;
    // The best rounds: on a shared machine another load slows some rounds
    // (the HNN's SIMD-bound sweep more than the queue-bound baselines), so
    // the minima are the code's own cost; the medians are what the targets
    // name.
    const double ratio_of_minima = r.navfn_full_ms.min > 0 ? r.replan_ms.min / r.navfn_full_ms.min : 0.0;
    if (json) {
      JsonWriter w;
      w.begin_object();
      w.key("case").value(r.name);
      w.key("cells").value(r.cells);
      w.key("replan_ms").value(r.replan_ms.median, 4);
      w.key("navfn_full_ms").value(navfn, 4);
      w.key("ratio_vs_navfn_full").value(ratio, 4);
      w.key("ratio_of_minima_vs_navfn_full").value(ratio_of_minima, 4);
      w.key("sweep_ns_per_cell").value(r.sweep_ns_per_cell.median, 3);
      w.key("astar_buckets_ms").value(r.astar_buckets_ms.median, 4);
      w.key("astar_ms").value(r.astar_ms.median, 4);
      w.key("ratio_vs_astar").value(ratio_astar, 4);
      w.key("status").value(r.status);
      w.key("reachable").value(r.reachable);
      w.key("repetitions").value(r.repetitions);
      w.key("hnn_bytes_per_cell").value(r.hnn_bytes_per_cell, 2);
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
      w.key("spreads").begin_object();
      write_spread(w, "replan_ms", r.replan_ms);
      write_spread(w, "replan_without_edt_ms", r.replan_no_edt_ms);
      write_spread(w, "sweep_ns_per_cell", r.sweep_ns_per_cell);
      write_spread(w, "navfn_full_ms", r.navfn_full_ms);
      write_spread(w, "navfn_to_start_ms", r.navfn_to_start_ms);
      write_spread(w, "astar_buckets_ms", r.astar_buckets_ms);
      write_spread(w, "astar_binary_ms", r.astar_ms);
      w.end_object();
      w.key("hnn_length").value(r.hnn_length, 3);
      w.key("navfn_length").value(r.navfn_length, 3);
      w.key("astar_length").value(r.astar_length, 3);
      w.key("hnn_min_clearance").value(r.hnn_min_clearance, 3);
      w.end_object();
      std::printf("%s\n", w.str().c_str());
    } else {
      std::printf("%s: %zu cells (%zu reachable), %d rounds, status %s\n", r.name.c_str(), r.cells, r.reachable,
                  r.repetitions, r.status.c_str());
      std::printf("  %-30s %10s %10s %10s %9s\n", "method", "min", "median", "max", "/navfn");
      print_row("HNN replan (EDT+CDT+2 sweeps)", r.replan_ms, navfn);
      print_row("HNN replan without the EDT", r.replan_no_edt_ms, navfn);
      print_row("navfn Dijkstra, full", r.navfn_full_ms, navfn);
      print_row("navfn Dijkstra, to the start", r.navfn_to_start_ms, navfn);
      print_row("A*, bucket queue", r.astar_buckets_ms, navfn);
      print_row("A*, binary heap (textbook)", r.astar_ms, navfn);
      std::printf("  HNN replan / navfn full: %.2f of medians, %.2f of the best rounds\n", ratio, ratio_of_minima);
      std::printf(
          "  HNN phases (median ms): EDT %.3f, CDT %.3f, sweeps %.3f, path %.3f; one sweep %.2f ns per "
          "reachable cell (%.2f to %.2f)\n",
          r.edt_ms, r.cdt_ms, r.sweeps_ms, r.path_ms, r.sweep_ns_per_cell.median, r.sweep_ns_per_cell.min,
          r.sweep_ns_per_cell.max);
      std::printf(
          "  paths (cells): HNN %.1f (min clearance %.2f), navfn %.1f, A* %.1f; HNN planner %.1f B per map "
          "cell\n",
          r.hnn_length, r.hnn_min_clearance, r.navfn_length, r.astar_length, r.hnn_bytes_per_cell);
    }
  }
  return exit_code;
}

}  // namespace safepath::posix

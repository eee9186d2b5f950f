// safepath bench --explore: the on-line simulation on fixed worlds with the
// HNN planner (with and without the safety term) and D* Lite side by side,
// same worlds, same sensing, per-decision replan times and travelled length.
#include <cstdio>
#include <string>
#include <vector>

#include "port_posix/cli/commands.h"
#include "port_posix/cli/planner_capacity.h"
#include "port_posix/explore/exploration.h"
#include "port_posix/explore/explore_scene.h"
#include "port_posix/maps/map_generators.h"
#include "port_posix/output/json_writer.h"
#include "port_posix/worlds/bundled_world.h"

namespace safepath::posix {
namespace {

struct World {
  std::string name;
  GridMap map;
  Cell start;
  Cell goal;
};

struct RunSummary {
  std::string status;
  std::size_t decisions = 0;
  double length = 0;
  double min_clearance = 0;
  double replan_us_median = 0;
  double replan_us_max = 0;
  std::size_t collisions = 0;
};

RunSummary summarise(const ExploreReport& r) {
  RunSummary s;
  s.status = r.status;
  s.collisions = r.collisions + r.illegal_moves;
  std::vector<double> all;
  s.min_clearance = 1e9;
  for (const auto& leg : r.legs) {
    s.decisions += leg.decisions;
    s.length += leg.length;
    s.min_clearance = std::min(s.min_clearance, leg.min_clearance);
    all.insert(all.end(), leg.replan_us.begin(), leg.replan_us.end());
  }
  LegReport merged;
  merged.replan_us = all;
  s.replan_us_median = merged.replan_us_median();
  s.replan_us_max = merged.replan_us_max();
  return s;
}

template <int W, int H>
RunSummary run_hnn(const World& w, const std::vector<double>& clearance, double ks, const ExploreSettings& settings,
                   std::uint32_t classes_beyond_start = SweepBudget::kWholeMap) {
  HnnParams params;
  params.ks = ks;
  SweepBudget budget;
  budget.classes_beyond_start = classes_beyond_start;
  HnnAgent<W, H> agent(params, budget);
  return summarise(explore(w.map, clearance, w.start, w.goal, agent, settings, [](const DecisionView&) {}));
}

RunSummary run_dstar(const World& w, const std::vector<double>& clearance, const ExploreSettings& settings) {
  DStarAgent agent;
  return summarise(explore(w.map, clearance, w.start, w.goal, agent, settings, [](const DecisionView&) {}));
}

constexpr double kPeriodUs = 100000.0;  // the robot's 0.1 s decision period

void put(JsonWriter& j, const char* name, const RunSummary& s) {
  j.key(name).begin_object();
  j.key("status").value(s.status);
  j.key("decisions").value(s.decisions);
  j.key("length").value(s.length, 3);
  j.key("min_clearance").value(s.min_clearance, 3);
  j.key("replan_us_median").value(s.replan_us_median, 1);
  j.key("replan_us_max").value(s.replan_us_max, 1);
  // The share of the 0.1 s control period one decision takes on this host.
  j.key("period_share_median").value(s.replan_us_median / kPeriodUs, 5);
  j.key("period_share_max").value(s.replan_us_max / kPeriodUs, 5);
  j.key("collisions").value(s.collisions);
  j.end_object();
}

// Bounded sweeps as the navigator runs them (NavigatorConfig).
constexpr std::uint32_t kBenchSweepBound = 4;

World make_world(const std::string& name, GridMap map) {
  const int w = map.width;
  const int h = map.height;
  return World{name, map, nearest_free(map, 2, 2), nearest_free(map, w - 3, h - 3)};
}

}  // namespace

int run_bench_explore(bool json, bool include_large) {
  std::vector<World> worlds;
  {
    const MapLoadResult office = load_map_or_office("", MapLoadOptions{});
    if (office.ok) worlds.push_back(World{"office100", office.map, {5, 5}, {94, 94}});
  }
  worlds.push_back(make_world("clutter100", random_rectangles_map(100, 100, 45, 9, 3)));
  worlds.push_back(make_world("traps100", u_traps_map(100, 100, 10, 4)));
  worlds.push_back(make_world("maze100", maze_map(100, 100, 4, 5)));
  if (include_large) worlds.push_back(make_world("clutter500", random_rectangles_map(500, 500, 900, 14, 6)));
  ExploreSettings settings;  // radius 10, line of sight, one leg
  if (!json) {
    std::printf("%-11s %-12s %-11s %9s %9s %9s %12s %12s %9s %9s\n", "world", "planner", "status", "decisions",
                "length", "min_clear", "replan_med_us", "replan_max_us", "med/0.1s", "max/0.1s");
  }
  int exit_code = kExitOk;
  for (const World& w : worlds) {
    const std::vector<double> clearance = world_clearance(w.map);
    RunSummary hnn, shortest, bounded;
    with_capacity_for<512>(w.map.width, w.map.height, [&](auto capacity) {
      constexpr int kCells = decltype(capacity)::value;
      hnn = run_hnn<kCells, kCells>(w, clearance, 5.0, settings);
      shortest = run_hnn<kCells, kCells>(w, clearance, 0.0, settings);
      bounded = run_hnn<kCells, kCells>(w, clearance, 5.0, settings, kBenchSweepBound);
    });
    const RunSummary dstar = run_dstar(w, clearance, settings);
    for (const RunSummary* s : std::vector<const RunSummary*>{&hnn, &shortest, &bounded, &dstar}) {
      if (s->status != "reached" || s->collisions) exit_code = kExitNoPath;
    }
    if (json) {
      JsonWriter j;
      j.begin_object();
      j.key("world").value(w.name);
      j.key("cells").value(static_cast<std::size_t>(w.map.width) * w.map.height);
      put(j, "hnn", hnn);
      put(j, "hnn_ks0", shortest);
      put(j, "hnn_bounded", bounded);
      put(j, "dstar_lite", dstar);
      j.key("safety_length_cost").value(shortest.length > 0 ? hnn.length / shortest.length - 1.0 : 0.0, 4);
      j.end_object();
      std::printf("%s\n", j.str().c_str());
    } else {
      const std::pair<const char*, const RunSummary*> rows[] = {
          {"hnn ks=5", &hnn}, {"hnn ks=0", &shortest}, {"hnn bound=4", &bounded}, {"d*lite", &dstar}};
      for (const auto& [label, s] : rows) {
        std::printf("%-11s %-12s %-11s %9zu %9.1f %9.2f %12.0f %12.0f %8.2f%% %8.2f%%\n", w.name.c_str(), label,
                    s->status.c_str(), s->decisions, s->length, s->min_clearance, s->replan_us_median, s->replan_us_max,
                    100.0 * s->replan_us_median / kPeriodUs, 100.0 * s->replan_us_max / kPeriodUs);
      }
    }
  }
  return exit_code;
}

}  // namespace safepath::posix

#include "port_posix/campaign/campaign.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <random>
#include <thread>

#include "core/plan/planner.h"
#include "port_posix/cli/planner_capacity.h"
#include "port_posix/maps/map_generators.h"
#include "port_posix/worlds/bundled_world.h"

namespace safepath::posix {
namespace {

// Starts, goals and a way between them in space at least 0.9 m wide (a
// centre 0.45 m from walls, at 0.1 m cells): the doors the product is
// specified for; narrower slots (a 0.8 m gap between a desk and a wall)
// are closed to the robot's 50 mm margin, which the campaign judges.
constexpr double kPairClearanceCells = 4.5;
constexpr double kPairSeparationCells = 50.0;  // 5 m

using PairPlanner = Planner<128, 128>;

// Up to `count` pairs on one world by the suite's rule, drawn with `seed`.
std::vector<CampaignPair> draw_pairs(const CampaignWorld& world, std::size_t world_index, int count,
                                     std::uint32_t seed) {
  auto planner = std::make_unique<PairPlanner>();
  HnnParams params;
  params.robot_radius_cells = kPairClearanceCells;
  planner->set_params(params);
  load_obstacles(*planner, world.map);
  planner->commit_map_edits();
  std::mt19937 rng(seed);
  std::vector<CampaignPair> pairs;
  const auto random_cell = [&] {
    const int y = static_cast<int>(rng() % static_cast<std::uint32_t>(world.map.height));
    const int x = static_cast<int>(rng() % static_cast<std::uint32_t>(world.map.width));
    return Cell{x, y};
  };
  for (int attempt = 0; attempt < 20000 && static_cast<int>(pairs.size()) < count; ++attempt) {
    const Cell start = random_cell();
    const Cell goal = random_cell();
    if (std::hypot(start.x - goal.x, start.y - goal.y) < kPairSeparationCells) continue;
    if (planner->route_status(start, goal) != PlanStatus::ok) continue;
    pairs.push_back(CampaignPair{world_index, start, goal});
  }
  return pairs;
}

GridMap generated(const std::string& family, std::uint32_t seed) {
  constexpr int kSize = 100;  // 10 m x 10 m at 0.1 m, as the office
  if (family == "rooms") return furnished_rooms_map(kSize, kSize, 32, 10, seed);
  if (family == "corridor") return corridor_rooms_map(kSize, kSize, 14, 10, seed);
  if (family == "warehouse") return warehouse_map(kSize, kSize, 12, seed);
  GridMap map;
  if (family == "clutter") map = random_rectangles_map(kSize, kSize, 22, 9, seed);
  if (family == "dead_ends") map = maze_map(kSize, kSize, 15, seed);
  if (family == "u_traps") map = u_traps_map(kSize, kSize, 6, seed);
  wall_in(map);
  return map;
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

CampaignSuite campaign_suite(const std::string& office_map_path, std::uint32_t suite_seed) {
  const std::uint32_t base = 2 * (suite_seed - 1);  // suite 1: worlds 1 and 2
  CampaignSuite suite;
  std::vector<std::vector<CampaignPair>> by_family;
  MapLoadOptions load;
  const MapLoadResult office = load_map_or_office(office_map_path, load);
  if (office.ok) {
    suite.worlds.push_back(CampaignWorld{"office", "office", office.map});
    by_family.push_back(draw_pairs(suite.worlds.back(), 0, 6, suite_seed));
  }
  for (const char* family : {"rooms", "corridor", "warehouse", "clutter", "dead_ends", "u_traps"}) {
    std::vector<CampaignPair> pairs;
    for (std::uint32_t seed = base + 1; seed <= base + 2; ++seed) {
      suite.worlds.push_back(
          CampaignWorld{family, std::string(family) + "-" + std::to_string(seed), generated(family, seed)});
      const std::vector<CampaignPair> drawn =
          draw_pairs(suite.worlds.back(), suite.worlds.size() - 1, 2,
                     static_cast<std::uint32_t>(1000 * suite.worlds.size() + seed - base + 100000 * base));
      pairs.insert(pairs.end(), drawn.begin(), drawn.end());
    }
    by_family.push_back(pairs);
  }
  // Round robin over the families.
  for (std::size_t k = 0;; ++k) {
    bool any = false;
    for (const auto& pairs : by_family) {
      if (k >= pairs.size()) continue;
      suite.pairs.push_back(pairs[k]);
      any = true;
    }
    if (!any) break;
  }
  return suite;
}

std::vector<CampaignRun> run_campaign(
    const CampaignSuite& suite, const CampaignOptions& options,
    const std::function<void(std::size_t, std::size_t, const CampaignRun&)>& progress) {
  const std::size_t pair_count =
      options.pair_limit == 0 ? suite.pairs.size() : std::min(options.pair_limit, suite.pairs.size());
  std::vector<CampaignRun> runs;
  for (std::size_t p = 0; p < pair_count; ++p)
    for (const std::uint32_t seed : options.seeds) runs.push_back(CampaignRun{p, seed, {}});
  std::atomic<std::size_t> next{0};
  std::mutex done_lock;
  std::size_t done = 0;
  const auto worker = [&] {
    for (std::size_t k = next++; k < runs.size(); k = next++) {
      CampaignRun& run = runs[k];
      const CampaignPair& pair = suite.pairs[run.pair];
      ExperimentOptions o = options.experiment;
      o.sim_seed = run.seed;
      o.csv_path.clear();
      run.report = run_experiment(suite.worlds[pair.world].map, pair.start, pair.goal, o);
      run.report.trajectory.clear();  // not reported; keeps the memory of long campaigns small
      std::lock_guard<std::mutex> guard(done_lock);
      ++done;
      if (progress) progress(done, runs.size(), run);
    }
  };
  const unsigned jobs = std::max(1u, options.jobs);
  std::vector<std::thread> threads;
  for (unsigned j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  return runs;
}

CampaignSummary summarise(const std::vector<CampaignRun>& runs) {
  CampaignSummary s;
  s.runs = runs.size();
  s.worst_body_clearance_m = runs.empty() ? 0.0 : HUGE_VAL;
  std::vector<double> ratios, medians;
  for (const CampaignRun& run : runs) {
    const ExperimentReport& r = run.report;
    if (run.round_trip()) {
      ++s.round_trips;
      if (r.legs[0].sim_time_s > 0) ratios.push_back(r.legs[1].sim_time_s / r.legs[0].sim_time_s);
    }
    if (run.contact()) ++s.runs_with_contact;
    s.worst_body_clearance_m = std::min(s.worst_body_clearance_m, r.min_clearance_m);
    s.plan_through_obstacle_ticks += r.plan_through_obstacle_ticks;
    s.ticks += r.ticks;
    medians.push_back(r.tick_us_median);
    s.tick_us_max = std::max(s.tick_us_max, r.tick_us_max);
  }
  s.median_back_there_ratio = median_of(ratios);
  s.tick_us_median = median_of(medians);
  return s;
}

}  // namespace safepath::posix

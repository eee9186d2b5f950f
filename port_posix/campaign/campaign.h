// The closed-loop campaign (safepath eval): the firmware drives the
// simulated Pioneer there and back on a fixed suite of worlds, start/goal
// pairs and sonar seeds; every run is independent, so they share the cores.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/plan/grid.h"
#include "port_posix/firmware/experiment.h"
#include "port_posix/maps/grid_map.h"

namespace safepath::posix {

struct CampaignWorld {
  std::string family;  // office, rooms, corridor, warehouse, clutter, dead_ends, u_traps
  std::string name;    // family and generator seed, e.g. "warehouse-2"
  GridMap map;
};

struct CampaignPair {
  std::size_t world = 0;  // index into CampaignSuite::worlds
  Cell start{0, 0};
  Cell goal{0, 0};
};

struct CampaignSuite {
  std::vector<CampaignWorld> worlds;
  std::vector<CampaignPair> pairs;  // round-robin over the families, so a prefix covers several
};

// The fixed suite: the bundled office (6 pairs) and six generated families
// at 0.1 m (two worlds each, two pairs per world): 30 start/goal pairs.
// Pairs are drawn by a fixed rule: both cells at least 0.4 m from every
// wall, at least 5 m apart, joined for a 0.4 m radius in the true world.
// suite_seed 1 is the fixed suite; other values draw other generated worlds
// and other pairs by the same rule (a holdout, for independent checks).
// office_map_path empty: the bundled office (port_posix/worlds/bundled_world.h).
CampaignSuite campaign_suite(const std::string& office_map_path, std::uint32_t suite_seed = 1);

struct CampaignRun {
  std::size_t pair = 0;
  std::uint32_t seed = 0;
  ExperimentReport report;
  bool round_trip() const { return report.status == "reached" && report.legs.size() == 2; }
  bool contact() const { return report.collisions > 0 || report.min_clearance_m <= 0.0; }
};

struct CampaignSummary {
  std::size_t runs = 0;
  std::size_t round_trips = 0;
  std::size_t runs_with_contact = 0;
  double median_back_there_ratio = 0.0;  // time back / time there, completed trips
  double worst_body_clearance_m = 0.0;
  std::size_t plan_through_obstacle_ticks = 0;
  std::size_t ticks = 0;
  double tick_us_median = 0.0;  // median over runs of each run's median
  double tick_us_max = 0.0;
};

struct CampaignOptions {
  std::vector<std::uint32_t> seeds{1, 2, 3};
  std::size_t pair_limit = 0;  // 0: every pair
  unsigned jobs = 2;
  ExperimentOptions experiment{};
};

// Runs every pair under every seed; progress(k, total, run) is called after
// each run from the calling thread's lock (may be empty).
std::vector<CampaignRun> run_campaign(
    const CampaignSuite& suite, const CampaignOptions& options,
    const std::function<void(std::size_t, std::size_t, const CampaignRun&)>& progress);

CampaignSummary summarise(const std::vector<CampaignRun>& runs);

}  // namespace safepath::posix

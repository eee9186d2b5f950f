// ks = 0, converged: steepest ascent on the HNN field against the published
// optimal octile lengths of Moving AI Lab scenarios.
#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>
#include <vector>

#include "core/plan/planner.h"
#include "port_posix/cli/planner_capacity.h"
#include "port_posix/maps/grid_map.h"
#include "tests/support/catch.h"
#include "tests/support/path_checks.h"

using namespace safepath;

namespace {

struct Scenario {
  Cell start;
  Cell goal;
  double optimal;
};

std::vector<Scenario> read_scenarios(const std::string& path, std::size_t every) {
  std::ifstream in(path);
  REQUIRE(in);
  std::string line;
  std::getline(in, line);  // version
  std::vector<Scenario> out;
  std::size_t row = 0;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    int bucket, w, h, sx, sy, gx, gy;
    std::string map_name;
    double optimal;
    if (!(fields >> bucket >> map_name >> w >> h >> sx >> sy >> gx >> gy >> optimal)) continue;
    if (row++ % every == 0) out.push_back({{sx, sy}, {gx, gy}, optimal});
  }
  return out;
}

template <typename P>
std::vector<double> ratios_on(const std::string& name, std::size_t every) {
  const std::string dir = SAFEPATH_TEST_DATA_DIR "/movingai/";
  const auto loaded = posix::load_map_file(dir + name + ".map", posix::MapLoadOptions{});
  REQUIRE(loaded.ok);
  auto planner = std::make_unique<P>();
  posix::load_obstacles(*planner, loaded.map);
  HnnParams params;
  params.ks = 0.0;
  REQUIRE(planner->set_params(params) == ParamCheck::ok);
  std::vector<double> ratios;
  for (const Scenario& s : read_scenarios(dir + name + ".map.scen", every)) {
    if (s.optimal <= 0) continue;
    SweepBudget budget;
    budget.until_converged = true;
    INFO(name << " " << s.start.x << "," << s.start.y << " -> " << s.goal.x << "," << s.goal.y);
    REQUIRE(planner->plan(s.start, s.goal, budget) == PlanStatus::ok);
    REQUIRE(test::path_problem(*planner, loaded.map, s.start, s.goal).empty());
    ratios.push_back(planner->path_length() / s.optimal);
  }
  return ratios;
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

TEST_CASE("MovingAI arena and lak304d: median length within 0.5% of optimal", "[core][movingai]") {
  for (const auto& ratios : {ratios_on<Planner<64, 64>>("arena", 1), ratios_on<Planner<200, 200>>("lak304d", 4)}) {
    REQUIRE(ratios.size() > 100);
    INFO("median " << median_of(ratios) << " worst " << *std::max_element(ratios.begin(), ratios.end()));
    CHECK(*std::min_element(ratios.begin(), ratios.end()) >= 1.0 - 1e-4);  // rounding of the .scen lengths
    CHECK(median_of(ratios) <= 1.005);
    CHECK(*std::max_element(ratios.begin(), ratios.end()) <= 1.06);
  }
}

TEST_CASE("MovingAI 512x512 random and maze maps: median length within 0.5% of optimal", "[core][movingai][slow]") {
  for (const auto& ratios :
       {ratios_on<Planner<512, 512>>("random512-20-0", 25), ratios_on<Planner<512, 512>>("maze512-2-5", 40)}) {
    REQUIRE(ratios.size() >= 5);
    INFO("median " << median_of(ratios) << " worst " << *std::max_element(ratios.begin(), ratios.end()));
    CHECK(median_of(ratios) <= 1.005);
    CHECK(*std::max_element(ratios.begin(), ratios.end()) <= 1.06);
  }
}

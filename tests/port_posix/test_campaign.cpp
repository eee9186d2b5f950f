// The closed-loop campaign's suite and summary (safepath eval).
#include <cmath>
#include <set>

#include "port_posix/campaign/campaign.h"
#include "tests/support/catch.h"

using namespace safepath;
using namespace safepath::posix;

TEST_CASE("Campaign suite: the office and six families, 30 pairs at least 5 m apart on free cells",
          "[posix][campaign]") {
  const CampaignSuite suite = campaign_suite(SAFEPATH_WORLDS_DIR "/office.map");
  std::set<std::string> families;
  for (const auto& w : suite.worlds) families.insert(w.family);
  CHECK(families.size() == 7);
  REQUIRE(suite.pairs.size() >= 30);
  std::set<std::string> first_families;  // a short prefix covers several families
  for (std::size_t k = 0; k < 7; ++k) first_families.insert(suite.worlds[suite.pairs[k].world].family);
  CHECK(first_families.size() == 7);
  for (const CampaignPair& p : suite.pairs) {
    const GridMap& m = suite.worlds[p.world].map;
    INFO(suite.worlds[p.world].name << " " << p.start.x << "," << p.start.y << " -> " << p.goal.x << "," << p.goal.y);
    CHECK_FALSE(m.is_blocked(p.start.x, p.start.y));
    CHECK_FALSE(m.is_blocked(p.goal.x, p.goal.y));
    CHECK(std::hypot(p.start.x - p.goal.x, p.start.y - p.goal.y) >= 50.0);
  }
  // The same suite every time.
  const CampaignSuite again = campaign_suite(SAFEPATH_WORLDS_DIR "/office.map");
  REQUIRE(again.pairs.size() == suite.pairs.size());
  for (std::size_t k = 0; k < suite.pairs.size(); ++k) {
    CHECK(again.pairs[k].start.x == suite.pairs[k].start.x);
    CHECK(again.pairs[k].goal.y == suite.pairs[k].goal.y);
  }
}

TEST_CASE("Campaign holdout: another suite seed draws other worlds and pairs by the same rule", "[posix][campaign]") {
  const CampaignSuite fixed = campaign_suite(SAFEPATH_WORLDS_DIR "/office.map", 1);
  const CampaignSuite holdout = campaign_suite(SAFEPATH_WORLDS_DIR "/office.map", 2);
  REQUIRE(holdout.pairs.size() >= 30);
  REQUIRE(holdout.worlds.size() == fixed.worlds.size());
  std::size_t different_worlds = 0;
  for (std::size_t w = 1; w < fixed.worlds.size(); ++w)
    different_worlds += fixed.worlds[w].map.blocked != holdout.worlds[w].map.blocked;
  CHECK(different_worlds == fixed.worlds.size() - 1);  // every generated world differs; the office is the same
  std::size_t different_pairs = 0;
  for (std::size_t k = 0; k < 30; ++k)
    different_pairs +=
        fixed.pairs[k].start.x != holdout.pairs[k].start.x || fixed.pairs[k].goal.y != holdout.pairs[k].goal.y;
  CHECK(different_pairs >= 25);
  for (const CampaignPair& p : holdout.pairs) {
    const GridMap& m = holdout.worlds[p.world].map;
    CHECK_FALSE(m.is_blocked(p.start.x, p.start.y));
    CHECK_FALSE(m.is_blocked(p.goal.x, p.goal.y));
    CHECK(std::hypot(p.start.x - p.goal.x, p.start.y - p.goal.y) >= 50.0);
  }
}

TEST_CASE("Campaign summary: round trips, contacts, the median back/there ratio and the worst clearance",
          "[posix][campaign]") {
  const auto run = [](const char* status, double there_s, double back_s, unsigned collisions, double clearance_m) {
    CampaignRun r;
    r.report.status = status;
    ExperimentLeg leg;
    leg.reached = true;
    leg.sim_time_s = there_s;
    r.report.legs.push_back(leg);
    if (back_s > 0) {
      leg.sim_time_s = back_s;
      r.report.legs.push_back(leg);
    }
    r.report.collisions = collisions;
    r.report.min_clearance_m = clearance_m;
    return r;
  };
  const std::vector<CampaignRun> runs = {run("reached", 100, 50, 0, 0.2), run("reached", 100, 80, 0, 0.1),
                                         run("reached", 100, 120, 0, 0.3), run("fault", 40, 0, 2, 0.0),
                                         run("no_path", 60, 0, 0, 0.15)};
  const CampaignSummary s = summarise(runs);
  CHECK(s.runs == 5);
  CHECK(s.round_trips == 3);
  CHECK(s.runs_with_contact == 1);
  CHECK(s.median_back_there_ratio == Approx(0.8));
  CHECK(s.worst_body_clearance_m == Approx(0.0));
}

// safepath eval: the seeded closed-loop campaign (port_posix/campaign):
// the firmware drives the simulated Pioneer there and back on a fixed suite
// of worlds, pairs and seeds, and the table says whether the robot stayed
// clear of every wall and came back.
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include "core/app/firmware_config.h"
#include "core/nav/navigator.h"
#include "core/plan/planner.h"
#include "port_posix/campaign/campaign.h"
#include "port_posix/cli/arguments.h"
#include "port_posix/cli/commands.h"
#include "port_posix/cli/contact_json.h"
#include "port_posix/cli/plan_options.h"
#include "port_posix/output/json_writer.h"
#include "port_posix/worlds/bundled_world.h"

namespace safepath::posix {
namespace {

void print_eval_help(std::FILE* out) {
  std::fprintf(
      out,
      "usage: safepath eval [options]\n"
      "\n"
      "Runs the closed-loop campaign: the firmware drives the simulated Pioneer 2 (P2OS\n"
      "over a pseudo-terminal, lockstep) from S to G through an unknown world and back\n"
      "with the map it learned, on the bundled office and six generated world families\n"
      "at 0.1 m (furnished rooms, a corridor with rooms, a warehouse, clutter, dead\n"
      "ends, U-traps): 30 start/goal pairs, each under every seed.\n"
      "\n"
      "  --seeds N          sonar noise seeds 1..N per pair (default 3)\n"
      "  --pairs N          only the first N pairs (default all 30; the order is\n"
      "                     round robin over the families)\n"
      "  --suite-seed N     other generated worlds and pairs by the same rule (default 1,\n"
      "                     the fixed suite): a holdout for independent checks\n"
      "  --sonar-faults     harsher sonar: spurious short echoes, lost echoes, crosstalk\n" SAFEPATH_ROBOT_OPTIONS_HELP
          SAFEPATH_FIRMWARE_CONFIG_HELP
      "  --jobs N           runs in parallel (default: the number of cores)\n"
      "  --json             one JSON object: every run and the summary\n"
      "  --save-worlds DIR  write each world of the suite to DIR/<world>.map (MovingAI),\n"
      "                     so one run can be replayed and drawn with\n"
      "                     'safepath demo --world DIR/<world>.map --start X,Y --goal X,Y --seed N'\n"
      "%s"
      "  -h, --help         this text\n"
      "\n"
      "Progress goes to stderr, one line per run. Exit status: 0 every round trip\n"
      "completed with no contact; 1 otherwise; 2 bad usage.\n",
      network_options_help());
}

int usage_error(const std::string& message) { return command_usage_error("eval", message); }

std::string leg_text(const ExperimentReport& r, std::size_t k) {
  if (k >= r.legs.size()) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.1fs/%.1fm", r.legs[k].sim_time_s, r.legs[k].distance_m);
  return text;
}

std::string end_states(const ExperimentReport& r) {
  std::string s;
  for (const auto& leg : r.legs) s += (s.empty() ? "" : ",") + leg.end_state;
  return s.empty() ? r.status : s;
}

}  // namespace

int run_eval_command(int argc, char** argv) {
  Arguments args(argc, argv, 2);
  CampaignOptions options;
  const unsigned cores = std::thread::hardware_concurrency();
  options.jobs = cores == 0 ? 2 : cores;
  bool json = false;
  std::uint32_t suite_seed = 1;
  std::string save_worlds_dir;
  MapLoadOptions map_options;  // parse_hnn_option's; eval refuses --pgm-threshold
  if (wants_firmware_config(argc, argv, 2)) options.experiment.navigator = firmware::firmware_navigator_config();
  std::string option;
  while (args.next_option(option, print_eval_help)) {
    std::string value;
    unsigned long n = 0;
    if (option == "--seeds") {
      if (!args.value_of(option, value)) break;
      if (!parse_unsigned(value, n) || n < 1 || n > 1000) {
        args.fail("--seeds needs 1 to 1000");
        break;
      }
      options.seeds.clear();
      for (unsigned long s = 1; s <= n; ++s) options.seeds.push_back(static_cast<std::uint32_t>(s));
    } else if (option == "--pairs") {
      if (!args.value_of(option, value)) break;
      if (!parse_unsigned(value, n) || n < 1 || n > 1000) args.fail("--pairs needs 1 to 1000");
      options.pair_limit = n;
    } else if (option == "--suite-seed") {
      if (!args.value_of(option, value)) break;
      if (!parse_unsigned(value, n) || n < 1 || n > 100000) args.fail("--suite-seed needs 1 to 100000");
      suite_seed = static_cast<std::uint32_t>(n);
    } else if (option == "--jobs") {
      if (!args.value_of(option, value)) break;
      if (!parse_unsigned(value, n) || n < 1 || n > 64) args.fail("--jobs needs 1 to 64");
      options.jobs = static_cast<unsigned>(n);
    } else if (option == "--firmware-config") {
      // applied before the loop
    } else if (option != "--robot-radius" && option != "--pgm-threshold" &&
               parse_hnn_option(option, args, options.experiment.navigator.hnn, map_options)) {
      // consumed (the network's parameters, as demo takes them)
    } else if (parse_robot_option(option, args, options.experiment.navigator)) {
      // consumed
    } else if (option == "--sonar-faults") {
      options.experiment.sonar_faults = true;
    } else if (option == "--json") {
      json = true;
    } else if (option == "--save-worlds") {
      if (!args.value_of(option, save_worlds_dir)) break;
      if (save_worlds_dir.empty()) args.fail("--save-worlds needs a directory");
    } else {
      args.fail("unknown option '" + option + "'");
    }
  }
  if (args.help_shown()) return kExitOk;
  if (!args.error().empty()) return usage_error(args.error());
  {
    // The suite's worlds fit a 128 x 128 planner: refuse parameters it would
    // refuse before any run starts, with the planner's reason.
    const auto probe = std::make_unique<Planner<128, 128>>();
    const ParamCheck check = probe->set_params(navigator_planner_params(options.experiment.navigator));
    if (check != ParamCheck::ok) return usage_error(to_message(check));
  }

  const CampaignSuite suite = campaign_suite("", suite_seed);
  if (suite.pairs.empty()) {
    std::fprintf(stderr, "safepath eval: the campaign suite has no start/goal pairs (%s did not load)\n",
                 kBundledOfficeName);
    return kExitUsage;
  }
  if (!save_worlds_dir.empty()) {
    for (const CampaignWorld& w : suite.worlds) {
      const std::string path = save_worlds_dir + "/" + w.name + ".map";
      std::ofstream file(path, std::ios::binary);
      file << to_map_text(w.map);
      file.close();
      if (!file) {
        std::fprintf(stderr, "safepath eval: cannot write '%s' (does the directory exist?)\n", path.c_str());
        return kExitUsage;
      }
    }
  }
  const auto label = [&](const CampaignRun& run) {
    const CampaignPair& p = suite.pairs[run.pair];
    char text[128];
    std::snprintf(text, sizeof text, "%-12s (%d,%d)-(%d,%d) seed %u", suite.worlds[p.world].name.c_str(), p.start.x,
                  p.start.y, p.goal.x, p.goal.y, run.seed);
    return std::string(text);
  };
  const std::vector<CampaignRun> runs =
      run_campaign(suite, options, [&](std::size_t k, std::size_t total, const CampaignRun& run) {
        std::fprintf(stderr, "safepath eval: [%zu/%zu] %s: %s, %u contacts, clearance %.3f m\n", k, total,
                     label(run).c_str(), end_states(run.report).c_str(), run.report.collisions,
                     run.report.min_clearance_m);
      });
  const CampaignSummary s = summarise(runs);
  if (json) {
    JsonWriter j;
    j.begin_object().key("runs").begin_array();
    for (const CampaignRun& run : runs) {
      const CampaignPair& p = suite.pairs[run.pair];
      const ExperimentReport& r = run.report;
      j.begin_object();
      j.key("world").value(suite.worlds[p.world].name).key("family").value(suite.worlds[p.world].family);
      j.key("start").begin_array().value(p.start.x).value(p.start.y).end_array();
      j.key("goal").begin_array().value(p.goal.x).value(p.goal.y).end_array();
      j.key("seed").value(static_cast<unsigned>(run.seed));
      j.key("status").value(r.status).key("round_trip").value(run.round_trip());
      j.key("legs").begin_array();
      for (const auto& leg : r.legs) {
        j.begin_object().key("reached").value(leg.reached).key("sim_time_s").value(leg.sim_time_s, 1);
        j.key("distance_m").value(leg.distance_m, 2).key("end_state").value(leg.end_state).end_object();
      }
      j.end_array();
      j.key("collisions").value(static_cast<unsigned>(r.collisions));
      j.key("min_body_clearance_m").value(r.min_clearance_m, 3);
      write_contacts(j, r.contacts);
      j.key("closest");
      write_contact(j, r.closest);
      j.key("plan_through_obstacle_ticks").value(static_cast<unsigned>(r.plan_through_obstacle_ticks));
      j.key("ticks")
          .value(r.ticks)
          .key("tick_us_median")
          .value(r.tick_us_median, 1)
          .key("tick_us_max")
          .value(r.tick_us_max, 1);
      j.end_object();
    }
    j.end_array();
    j.key("summary").begin_object();
    j.key("runs")
        .value(s.runs)
        .key("round_trips")
        .value(s.round_trips)
        .key("runs_with_contact")
        .value(s.runs_with_contact);
    j.key("median_back_there_ratio").value(s.median_back_there_ratio, 3);
    j.key("worst_body_clearance_m").value(s.worst_body_clearance_m, 3);
    j.key("plan_through_obstacle_ticks").value(s.plan_through_obstacle_ticks).key("ticks").value(s.ticks);
    j.key("tick_us_median").value(s.tick_us_median, 1).key("tick_us_max").value(s.tick_us_max, 1);
    j.end_object().end_object();
    std::printf("%s\n", j.str().c_str());
  } else {
    std::printf("%-38s %-16s %-16s %8s %9s %8s  %s\n", "run", "there", "back", "contacts", "clear_m", "bad_plan",
                "end");
    for (const CampaignRun& run : runs) {
      const ExperimentReport& r = run.report;
      std::printf("%-38s %-16s %-16s %8u %9.3f %8u  %s\n", label(run).c_str(), leg_text(r, 0).c_str(),
                  leg_text(r, 1).c_str(), r.collisions, r.min_clearance_m, r.plan_through_obstacle_ticks,
                  end_states(r).c_str());
    }
    std::printf("\nround trips completed: %zu of %zu (%.1f%%)\n", s.round_trips, s.runs,
                s.runs == 0 ? 0.0 : 100.0 * static_cast<double>(s.round_trips) / static_cast<double>(s.runs));
    std::printf("runs with contact: %zu\n", s.runs_with_contact);
    std::printf("median back/there time ratio: %.3f (completed trips)\n", s.median_back_there_ratio);
    std::printf("worst body clearance: %.3f m\n", s.worst_body_clearance_m);
    std::printf("ticks whose plan crossed a true obstacle: %zu of %zu\n", s.plan_through_obstacle_ticks, s.ticks);
    std::printf("tick compute (host): median %.0f us, max %.0f us\n", s.tick_us_median, s.tick_us_max);
  }
  return s.round_trips == s.runs && s.runs_with_contact == 0 ? kExitOk : kExitNoPath;
}

}  // namespace safepath::posix

// safepath demo: the paper's robot experiment on a simulated Pioneer 2
// through a real pseudo-terminal.
#include <cstdio>
#include <fstream>
#include <string>

#include "core/app/firmware_config.h"
#include "port_posix/cli/arguments.h"
#include "port_posix/cli/commands.h"
#include "port_posix/cli/contact_json.h"
#include "port_posix/cli/plan_options.h"
#include "port_posix/firmware/experiment.h"
#include "port_posix/output/json_writer.h"
#include "port_posix/worlds/bundled_world.h"

namespace safepath::posix {
namespace {

void print_demo_help(std::FILE* out) {
  std::fprintf(out,
               "usage: safepath demo [--world FILE --resolution M --start X,Y --goal X,Y] [options]\n"
               "\n"
               "Starts the simulated Pioneer 2 on a world, connects the firmware to it through\n"
               "a real pseudo-terminal (P2OS at 9600 baud) and runs the paper's experiment:\n"
               "from S to G exploring an unknown world with 16 sonars (1.5 m limit) and the\n"
               "HIMM map, then back to S with the map it learned.\n"
               "\n"
               "  --world FILE       the true world (MovingAI .map or PGM; default: the bundled\n"
               "                     10 m x 10 m office)\n"
               "  --resolution M     metres per cell (default 0.1)\n"
               "  --start X,Y        start cell S (default 5,5)\n"
               "  --goal X,Y         goal cell G (default 88,78)\n"
               "  --realtime         run at the true 0.1 s period (default: lockstep, as fast as "
               "possible)\n" SAFEPATH_ROBOT_OPTIONS_HELP SAFEPATH_FIRMWARE_CONFIG_HELP
               "  --svg FILE         picture of world, learned map and trajectories (default safepath-demo.svg)\n"
               "  --csv FILE         per-tick telemetry (default safepath-demo.csv)\n"
               "  --json             print the summary as one JSON object\n"
               "  --sonar-faults     harsher sonar: 3%% of readings a spurious short echo, 3%% lost,\n"
               "                     2%% the echo of a neighbouring disc\n"
               "  --seed N           seed of the simulated sonar noise (default 1): same seed,\n"
               "                     same run, bit for bit\n"
               "  --link-faults SPEC faults injected on the firmware's serial link, comma-separated:\n"
               "                     corrupt=R, drop=R, dup=R, burst=R (R: fraction of bytes, each\n"
               "                     direction), delay-ms=D, jitter-ms=J, cut=T+D (both ways from\n"
               "                     T s for D s), cut-rx=T+D (no SIPs, the robot still hears),\n"
               "                     cut-tx=T+D (the robot hears nothing), seed=N.\n"
               "                     e.g. --link-faults corrupt=0.01,cut-rx=20+2\n"
               "%s"
               "  -h, --help         this text\n"
               "\n"
               "Exit status: 0 both legs reached; 1 a leg failed; 2 bad usage or world.\n",
               hnn_options_help());
}

int usage_error(const std::string& message) { return command_usage_error("demo", message); }

}  // namespace

int run_demo_command(int argc, char** argv) {
  Arguments args(argc, argv, 2);
  MapQuery query;
  ExperimentOptions options;
  MapLoadOptions map_options;
  std::string svg_path = "safepath-demo.svg";
  std::string csv_path = "safepath-demo.csv";
  bool json = false;
  if (wants_firmware_config(argc, argv, 2)) options.navigator = firmware::firmware_navigator_config();
  std::string option;
  while (args.next_option(option, print_demo_help)) {
    std::string value;
    if (option == "--world") {
      args.value_of(option, query.map_path);
      continue;
    }
    if (option != "--map" && parse_query_option(option, args, query)) continue;
    if (parse_hnn_option(option, args, options.navigator.hnn, map_options)) continue;
    if (option == "--resolution") {
      if (!args.value_of(option, value)) break;
      if (!parse_double(value, options.resolution_m) || options.resolution_m < 0.02 || options.resolution_m > 1.0) {
        args.fail("--resolution needs metres per cell from 0.02 to 1");
      }
    } else if (option == "--firmware-config") {
      // applied before the loop
    } else if (parse_robot_option(option, args, options.navigator)) {
      // consumed
    } else if (option == "--realtime") {
      options.realtime = true;
    } else if (option == "--svg") {
      args.value_of(option, svg_path);
    } else if (option == "--csv") {
      args.value_of(option, csv_path);
    } else if (option == "--json") {
      json = true;
    } else if (option == "--sonar-faults") {
      options.sonar_faults = true;
    } else if (option == "--seed") {
      if (!args.value_of(option, value)) break;
      if (!parse_seed(value, options.sim_seed)) args.fail("--seed needs a number from 0 to 4294967295");
    } else if (option == "--link-faults") {
      if (!args.value_of(option, value)) break;
      const std::string error = parse_link_faults(value, options.link_faults);
      if (!error.empty()) args.fail(error);
    } else {
      args.fail("unknown option '" + option + "'");
    }
  }
  if (args.help_shown()) return kExitOk;
  if (!args.error().empty()) return usage_error(args.error());
  if (!query.have_start) query.start = {5, 5};
  if (!query.have_goal) query.goal = {88, 78};
  map_options.max_width = map_options.max_height = 512;
  const MapLoadResult loaded = load_map_or_office(query.map_path, map_options);
  if (!loaded.ok) {
    std::fprintf(stderr, "safepath demo: %s\n", loaded.error.c_str());
    return kExitUsage;
  }
  const GridMap& world = loaded.map;
  for (const Cell c : {query.start, query.goal}) {
    if (c.x < 0 || c.y < 0 || c.x >= world.width || c.y >= world.height || world.is_blocked(c.x, c.y)) {
      return usage_error("start and goal must be free cells inside the world");
    }
  }
  options.navigator.resolution_m = options.resolution_m;
  options.csv_path = csv_path;
  const ExperimentReport report = run_experiment(world, query.start, query.goal, options);
  if (report.status == "setup_error") {
    std::fprintf(stderr, "safepath demo: %s\n", report.error.c_str());
    return kExitUsage;
  }
  if (json) {
    JsonWriter j;
    j.begin_object();
    j.key("status").value(report.status);
    j.key("legs").begin_array();
    for (const auto& leg : report.legs) {
      j.begin_object()
          .key("reached")
          .value(leg.reached)
          .key("sim_time_s")
          .value(leg.sim_time_s, 1)
          .key("distance_m")
          .value(leg.distance_m, 2);
      j.key("end_state").value(leg.end_state).end_object();
    }
    j.end_array();
    j.key("collisions").value(static_cast<unsigned>(report.collisions));
    j.key("min_clearance_m").value(report.min_clearance_m, 3);
    j.key("min_body_clearance_m").value(report.min_clearance_m, 3);  // the robot's disc edge to the true world
    write_contacts(j, report.contacts);
    j.key("closest");
    write_contact(j, report.closest);
    j.key("overruns").value(static_cast<unsigned>(report.overruns));
    j.key("tick_us_median").value(report.tick_us_median, 1);
    j.key("tick_us_max").value(report.tick_us_max, 1);
    j.key("ticks").value(report.ticks);
    j.key("link").begin_object();
    j.key("bad_packets").value(static_cast<unsigned>(report.bad_packets));
    j.key("link_losses").value(static_cast<unsigned>(report.link_losses));
    j.key("odometry_faults").value(static_cast<unsigned>(report.odometry_faults));
    j.key("bytes_corrupted").value(static_cast<double>(report.link_stats.bytes_corrupted), 0);
    j.key("bytes_dropped").value(static_cast<double>(report.link_stats.bytes_dropped), 0);
    j.key("cuts").begin_array();
    for (const CutReport& c : report.cuts) {
      j.begin_object().key("start_s").value(c.cut.start_s, 2).key("duration_s").value(c.cut.duration_s, 2);
      j.key("direction").value(std::string(to_string(c.cut.direction)));
      j.key("stop_command_latency_s")
          .value(c.stop_command_latency_s, 2)
          .key("standing_latency_s")
          .value(c.standing_latency_s, 2);
      j.key("motion_commands_while_down").value(static_cast<unsigned>(c.motion_commands)).end_object();
    }
    j.end_array().end_object();
    j.key("trajectory").begin_array();
    for (const auto& p : report.trajectory) j.begin_array().value(p.x, 3).value(p.y, 3).end_array();
    j.end_array();
    j.end_object();
    std::printf("%s\n", j.str().c_str());
  } else {
    std::printf("safepath demo on %s (%dx%d cells of %.2f m), %s\n",
                query.map_path.empty() ? kBundledOfficeName : query.map_path.c_str(), world.width, world.height,
                options.resolution_m, options.realtime ? "real time" : "lockstep");
    for (std::size_t k = 0; k < report.legs.size(); ++k) {
      const auto& leg = report.legs[k];
      std::printf("leg %zu (%s): %s in %.1f s simulated, %.2f m travelled\n", k + 1, k == 0 ? "S to G" : "G to S",
                  leg.reached ? "reached" : leg.end_state.c_str(), leg.sim_time_s, leg.distance_m);
    }
    std::printf("collisions: %u, closest approach to a wall: %.3f m, loop overruns: %u\n", report.collisions,
                report.min_clearance_m, report.overruns);
    std::printf("tick compute time: median %.0f us, max %.0f us over %zu ticks\n", report.tick_us_median,
                report.tick_us_max, report.ticks);
    if (options.link_faults.any()) {
      std::printf(
          "link: %u bad packets, %u link losses, %u odometry faults; injected %llu corrupted, %llu dropped bytes\n",
          report.bad_packets, report.link_losses, report.odometry_faults,
          static_cast<unsigned long long>(report.link_stats.bytes_corrupted),
          static_cast<unsigned long long>(report.link_stats.bytes_dropped));
      for (const CutReport& c : report.cuts) {
        std::printf(
            "cut %s at %.1f s for %.1f s: first stop %.2f s after the last SIP, robot standing after %.2f s, %u motion "
            "commands while down\n",
            to_string(c.cut.direction), c.cut.start_s, c.cut.duration_s, c.stop_command_latency_s, c.standing_latency_s,
            c.motion_commands);
      }
    }
    std::printf("wrote %s and %s\n", svg_path.c_str(), csv_path.c_str());
  }
  std::ofstream svg(svg_path, std::ios::binary);
  svg << render_svg(experiment_scene(world, report, options.resolution_m, query.start, query.goal));
  if (!svg) {
    std::fprintf(stderr, "safepath demo: cannot write %s\n", svg_path.c_str());
    return kExitUsage;
  }
  return report.status == "reached" ? kExitOk : kExitNoPath;
}

}  // namespace safepath::posix

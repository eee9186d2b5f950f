// safepath run: the firmware loop in real time (0.1 s period) against any
// P2OS robot: a real serial port, a pty, or TCP (MobileSim, safepath sim).
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "port_posix/cli/arguments.h"
#include "port_posix/cli/commands.h"
#include "port_posix/cli/plan_options.h"
#include "port_posix/cli/planner_capacity.h"
#include "port_posix/cli/stop_signal.h"
#include "port_posix/firmware/robot_firmware.h"
#include "port_posix/output/printable.h"
#include "port_posix/serial/fd_serial.h"
#include "port_posix/serial/posix_clock.h"
#include "port_posix/serial/reopening_port.h"

namespace safepath::posix {
namespace {

void print_run_help(std::FILE* out) {
  std::fprintf(out,
               "usage: safepath run --port DEVICE|PTY|tcp:HOST:PORT --goal X,Y [options]\n"
               "\n"
               "Runs the firmware against a P2OS robot at the true 0.1 s period: P2OS client,\n"
               "HIMM sonar map, HNN planner (2 sweeps per tick), follower. Writes CSV\n"
               "telemetry per tick (time, pose, commanded velocities, tick compute time,\n"
               "sweeps, state) and stops at the goal, on no path or contact, on --max-time\n"
               "or on SIGINT/SIGTERM (the robot is stopped and the link closed).\n"
               "\n"
               "  --port P           serial device or pty path, or tcp:HOST:PORT\n"
               "  --baud N           serial speed: 9600 (default), 19200, 38400, 57600, 115200\n"
               "  --goal X,Y         goal cell in the robot's map\n"
               "  --start X,Y        the robot's cell at start, facing +x (default 5,5)\n"
               "  --size W,H         map size in cells (default 100,100; at most 512,512)\n"
               "  --resolution M     metres per cell (default 0.1)\n"
               "  --csv FILE         telemetry file (default: stdout)\n"
               "  --max-time S       give up after S seconds (default 600)\n"
               "  --connect-timeout S  give up when no robot completes the handshake within S\n"
               "                     seconds of the start (default 10)\n"
               "  --link-timeout S   give up when the link stays down S seconds (default 30); the\n"
               "                     robot is sent stops while it is down, and the client\n"
               "                     reconnects (TCP and serial) with back-off\n"
               "  --robot NAME       drive the robot with these parameters whatever its SYNC2\n"
               "                     subclass: p2dx, p2de or p2at (default: p2dx, and a robot\n"
               "                     reporting another subclass is refused)\n"
               "%s"
               "  -h, --help         this text\n"
               "\n"
               "Link safety: with no valid SIP for 0.4 s the robot is sent E_STOP and zero\n"
               "velocities at once and every 0.4 s; it is driven again only after a SIP shows\n"
               "it standing. Telemetry rows are written line by line (a killed run keeps them).\n"
               "\n"
               "Exit status: 0 goal reached; 1 not reached (no path, contact, --max-time);\n"
               "2 bad usage or the port cannot be opened; 3 no robot answered, the robot was\n"
               "refused, or the link stayed down.\n",
               hnn_options_help());
}

int usage_error(const std::string& message) { return command_usage_error("run", message); }

struct RunLimits {
  double max_time_s = 600.0;
  double connect_timeout_s = 10.0;
  double link_timeout_s = 30.0;
};

template <int W, int H>
int run_loop(hal::SerialPort& port, hal::Clock& clock, const NavigatorConfig& config,
             const hal::p2os::RobotParams& robot, hal::p2os::RobotMatch match, Cell start, Cell goal, std::FILE* csv,
             const RunLimits& limits, const std::string& port_name) {
  auto firmware = std::make_unique<RobotFirmware<W, H>>(port, config, robot, match);
  if (firmware->params_check() != ParamCheck::ok) {
    std::fprintf(stderr, "safepath run: bad parameters: %s\n", to_message(firmware->params_check()));
    return kExitUsage;
  }
  const std::uint64_t t0 = clock.now_us();
  const double res = config.resolution_m;
  firmware->start(0, GridPose{(start.x + 0.5) * res, (start.y + 0.5) * res, 0.0});
  firmware->set_goal(goal);
  std::fprintf(csv, "time_s,x_m,y_m,heading_deg,cmd_mm_s,cmd_deg_s,tick_us,sweeps,state,link\n");
  std::uint32_t overruns = 0;
  std::uint64_t tick = 0;
  NavigatorState state = NavigatorState::navigating;
  hal::p2os::LinkState last_link = hal::p2os::LinkState::disconnected;
  double down_since_s = 0.0;
  std::uint32_t dead_discs = 0;
  int code = kExitNoPath;
  std::string reason;
  while (!g_stop_requested) {
    const std::uint64_t deadline = tick * kTickPeriodUs;
    clock.wait_until_us(t0 + deadline);
    const TickRecord r = firmware->tick(deadline);
    if (clock.now_us() > t0 + deadline + kTickPeriodUs) ++overruns;
    const double now_s = static_cast<double>(deadline) * 1e-6;
    std::fprintf(csv, "%.1f,%.3f,%.3f,%.1f,%d,%d,%.0f,%u,%s,%s\n", now_s, r.pose.x_m, r.pose.y_m,
                 r.pose.heading_rad * 180.0 / kPiValue, r.output.translation_mm_s, r.output.rotation_deg_s,
                 r.compute_us, r.output.sweeps, to_string(r.output.state), hal::p2os::to_string(r.link));
    if (r.link != last_link) {
      std::fprintf(stderr, "safepath run: %.1f s: link %s\n", now_s, hal::p2os::to_string(r.link));
      if (last_link == hal::p2os::LinkState::connected) down_since_s = now_s;
      last_link = r.link;
    }
    if (r.output.dead_discs != dead_discs) {
      for (int d = 0; d < 32; ++d) {
        const std::uint32_t bit = std::uint32_t{1} << d;
        if ((r.output.dead_discs ^ dead_discs) & bit) {
          std::fprintf(stderr, "safepath run: %.1f s: sonar disc %d %s\n", now_s, d,
                       (r.output.dead_discs & bit) ? "is stuck: marked dead and ignored" : "reads again: back in use");
        }
      }
      dead_discs = r.output.dead_discs;
    }
    state = r.output.state;
    ++tick;
    if (state == NavigatorState::arrived || state == NavigatorState::no_path || state == NavigatorState::fault) {
      code = state == NavigatorState::arrived ? kExitOk : kExitNoPath;
      break;
    }
    const auto& client = firmware->client();
    if (r.link == hal::p2os::LinkState::refused) {
      reason = client.refusal() == hal::p2os::Refusal::unknown_robot
                   ? "robot refused: it reports subclass '" + printable(client.robot_subclass(), 24) +
                         "', these are the " + robot.subclass +
                         " parameters (name them with --robot to drive it anyway)"
                   : std::string("robot refused: ") + to_string(client.refusal());
      code = kExitLink;
      break;
    }
    if (!client.ever_connected() && now_s >= limits.connect_timeout_s) {
      reason = "no P2OS robot answered on " + printable(port_name, 80) + " within " +
               format_seconds(limits.connect_timeout_s) + " (" + std::to_string(client.handshake_rounds()) +
               " handshake rounds)";
      code = kExitLink;
      break;
    }
    if (client.ever_connected() && r.link != hal::p2os::LinkState::connected &&
        now_s - down_since_s >= limits.link_timeout_s) {
      reason =
          "the link stayed down for " + format_seconds(limits.link_timeout_s) + " (stops were sent while it was down)";
      code = kExitLink;
      break;
    }
    if (now_s > limits.max_time_s) {
      reason = "--max-time reached";
      break;
    }
  }
  firmware->shutdown(tick * kTickPeriodUs);
  std::fflush(csv);
  const auto& client = firmware->client();
  std::fprintf(
      stderr,
      "safepath run: %s after %.1f s, %u overruns, link %s, %u link losses, %u bad packets, %u odometry faults\n",
      client.ever_connected() ? to_string(state) : "never connected", static_cast<double>(tick) * 0.1, overruns,
      hal::p2os::to_string(client.link_state()), client.link_losses(), client.bad_packets(), client.odometry_faults());
  if (!reason.empty()) std::fprintf(stderr, "safepath run: %s\n", reason.c_str());
  return code;
}

}  // namespace

int run_run_command(int argc, char** argv) {
  Arguments args(argc, argv, 2);
  std::string port_name;
  std::string csv_path;
  MapQuery query;
  NavigatorConfig config;
  MapLoadOptions unused;
  unsigned long baud = 9600;
  Cell size{100, 100};
  RunLimits limits;
  const hal::p2os::RobotParams* robot = &hal::p2os::kP2dx;
  hal::p2os::RobotMatch match = hal::p2os::RobotMatch::same_subclass;
  std::string option;
  while (args.next_option(option, print_run_help)) {
    std::string value;
    if (option != "--map" && parse_query_option(option, args, query)) continue;
    if (parse_hnn_option(option, args, config.hnn, unused)) continue;
    if (option == "--port") {
      args.value_of(option, port_name);
    } else if (option == "--baud") {
      if (!args.value_of(option, value)) break;
      if (!parse_unsigned(value, baud)) args.fail("--baud needs a number");
    } else if (option == "--size") {
      if (!args.value_of(option, value)) break;
      if (!parse_cell(value, size) || size.x < 2 || size.y < 2 || size.x > 512 || size.y > 512)
        args.fail("--size needs W,H from 2 to 512");
    } else if (option == "--resolution") {
      if (!args.value_of(option, value)) break;
      if (!parse_double(value, config.resolution_m) || config.resolution_m < 0.02 || config.resolution_m > 1.0) {
        args.fail("--resolution needs metres per cell from 0.02 to 1");
      }
    } else if (option == "--csv") {
      args.value_of(option, csv_path);
    } else if (option == "--max-time") {
      if (!args.value_of(option, value)) break;
      if (!parse_double(value, limits.max_time_s) || limits.max_time_s <= 0) args.fail("--max-time needs seconds");
    } else if (option == "--connect-timeout") {
      if (!args.value_of(option, value)) break;
      if (!parse_double(value, limits.connect_timeout_s) || limits.connect_timeout_s <= 0)
        args.fail("--connect-timeout needs seconds");
    } else if (option == "--link-timeout") {
      if (!args.value_of(option, value)) break;
      if (!parse_double(value, limits.link_timeout_s) || limits.link_timeout_s <= 0)
        args.fail("--link-timeout needs seconds");
    } else if (option == "--robot") {
      if (!args.value_of(option, value)) break;
      robot = hal::p2os::find_robot(value.c_str());
      if (!robot || value.size() > 16) {
        args.fail("--robot needs p2dx, p2de or p2at");
        robot = &hal::p2os::kP2dx;
      }
      match = hal::p2os::RobotMatch::any;
    } else {
      args.fail("unknown option '" + option + "'");
    }
  }
  if (args.help_shown()) return kExitOk;
  if (!args.error().empty()) return usage_error(args.error());
  if (port_name.empty()) return usage_error("--port is required");
  if (!query.have_goal) return usage_error("--goal is required");
  if (!query.have_start) query.start = {5, 5};
  for (const Cell c : {query.start, query.goal}) {
    if (c.x < 0 || c.y < 0 || c.x >= size.x || c.y >= size.y) {
      return usage_error((c.x == query.start.x && c.y == query.start.y ? "start " : "goal ") + cell_text(c.x, c.y) +
                         " lies outside the " + std::to_string(size.x) + "x" + std::to_string(size.y) +
                         " map (--size)");
    }
  }
  ReopeningPort::Opener opener;
  const bool tcp = port_name.rfind("tcp:", 0) == 0;
  if (tcp) {
    const std::string address = port_name.substr(4);
    const auto colon = address.rfind(':');
    unsigned long tcp_port = 0;
    if (colon == std::string::npos || !parse_unsigned(address.substr(colon + 1), tcp_port) || tcp_port == 0 ||
        tcp_port > 65535) {
      return usage_error("--port tcp: needs tcp:HOST:PORT");
    }
    const std::string host = address.substr(0, colon);
    opener = [host, tcp_port] { return connect_tcp(host, static_cast<int>(tcp_port)); };
  } else {
    const int baud_rate = static_cast<int>(baud);
    opener = [port_name, baud_rate] { return open_serial_device(port_name, baud_rate); };
  }
  OpenResult opened = opener();
  if (opened.fd < 0 && !tcp) {  // a device that cannot be opened is a usage error; a TCP robot may still be starting
    std::fprintf(stderr, "safepath run: %s\n", opened.error.c_str());
    return kExitUsage;
  }
  std::FILE* csv = stdout;
  if (!csv_path.empty() && !(csv = std::fopen(csv_path.c_str(), "w"))) {
    std::fprintf(stderr, "safepath run: cannot write %s\n", printable(csv_path, 200).c_str());
    if (opened.fd >= 0) ::close(opened.fd);
    return kExitUsage;
  }
  std::setvbuf(csv, nullptr, _IOLBF, 0);  // a killed run keeps every row written
  MonotonicClock clock;
  ReopeningPort port(opener, clock, opened);
  install_stop_handlers();
  const int code = with_capacity_for<512>(size.x, size.y, [&](auto capacity) {
    constexpr int kCells = decltype(capacity)::value;
    return run_loop<kCells, kCells>(port, clock, config, *robot, match, query.start, query.goal, csv, limits,
                                    port_name);
  });
  if (csv != stdout) std::fclose(csv);
  return code;
}

}  // namespace safepath::posix

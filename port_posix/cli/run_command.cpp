// safepath run: the firmware loop in real time (0.1 s period) against any
// P2OS robot: a real serial port, a pty, or TCP (MobileSim, safepath sim).
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "port_posix/cli/arguments.h"
#include "port_posix/cli/commands.h"
#include "port_posix/cli/plan_options.h"
#include "port_posix/cli/stop_signal.h"
#include "port_posix/firmware/robot_firmware.h"
#include "port_posix/serial/fd_serial.h"
#include "port_posix/serial/posix_clock.h"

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
               "%s"
               "  -h, --help         this text\n"
               "\n"
               "Exit status: 0 goal reached; 1 not reached; 2 bad usage or the port cannot be opened.\n",
               hnn_options_help());
}

int usage_error(const std::string& message) {
  std::fprintf(stderr, "safepath run: %s (see 'safepath run --help')\n", message.c_str());
  return kExitUsage;
}

template <int W, int H>
int run_loop(hal::SerialPort& port, const NavigatorConfig& config, Cell start, Cell goal, std::FILE* csv, double max_time_s) {
  auto firmware = std::make_unique<RobotFirmware<W, H>>(port, config);
  if (firmware->params_check() != ParamCheck::ok) {
    std::fprintf(stderr, "safepath run: bad parameters: %s\n", to_message(firmware->params_check()));
    return kExitUsage;
  }
  MonotonicClock clock;
  const std::uint64_t t0 = clock.now_us();
  const double res = config.resolution_m;
  firmware->start(0, GridPose{(start.x + 0.5) * res, (start.y + 0.5) * res, 0.0});
  firmware->set_goal(goal);
  std::fprintf(csv, "time_s,x_m,y_m,heading_deg,cmd_mm_s,cmd_deg_s,tick_us,sweeps,state,link\n");
  std::uint32_t overruns = 0;
  std::uint64_t tick = 0;
  NavigatorState state = NavigatorState::navigating;
  while (!g_stop_requested) {
    const std::uint64_t deadline = tick * kTickPeriodUs;
    clock.wait_until_us(t0 + deadline);
    const TickRecord r = firmware->tick(deadline);
    if (clock.now_us() > t0 + deadline + kTickPeriodUs) ++overruns;
    std::fprintf(csv, "%.1f,%.3f,%.3f,%.1f,%d,%d,%.0f,%u,%s,%s\n", static_cast<double>(deadline) * 1e-6, r.pose.x_m, r.pose.y_m,
                 r.pose.heading_rad * 180.0 / kPiValue, r.output.translation_mm_s, r.output.rotation_deg_s, r.compute_us,
                 r.output.sweeps, to_string(r.output.state), hal::p2os::to_string(r.link));
    state = r.output.state;
    if (state == NavigatorState::arrived || state == NavigatorState::no_path || state == NavigatorState::fault) break;
    if (static_cast<double>(deadline) * 1e-6 > max_time_s) break;
    ++tick;
  }
  firmware->shutdown(tick * kTickPeriodUs);
  std::fflush(csv);
  std::fprintf(stderr, "safepath run: %s after %.1f s, %u overruns, link %s\n", to_string(state),
               static_cast<double>(tick) * 0.1, overruns, hal::p2os::to_string(firmware->client().link_state()));
  return state == NavigatorState::arrived ? kExitOk : kExitNoPath;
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
  double max_time_s = 600.0;
  while (!args.empty() && args.error().empty()) {
    const std::string option = args.next();
    std::string value;
    if (option == "-h" || option == "--help") {
      print_run_help(stdout);
      return kExitOk;
    }
    if (option != "--map" && parse_query_option(option, args, query)) continue;
    if (parse_hnn_option(option, args, config.hnn, unused)) continue;
    if (option == "--port") {
      args.value_of(option, port_name);
    } else if (option == "--baud") {
      if (!args.value_of(option, value)) break;
      if (!parse_unsigned(value, baud)) args.fail("--baud needs a number");
    } else if (option == "--size") {
      if (!args.value_of(option, value)) break;
      if (!parse_cell(value, size) || size.x < 2 || size.y < 2 || size.x > 512 || size.y > 512) args.fail("--size needs W,H from 2 to 512");
    } else if (option == "--resolution") {
      if (!args.value_of(option, value)) break;
      if (!parse_double(value, config.resolution_m) || config.resolution_m < 0.02 || config.resolution_m > 1.0) {
        args.fail("--resolution needs metres per cell from 0.02 to 1");
      }
    } else if (option == "--csv") {
      args.value_of(option, csv_path);
    } else if (option == "--max-time") {
      if (!args.value_of(option, value)) break;
      if (!parse_double(value, max_time_s) || max_time_s <= 0) args.fail("--max-time needs seconds");
    } else {
      args.fail("unknown option '" + option + "'");
    }
  }
  if (!args.error().empty()) return usage_error(args.error());
  if (port_name.empty()) return usage_error("--port is required");
  if (!query.have_goal) return usage_error("--goal is required");
  if (!query.have_start) query.start = {5, 5};
  for (const Cell c : {query.start, query.goal}) {
    if (c.x < 0 || c.y < 0 || c.x >= size.x || c.y >= size.y) return usage_error("start and goal must lie inside --size");
  }
  OpenResult opened;
  if (port_name.rfind("tcp:", 0) == 0) {
    const std::string address = port_name.substr(4);
    const auto colon = address.rfind(':');
    unsigned long tcp_port = 0;
    if (colon == std::string::npos || !parse_unsigned(address.substr(colon + 1), tcp_port) || tcp_port > 65535) {
      return usage_error("--port tcp: needs tcp:HOST:PORT");
    }
    opened = connect_tcp(address.substr(0, colon), static_cast<int>(tcp_port));
  } else {
    opened = open_serial_device(port_name, static_cast<int>(baud));
  }
  if (opened.fd < 0) {
    std::fprintf(stderr, "safepath run: %s\n", opened.error.c_str());
    return kExitUsage;
  }
  FdSerialPort port(opened.fd);
  std::FILE* csv = stdout;
  if (!csv_path.empty() && !(csv = std::fopen(csv_path.c_str(), "w"))) {
    std::fprintf(stderr, "safepath run: cannot write %s\n", csv_path.c_str());
    return kExitUsage;
  }
  install_stop_handlers();
  const int code = size.x <= 128 && size.y <= 128 ? run_loop<128, 128>(port, config, query.start, query.goal, csv, max_time_s)
                                                  : run_loop<512, 512>(port, config, query.start, query.goal, csv, max_time_s);
  if (csv != stdout) std::fclose(csv);
  return code;
}

}  // namespace safepath::posix

// safepath sim: a simulated Pioneer 2 that P2OS clients (ARIA, the safepath
// firmware) connect to over TCP (MobileSim style, port 8101) or a pty.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <string>

#include "port_posix/cli/arguments.h"
#include "port_posix/cli/commands.h"
#include "port_posix/cli/plan_options.h"
#include "port_posix/cli/stop_signal.h"
#include "port_posix/p2sim/robot_sim.h"
#include "port_posix/p2sim/sim_pump.h"
#include "port_posix/serial/fd_serial.h"
#include "port_posix/serial/posix_clock.h"
#include "port_posix/worlds/bundled_world.h"

namespace safepath::posix {
namespace {

void print_sim_help(std::FILE* out) {
  std::fprintf(out,
               "usage: safepath sim [--world FILE --resolution M --start X,Y] [--listen HOST:PORT | --pty] [options]\n"
               "\n"
               "A simulated Pioneer 2-DX speaking P2OS: handshake, commands (VEL, RVEL, VEL2,\n"
               "MOVE, HEAD, DHEAD, DCHEAD, SETV/SETA/SETRV/SETRA limits, STOP, E_STOP, SETO),\n"
               "a SIP every 100 ms, 16 sonar discs (30 degree beam, 5 m), differential drive\n"
               "with acceleration limits, bumpers and stall on contact, the 2 s watchdog.\n"
               "Serves one client at a time until SIGINT or SIGTERM; each connection starts\n"
               "afresh (clock, parser, motion, motors), the robot standing where it was.\n"
               "A second client while one is served is refused (its connection is closed at\n"
               "once, with a log line).\n"
               "\n"
               "  --world FILE       MovingAI .map or PGM (default: the bundled 10 m office)\n"
               "  --resolution M     metres per cell (default 0.1)\n"
               "  --start X,Y        the robot's start cell (default 5,5), facing +x\n"
               "  --listen HOST:PORT TCP address (default 127.0.0.1:8101; other interfaces only if\n"
               "                     asked). Port 0 binds a free port. Once listening, stdout\n"
               "                     gets the stable line 'safepath sim: listening on HOST:PORT'\n"
               "                     with the real port, for scripts to read.\n"
               "  --pty              serve on a pseudo-terminal instead; its path is printed\n"
               "  --answer-config    reply to CONFIG requests (ARIA works either way)\n"
               "  --robot NAME       the robot type reported in SYNC2 and simulated: p2dx (default),\n"
               "                     p2de or p2at\n"
               "  --sonar-faults     harsher sonar: 3%% of readings a spurious short echo, 3%% lost,\n"
               "                     2%% the echo of a neighbouring disc\n"
               "  --seed N           seed of the sonar noise (default 1): same seed, same readings\n"
               "  --handshake-timeout S  drop a TCP client that has not sent OPEN within S seconds\n"
               "                     (default 10)\n"
               "  --idle-timeout S   drop a TCP client that sent nothing for S seconds (default 30)\n"
               "  --once             serve one client, then exit (0 when it touched nothing,\n"
               "                     1 after a contact)\n"
               "\n"
               "After each client the stable line 'safepath sim: session time_s T distance_m D\n"
               "contacts N min_clearance_m C cell X,Y' says what the robot did in it: the\n"
               "moves stopped by an obstacle, the smallest gap between its disc and the\n"
               "true world, and where it ended (map cell).\n"
               "  -h, --help         this text\n");
}

int usage_error(const std::string& message) { return command_usage_error("sim", message); }

struct ServeLimits {
  std::uint64_t handshake_timeout_us = 10000000;
  std::uint64_t idle_timeout_us = 30000000;
};

void say(const char* text) {
  std::printf("safepath sim: %s\n", text);
  std::fflush(stdout);
}

// Accepts and closes at once every connection waiting on server_fd: one
// robot, one client.
void refuse_waiting_clients(int server_fd) {
  if (server_fd < 0) return;
  for (int i = 0; i < 16; ++i) {
    pollfd p{server_fd, POLLIN, 0};
    if (poll(&p, 1, 0) <= 0) return;
    const int extra = accept4(server_fd, nullptr, nullptr, SOCK_CLOEXEC);
    if (extra < 0) return;
    ::close(extra);
    say("refused a second client: busy with one");
  }
}

// What the robot did during one connection, against the true world.
struct SessionRecord {
  std::uint64_t time_us = 0;
  double distance_m = 0.0;
  std::uint32_t contacts = 0;
  double min_clearance_m = 1e9;
};

void say_session(const SessionRecord& record, const RobotSim& sim, const GridMap& world, double resolution_m) {
  const GridPose at = world_to_map(sim.pose(), world.height * resolution_m);
  std::printf("safepath sim: session time_s %.1f distance_m %.2f contacts %u min_clearance_m %.3f cell %d,%d\n",
              static_cast<double>(record.time_us) * 1e-6, record.distance_m, static_cast<unsigned>(record.contacts),
              record.min_clearance_m, static_cast<int>(std::floor(at.x_m / resolution_m)),
              static_cast<int>(std::floor(at.y_m / resolution_m)));
  std::fflush(stdout);
}

// Serves one connection until it closes (or CLOSE on TCP, a time-out, or a
// signal). Each connection has its own clock, starting at 0.
SessionRecord serve(FdSerialPort& port, RobotSim& sim, bool tcp, int server_fd, const ServeLimits& limits) {
  MonotonicClock clock;
  const std::uint64_t t0 = clock.now_us();
  std::uint64_t next = 0;
  std::uint64_t last_heard = 0;
  SessionRecord record;
  const std::uint32_t contacts_before = sim.contacts();
  double last_x = sim.pose().x_m, last_y = sim.pose().y_m;
  const auto account = [&] {
    record.time_us = next;
    record.contacts = sim.contacts() - contacts_before;
    record.distance_m += std::hypot(sim.pose().x_m - last_x, sim.pose().y_m - last_y);
    last_x = sim.pose().x_m;
    last_y = sim.pose().y_m;
    const double clearance = sim.clearance_m();
    if (clearance < record.min_clearance_m) record.min_clearance_m = clearance;
  };
  sim.reset_link(0);
  account();
  while (!g_stop_requested) {
    next += 10000;
    clock.wait_until_us(t0 + next);
    if (tcp) refuse_waiting_clients(server_fd);
    const hal::SerialResult heard = feed_robot_sim(sim, port, next);
    if (heard.status != hal::SerialStatus::ok && tcp) return record;
    if (heard.bytes) last_heard = next;
    sim.advance(next);
    account();
    if (drain_robot_sim(sim, port).status != hal::SerialStatus::ok && tcp) return record;
    if (!tcp) continue;
    if (sim.close_requested()) return record;  // as MobileSim: CLOSE ends the TCP session
    if (sim.link() == RobotSim::Link::waiting && next > limits.handshake_timeout_us) {
      say("dropped a client that did not complete the handshake in time");
      return record;
    }
    if (next > last_heard + limits.idle_timeout_us) {
      say("dropped a client that went silent");
      return record;
    }
  }
  return record;
}

bool parse_seconds(const std::string& text, std::uint64_t& us) {
  double s = 0;
  if (!parse_double(text, s) || !(s > 0) || s > 86400) return false;
  us = static_cast<std::uint64_t>(s * 1e6);
  return true;
}

}  // namespace

int run_sim_command(int argc, char** argv) {
  Arguments args(argc, argv, 2);
  MapQuery query;
  MapLoadOptions map_options;
  SimConfig config;
  std::string listen = "127.0.0.1:8101";
  bool use_pty = false;
  bool once = false;
  ServeLimits limits;
  std::string option;
  while (args.next_option(option, print_sim_help)) {
    std::string value;
    if (option == "--world") {
      args.value_of(option, query.map_path);
    } else if (option == "--start") {
      parse_query_option(option, args, query);
    } else if (option == "--resolution") {
      if (!args.value_of(option, value)) break;
      if (!parse_double(value, config.resolution_m) || config.resolution_m < 0.02 || config.resolution_m > 1.0) {
        args.fail("--resolution needs metres per cell from 0.02 to 1");
      }
    } else if (option == "--listen") {
      args.value_of(option, listen);
    } else if (option == "--pty") {
      use_pty = true;
    } else if (option == "--once") {
      once = true;
    } else if (option == "--answer-config") {
      config.answer_config = true;
    } else if (option == "--robot") {
      if (!args.value_of(option, value)) break;
      const hal::p2os::RobotParams* robot = hal::p2os::find_robot(value.c_str());
      if (!robot || value.size() > 16) {
        args.fail("--robot needs p2dx, p2de or p2at");
      } else {
        config.robot = robot;
      }
    } else if (option == "--sonar-faults") {
      config.sonar_faults = SonarFaults::harsh();
    } else if (option == "--seed") {
      if (!args.value_of(option, value)) break;
      if (!parse_seed(value, config.seed)) args.fail("--seed needs a number from 0 to 4294967295");
    } else if (option == "--handshake-timeout") {
      if (!args.value_of(option, value)) break;
      if (!parse_seconds(value, limits.handshake_timeout_us))
        args.fail("--handshake-timeout needs seconds (0 to 86400)");
    } else if (option == "--idle-timeout") {
      if (!args.value_of(option, value)) break;
      if (!parse_seconds(value, limits.idle_timeout_us)) args.fail("--idle-timeout needs seconds (0 to 86400)");
    } else {
      args.fail("unknown option '" + option + "'");
    }
  }
  if (args.help_shown()) return kExitOk;
  if (!args.error().empty()) return usage_error(args.error());
  const auto colon = listen.rfind(':');
  unsigned long tcp_port = 0;
  if (colon == std::string::npos || !parse_unsigned(listen.substr(colon + 1), tcp_port) || tcp_port > 65535) {
    return usage_error("--listen needs HOST:PORT");
  }
  if (!query.have_start) query.start = {5, 5};
  map_options.max_width = map_options.max_height = 4096;
  const MapLoadResult loaded = load_map_or_office(query.map_path, map_options);
  if (!loaded.ok) {
    std::fprintf(stderr, "safepath sim: %s\n", loaded.error.c_str());
    return kExitUsage;
  }
  const GridMap& world = loaded.map;
  const Cell s = query.start;
  if (s.x < 0 || s.y < 0 || s.x >= world.width || s.y >= world.height || world.is_blocked(s.x, s.y)) {
    return usage_error("--start must be a free cell inside the world");
  }
  install_stop_handlers();
  RobotSim sim(world, config,
               map_to_world(GridPose{(s.x + 0.5) * config.resolution_m, (s.y + 0.5) * config.resolution_m, 0.0},
                            world.height * config.resolution_m));
  if (use_pty) {
    const OpenResult pty = open_pty_master();
    if (pty.fd < 0) {
      std::fprintf(stderr, "safepath sim: %s\n", pty.error.c_str());
      return kExitUsage;
    }
    std::printf("safepath sim: serving P2OS on %s\n", pty.path.c_str());
    std::fflush(stdout);
    FdSerialPort port(pty.fd);
    const SessionRecord record = serve(port, sim, false, -1, limits);
    say_session(record, sim, world, config.resolution_m);
    std::printf("safepath sim: stopped\n");
    return once && record.contacts > 0 ? kExitNoPath : kExitOk;
  }
  const OpenResult server = listen_tcp(listen.substr(0, colon), static_cast<int>(tcp_port));
  if (server.fd < 0) {
    std::fprintf(stderr, "safepath sim: %s\n", server.error.c_str());
    return kExitUsage;
  }
  sockaddr_in bound{};
  socklen_t bound_size = sizeof bound;
  getsockname(server.fd, reinterpret_cast<sockaddr*>(&bound), &bound_size);  // the real port when 0 was asked
  std::printf("safepath sim: listening on %s:%u\n", listen.substr(0, colon).c_str(),
              static_cast<unsigned>(ntohs(bound.sin_port)));
  std::fflush(stdout);
  int status = kExitOk;
  while (!g_stop_requested) {
    pollfd p{server.fd, POLLIN, 0};
    if (poll(&p, 1, 200) <= 0) continue;
    const int client = accept4(server.fd, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (client < 0) continue;
    say("client connected");
    FdSerialPort connection(client);
    const int flags = 1;
    setsockopt(client, SOL_SOCKET, SO_KEEPALIVE, &flags, sizeof flags);
    const SessionRecord record = serve(connection, sim, true, server.fd, limits);
    say("client gone");
    say_session(record, sim, world, config.resolution_m);
    if (record.contacts > 0) status = kExitNoPath;
    if (once) break;
  }
  ::close(server.fd);
  std::printf("safepath sim: stopped\n");
  return once ? status : kExitOk;
}

}  // namespace safepath::posix

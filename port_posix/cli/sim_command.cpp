// safepath sim: a simulated Pioneer 2 that P2OS clients (ARIA, the safepath
// firmware) connect to over TCP (MobileSim style, port 8101) or a pty.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <string>

#include "port_posix/cli/arguments.h"
#include "port_posix/cli/commands.h"
#include "port_posix/cli/plan_options.h"
#include "port_posix/cli/stop_signal.h"
#include "port_posix/p2sim/robot_sim.h"
#include "port_posix/serial/fd_serial.h"
#include "port_posix/serial/posix_clock.h"

namespace safepath::posix {
namespace {

void print_sim_help(std::FILE* out) {
  std::fprintf(out,
               "usage: safepath sim [--world FILE --resolution M --start X,Y] [--listen HOST:PORT | --pty] [options]\n"
               "\n"
               "A simulated Pioneer 2-DX speaking P2OS: handshake, commands, a SIP every 100 ms,\n"
               "16 sonar discs (30 degree beam, 5 m), differential drive with acceleration\n"
               "limits, bumpers and stall on contact, the 2 s watchdog. Serves one client\n"
               "after another until SIGINT or SIGTERM.\n"
               "\n"
               "  --world FILE       MovingAI .map or PGM (default: the bundled 10 m office)\n"
               "  --resolution M     metres per cell (default 0.1)\n"
               "  --start X,Y        the robot's start cell (default 5,5), facing +x\n"
               "  --listen HOST:PORT TCP address (default 127.0.0.1:8101; other interfaces only if asked)\n"
               "  --pty              serve on a pseudo-terminal instead; its path is printed\n"
               "  --answer-config    reply to CONFIG requests (ARIA works either way)\n"
               "  -h, --help         this text\n");
}

int usage_error(const std::string& message) {
  std::fprintf(stderr, "safepath sim: %s (see 'safepath sim --help')\n", message.c_str());
  return kExitUsage;
}

// Serves one connection until it closes (or CLOSE on TCP, or a signal).
void serve(FdSerialPort& port, RobotSim& sim, bool hang_up_on_close) {
  MonotonicClock clock;
  const std::uint64_t t0 = clock.now_us();
  std::uint64_t next = 0;
  std::uint8_t buffer[4096];
  sim.reset_link();
  while (!g_stop_requested) {
    next += 10000;
    clock.wait_until_us(t0 + next);
    const hal::SerialResult r = port.read(buffer, sizeof buffer);
    if (r.status == hal::SerialStatus::closed && hang_up_on_close) return;
    if (r.bytes) sim.receive(buffer, r.bytes, next);
    sim.advance(next);
    auto& out = sim.outgoing();
    if (!out.empty()) {
      const hal::SerialResult w = port.write(out.data(), out.size());
      if (w.status != hal::SerialStatus::ok && hang_up_on_close) return;
      out.erase(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(w.bytes));
    }
    if (hang_up_on_close && sim.close_requested()) return;  // as MobileSim: CLOSE ends the TCP session
  }
}

}  // namespace

int run_sim_command(int argc, char** argv) {
  Arguments args(argc, argv, 2);
  MapQuery query;
  MapLoadOptions map_options;
  SimConfig config;
  std::string listen = "127.0.0.1:8101";
  bool use_pty = false;
  while (!args.empty() && args.error().empty()) {
    const std::string option = args.next();
    std::string value;
    if (option == "-h" || option == "--help") {
      print_sim_help(stdout);
      return kExitOk;
    }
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
    } else if (option == "--answer-config") {
      config.answer_config = true;
    } else {
      args.fail("unknown option '" + option + "'");
    }
  }
  if (!args.error().empty()) return usage_error(args.error());
  const auto colon = listen.rfind(':');
  unsigned long tcp_port = 0;
  if (colon == std::string::npos || !parse_unsigned(listen.substr(colon + 1), tcp_port) || tcp_port > 65535) {
    return usage_error("--listen needs HOST:PORT");
  }
  if (query.map_path.empty()) query.map_path = SAFEPATH_WORLDS_DIR "/office.map";
  if (!query.have_start) query.start = {5, 5};
  map_options.max_width = map_options.max_height = 4096;
  const MapLoadResult loaded = load_map_file(query.map_path, map_options);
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
  RobotSim sim(world, config, TruePose{(s.x + 0.5) * config.resolution_m, world.height * config.resolution_m - (s.y + 0.5) * config.resolution_m, 0.0});
  if (use_pty) {
    const OpenResult pty = open_pty_master();
    if (pty.fd < 0) {
      std::fprintf(stderr, "safepath sim: %s\n", pty.error.c_str());
      return kExitUsage;
    }
    std::printf("safepath sim: serving P2OS on %s\n", pty.path.c_str());
    std::fflush(stdout);
    FdSerialPort port(pty.fd);
    serve(port, sim, false);
    std::printf("safepath sim: stopped\n");
    return kExitOk;
  }
  const OpenResult server = listen_tcp(listen.substr(0, colon), static_cast<int>(tcp_port));
  if (server.fd < 0) {
    std::fprintf(stderr, "safepath sim: %s\n", server.error.c_str());
    return kExitUsage;
  }
  sockaddr_in bound{};
  socklen_t bound_size = sizeof bound;
  getsockname(server.fd, reinterpret_cast<sockaddr*>(&bound), &bound_size);  // the real port when 0 was asked
  std::printf("safepath sim: listening on %s:%u\n", listen.substr(0, colon).c_str(), static_cast<unsigned>(ntohs(bound.sin_port)));
  std::fflush(stdout);
  while (!g_stop_requested) {
    pollfd p{server.fd, POLLIN, 0};
    if (poll(&p, 1, 200) <= 0) continue;
    const int client = accept4(server.fd, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (client < 0) continue;
    std::printf("safepath sim: client connected\n");
    std::fflush(stdout);
    FdSerialPort connection(client);
    const int flags = 1;
    setsockopt(client, SOL_SOCKET, SO_KEEPALIVE, &flags, sizeof flags);
    serve(connection, sim, true);
    std::printf("safepath sim: client gone\n");
    std::fflush(stdout);
  }
  ::close(server.fd);
  std::printf("safepath sim: stopped\n");
  return kExitOk;
}

}  // namespace safepath::posix

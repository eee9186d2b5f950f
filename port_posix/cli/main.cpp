// safepath: the host command-line front end of the planner firmware.
#include <cstdio>
#include <cstring>
#include <exception>

#include "port_posix/cli/commands.h"

namespace {

void print_help(std::FILE* out) {
  std::fprintf(out,
               "usage: safepath <command> [options]\n"
               "\n"
               "Safe path planning with the Hopfield-network planner (CDT-ordered Gauss-Seidel).\n"
               "\n"
               "commands:\n"
               "  demo    the robot experiment: firmware + simulated Pioneer 2 over a pty\n"
               "  eval    the closed-loop campaign: round trips on a suite of worlds and seeds\n"
               "  plan    plan a safe path on a map file (MovingAI .map or PGM)\n"
               "  sim     a simulated Pioneer 2 (P2OS over TCP 8101 or a pty)\n"
               "  run     the firmware loop in real time against any P2OS robot\n"
               "  explore on-line planning in an unknown world (the paper's Section VI.2)\n"
               "  bench   benchmark replans against A* (and, with --explore, D* Lite)\n"
               "\n"
               "Run 'safepath <command> --help' for the options of a command.\n");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace safepath::posix;
  if (argc < 2) {
    print_help(stderr);
    return kExitUsage;
  }
  const char* command = argv[1];
  try {
    if (std::strcmp(command, "-h") == 0 || std::strcmp(command, "--help") == 0 || std::strcmp(command, "help") == 0) {
      print_help(stdout);
      return kExitOk;
    }
    if (std::strcmp(command, "plan") == 0) return run_plan_command(argc, argv);
    if (std::strcmp(command, "bench") == 0) return run_bench_command(argc, argv);
    if (std::strcmp(command, "explore") == 0) return run_explore_command(argc, argv);
    if (std::strcmp(command, "demo") == 0) return run_demo_command(argc, argv);
    if (std::strcmp(command, "eval") == 0) return run_eval_command(argc, argv);
    if (std::strcmp(command, "sim") == 0) return run_sim_command(argc, argv);
    if (std::strcmp(command, "run") == 0) return run_run_command(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "safepath %s: internal error: %s\n", command, e.what());
    return kExitUsage;
  }
  std::fprintf(stderr, "safepath: unknown command '%s' (see 'safepath --help')\n", command);
  return kExitUsage;
}

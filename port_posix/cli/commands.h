// The safepath subcommands (one binary, `safepath <command> ...`).
#pragma once

namespace safepath::posix {

constexpr int kExitOk = 0;
constexpr int kExitNoPath = 1;  // no path / goal not reached (sim --once: a contact)
constexpr int kExitUsage = 2;   // bad usage, parameters or input file
constexpr int kExitLink = 3;    // run: no robot answered, robot refused, or the link stayed down

int run_plan_command(int argc, char** argv);
int run_bench_command(int argc, char** argv);
int run_explore_command(int argc, char** argv);
int run_bench_explore(bool json, bool include_large);
int run_demo_command(int argc, char** argv);
int run_eval_command(int argc, char** argv);
int run_sim_command(int argc, char** argv);
int run_run_command(int argc, char** argv);

}  // namespace safepath::posix

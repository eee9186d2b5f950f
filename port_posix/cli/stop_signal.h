// SIGINT/SIGTERM ask long-running commands (sim, run) to stop cleanly.
#pragma once

#include <csignal>

namespace safepath::posix {

inline volatile std::sig_atomic_t g_stop_requested = 0;

inline void install_stop_handlers() {
  const auto handler = [](int) { g_stop_requested = 1; };
  std::signal(SIGINT, handler);
  std::signal(SIGTERM, handler);
  std::signal(SIGPIPE, SIG_IGN);
}

}  // namespace safepath::posix

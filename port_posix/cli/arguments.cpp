#include "port_posix/cli/arguments.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "port_posix/cli/commands.h"

namespace safepath::posix {

Arguments::Arguments(int argc, char** argv, int first) {
  for (int i = first; i < argc; ++i) args_.emplace_back(argv[i]);
}

bool Arguments::value_of(const std::string& option, std::string& out) {
  if (empty()) {
    fail(option + " needs a value");
    return false;
  }
  // "--svg --csv" means the value was left out, not a file named "--csv"
  // (a file of that name can still be given as ./--csv).
  if (peek().size() > 2 && peek().compare(0, 2, "--") == 0) {
    fail(option + " needs a value before '" + peek() + "'");
    return false;
  }
  out = next();
  return true;
}

bool parse_long(const std::string& text, long& out) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || end == text.c_str() || *end != '\0') return false;
  out = v;
  return true;
}

bool parse_cell(const std::string& text, Cell& out) {
  const auto comma = text.find(',');
  if (comma == std::string::npos) return false;
  long x = 0;
  long y = 0;
  if (!parse_long(text.substr(0, comma), x) || !parse_long(text.substr(comma + 1), y)) return false;
  if (x < -(1L << 30) || x > (1L << 30) || y < -(1L << 30) || y > (1L << 30)) return false;
  out = Cell{static_cast<std::int32_t>(x), static_cast<std::int32_t>(y)};
  return true;
}

bool parse_double(const std::string& text, double& out) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (errno != 0 || end == text.c_str() || *end != '\0' || !std::isfinite(v)) return false;
  out = v;
  return true;
}

bool parse_unsigned(const std::string& text, unsigned long& out) {
  long v = 0;
  if (!parse_long(text, v) || v < 0) return false;
  out = static_cast<unsigned long>(v);
  return true;
}

bool parse_seed(const std::string& text, std::uint32_t& out) {
  unsigned long value = 0;
  if (!parse_unsigned(text, value) || value > 0xFFFFFFFFul) return false;
  out = static_cast<std::uint32_t>(value);
  return true;
}

int command_usage_error(const char* command, const std::string& message) {
  std::fprintf(stderr, "safepath %s: %s (see 'safepath %s --help')\n", command, message.c_str(), command);
  return kExitUsage;
}

}  // namespace safepath::posix

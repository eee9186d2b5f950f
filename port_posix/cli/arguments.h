// Command-line argument helpers shared by the subcommands: every parse
// failure becomes a one-line reason, never an exception escaping main.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "core/plan/grid.h"
#include "port_posix/output/printable.h"

namespace safepath::posix {

class Arguments {
 public:
  Arguments(int argc, char** argv, int first);

  bool empty() const { return position_ >= args_.size(); }
  const std::string& peek() const { return args_[position_]; }
  std::string next() { return args_[position_++]; }
  // The value after an option; sets error() when missing.
  bool value_of(const std::string& option, std::string& out);

  // The option loop every command runs: the next option, or false at the
  // end, after an error, or when it was -h/--help (the help is printed to
  // stdout and help_shown() is true: the command exits with status 0).
  bool next_option(std::string& option, void (*print_help)(std::FILE*)) {
    if (empty() || !error_.empty() || help_shown_) return false;
    option = next();
    if (option == "-h" || option == "--help") {
      print_help(stdout);
      help_shown_ = true;
      return false;
    }
    return true;
  }
  bool help_shown() const { return help_shown_; }

  const std::string& error() const { return error_; }
  // The message may quote what the user typed: it is kept printable and short.
  void fail(const std::string& message) {
    if (error_.empty()) error_ = printable(message, 300);
  }

 private:
  std::vector<std::string> args_;
  std::size_t position_ = 0;
  std::string error_;
  bool help_shown_ = false;
};

bool parse_cell(const std::string& text, Cell& out);      // "X,Y"
bool parse_double(const std::string& text, double& out);  // finite
bool parse_unsigned(const std::string& text, unsigned long& out);
// A --seed value: a whole number from 0 to 2^32 - 1.
bool parse_seed(const std::string& text, std::uint32_t& out);

// "safepath COMMAND: MESSAGE (see 'safepath COMMAND --help')" on stderr;
// returns the usage exit status.
int command_usage_error(const char* command, const std::string& message);

}  // namespace safepath::posix

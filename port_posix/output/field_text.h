// --field-out: the potential as text, H lines of W numbers, each ln(x) at
// that cell, "-inf" where x = 0 (obstacle or unreachable).
#pragma once

#include <cstdio>
#include <string>

#include "core/plan/grid.h"

namespace safepath::posix {

template <typename P>
bool write_field_text(const P& planner, const std::string& path, std::string& error) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (!file) {
    error = "cannot write field file '" + path + "'";
    return false;
  }
  for (int y = 0; y < planner.height(); ++y) {
    for (int x = 0; x < planner.width(); ++x) {
      const double v = planner.log_potential(Cell{x, y});
      if (x > 0) std::fputc(' ', file);
      if (v == -HUGE_VAL)
        std::fputs("-inf", file);
      else
        std::fprintf(file, "%.9g", v);
    }
    std::fputc('\n', file);
  }
  const bool ok = std::fclose(file) == 0;
  if (!ok) error = "error writing field file '" + path + "'";
  return ok;
}

}  // namespace safepath::posix

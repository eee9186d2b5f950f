// Compiled with -fno-exceptions -fno-rtti: every core header must build so.
#include "core/cdt.h"
#include "core/distance_transform.h"
#include "core/ext_float.h"
#include "core/grid.h"
#include "core/hnn_field.h"
#include "core/hnn_params.h"
#include "core/path.h"
#include "core/planner.h"
#include "core/status.h"

namespace {
// Instantiate the templates so their bodies are compiled, not only parsed.
safepath::Planner<16, 12> g_planner;
}  // namespace

int safepath_freestanding_check() {
  const auto status = g_planner.plan({0, 0}, {15, 11}, safepath::SweepBudget{});
  return static_cast<int>(status);
}

// Planning must not touch the heap: global operator new (and, outside the
// sanitizer build, malloc) are replaced by counting versions.
#include <atomic>
#include <cstdlib>
#include <new>

#include "core/nav/navigator.h"
#include "core/plan/planner.h"
#include "port_posix/explore/grid_explorer.h"
#include "port_posix/maps/map_generators.h"
#include "tests/support/catch.h"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
void count() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

void* operator new(std::size_t size) {
  count();
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  count();
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  count();
  return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  count();
  return std::malloc(size ? size : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

#if !defined(__SANITIZE_ADDRESS__)
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void* malloc(std::size_t size) {
  count();
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t n, std::size_t size) {
  count();
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, std::size_t size) {
  count();
  return __libc_realloc(p, size);
}
#endif

namespace {
safepath::Planner<200, 200> g_planner;  // static placement, as on a target
}

TEST_CASE("Planning a path on a 200x200 map allocates nothing", "[core][allocation]") {
  using namespace safepath;
  const auto map = posix::random_blocks_map(200, 200, 0.15, 11);
  const Cell start = posix::nearest_free(map, 1, 1);
  const Cell goal = posix::nearest_free(map, 198, 198);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) g_planner.set_obstacle(Cell{x, y}, map.is_blocked(x, y));
  g_allocations = 0;
  g_counting = true;
  const PlanStatus first = g_planner.plan(start, goal, SweepBudget{});
  g_planner.set_obstacle(Cell{100, 100}, true);  // an on-line edit and re-plan
  const PlanStatus second = g_planner.plan(start, goal, SweepBudget{});
  SweepBudget converge;
  converge.until_converged = true;
  const PlanStatus third = g_planner.plan(start, goal, converge);
  g_counting = false;
  REQUIRE(first == PlanStatus::ok);
  REQUIRE(second == PlanStatus::ok);
  REQUIRE(third == PlanStatus::ok);
  CHECK(g_planner.path().size() > 200);
  CHECK(g_allocations.load() == 0);
}

TEST_CASE("The allocation counter itself counts", "[core][allocation]") {
  g_allocations = 0;
  g_counting = true;
  int* volatile p = new int(3);
  g_counting = false;
  delete p;
  CHECK(g_allocations.load() >= 1);
}

namespace {
safepath::GridExplorer<100, 100> g_explorer;  // the robot's memory, static
}

TEST_CASE("On-line decisions (observe, re-plan, step) allocate nothing", "[core][allocation][explore]") {
  using namespace safepath;
  const auto world = posix::rooms_map(100, 100, 19, 3, 7);
  g_explorer.reset(100, 100);
  Cell position = posix::nearest_free(world, 2, 2);
  const Cell goal = posix::nearest_free(world, 97, 97);
  // The sensor's readings are prepared outside the counted window, as a
  // HAL driver would fill a static buffer.
  static CellObservation readings[441];
  long allocations = 0;
  int decisions = 0;
  while (position != goal && decisions < 2000) {
    std::size_t n = 0;
    for (int dy = -10; dy <= 10; ++dy)
      for (int dx = -10; dx <= 10; ++dx) {
        const Cell c{position.x + dx, position.y + dy};
        if (c.x >= 0 && c.y >= 0 && c.x < 100 && c.y < 100 && dx * dx + dy * dy <= 100)
          readings[n++] = {c, world.is_blocked(c.x, c.y)};
      }
    g_allocations = 0;
    g_counting = true;
    g_explorer.observe(readings, n);
    const Decision d = g_explorer.decide(position, goal);
    g_counting = false;
    allocations += g_allocations.load();
    REQUIRE(d.status == PlanStatus::ok);
    position = d.next;
    ++decisions;
  }
  CHECK(position == goal);
  CHECK(decisions > 100);
  CHECK(allocations == 0);
}

namespace {
safepath::Navigator<100, 100> g_navigator;
}

TEST_CASE("Navigator ticks (map, plan, follow) allocate nothing", "[core][allocation][navigator]") {
  using namespace safepath;
  REQUIRE(g_navigator.configure(NavigatorConfig{}) == ParamCheck::ok);
  g_navigator.set_origin(GridPose{0.55, 0.55, 0.0});
  g_navigator.set_goal(Cell{80, 80});
  static SonarMount mounts[16];
  for (int d = 0; d < 16; ++d) mounts[d] = {0, 0, static_cast<std::int16_t>(d * 22 - 170)};
  static SonarReading readings[16];
  long allocations = 0;
  for (int tick = 0; tick < 50; ++tick) {
    for (int d = 0; d < 16; ++d)
      readings[d] = {static_cast<std::uint8_t>(d), static_cast<std::uint16_t>(600 + 40 * d), 0, true};
    NavigatorInput in;
    in.link_up = true;
    in.drive.odometry.x_mm = 20.0 * tick;
    in.readings = readings;
    in.reading_count = 16;
    in.mounts = mounts;
    in.mount_count = 16;
    g_allocations = 0;
    g_counting = true;
    const NavigatorOutput out = g_navigator.tick(in);
    g_counting = false;
    allocations += g_allocations.load();
    REQUIRE(out.state != NavigatorState::fault);
  }
  CHECK(allocations == 0);
}

// Must NOT link: std::vector allocates, and the heap ban turns that into an
// undefined __wrap__Znwj (the heap_ban_link_fails test expects the failure).
#include <vector>

extern "C" int app_main() {
  std::vector<int> values(16, 1);
  return values[3] - 1;
}

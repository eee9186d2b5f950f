// The MovingAI and PGM loaders fed arbitrary files: a map that loads has
// the size it declares, within the limits; anything else is a one-line
// error that quotes only printable text.
#include <string>

#include "port_posix/maps/grid_map.h"
#include "tests/fuzz/fuzz_input.h"

using namespace safepath;
using namespace safepath::posix;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string content(reinterpret_cast<const char*>(data), size);
  MapLoadOptions options;
  options.max_width = options.max_height = 256;
  const MapLoadResult r = parse_map_text(content, options);
  if (r.ok) {
    SAFEPATH_FUZZ_CHECK(r.map.width >= 1 && r.map.height >= 1 && r.map.width <= 256 && r.map.height <= 256);
    SAFEPATH_FUZZ_CHECK(r.map.blocked.size() == static_cast<std::size_t>(r.map.width) * r.map.height);
  } else {
    SAFEPATH_FUZZ_CHECK(!r.error.empty() && r.error.size() < 400);
    for (char c : r.error)
      SAFEPATH_FUZZ_CHECK(static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7F);
  }
  return 0;
}

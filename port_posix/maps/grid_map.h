// A binary obstacle map loaded from a file (host side; the core never sees
// files). x = column, y = row from the top-left, as in MovingAI maps.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace safepath::posix {

struct GridMap {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> blocked;  // row-major, 1 = obstacle

  bool is_blocked(int x, int y) const { return blocked[static_cast<std::size_t>(y) * width + x] != 0; }
};

struct MapLoadResult {
  bool ok = false;
  std::string error;  // one line, for stderr
  GridMap map;
};

struct MapLoadOptions {
  double pgm_threshold = 0.5;  // PGM pixels darker than this fraction of maxval are obstacles
  int max_width = 1024;        // larger maps are refused, not truncated
  int max_height = 1024;
};

// Reads a MovingAI .map ('.', 'G', 'S' free, everything else blocked) or a
// binary (P5) or ASCII (P2) PGM, chosen by the file's first bytes.
MapLoadResult load_map_file(const std::string& path, const MapLoadOptions& options);
MapLoadResult parse_map_text(const std::string& content, const MapLoadOptions& options);

// The map as MovingAI .map text ('.' free, '@' obstacle), which
// parse_map_text reads back to the same cells.
std::string to_map_text(const GridMap& map);

}  // namespace safepath::posix

// The office world (port_posix/worlds/office.map) compiled into the
// binary, so `safepath demo`, `sim`, `eval` and `bench --explore` work
// wherever the binary is copied, without the source tree.
#pragma once

#include <string>

#include "port_posix/maps/grid_map.h"

namespace safepath::posix {

// The office map's MovingAI text, as in the source tree at build time.
const char* bundled_office_map_text();

// How outputs name the bundled office.
inline constexpr const char* kBundledOfficeName = "the bundled office";

// The map file at `path`, or the bundled office when `path` is empty.
MapLoadResult load_map_or_office(const std::string& path, const MapLoadOptions& options);

}  // namespace safepath::posix

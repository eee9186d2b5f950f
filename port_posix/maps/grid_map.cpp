#include "port_posix/maps/grid_map.h"

#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "port_posix/output/printable.h"

namespace safepath::posix {
namespace {

constexpr std::size_t kMaxFileBytes = 64u << 20;  // far above a 1024x1024 map

MapLoadResult failure(std::string message) {
  MapLoadResult result;
  result.error = std::move(message);
  return result;
}

bool parse_int_in_range(const std::string& token, int low, int high, int& out) {
  if (token.empty() || token.size() > 9) return false;
  long value = 0;
  for (char c : token) {
    if (c < '0' || c > '9') return false;
    value = value * 10 + (c - '0');
  }
  if (value < low || value > high) return false;
  out = static_cast<int>(value);
  return true;
}

bool parse_positive_int(const std::string& token, int limit, int& out) {
  return parse_int_in_range(token, 1, limit, out);
}

std::string size_limit_message(int width, int height, const MapLoadOptions& options) {
  return "map is " + std::to_string(width) + "x" + std::to_string(height) +
         " cells; the largest compiled planner capacity is " + std::to_string(options.max_width) + "x" +
         std::to_string(options.max_height);
}

// Reads one header line "key value" of a MovingAI map.
bool read_header_value(std::istringstream& in, const char* key, std::string& value) {
  std::string line;
  if (!std::getline(in, line)) return false;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::istringstream fields(line);
  std::string name;
  fields >> name >> value;
  std::string extra;
  return name == key && !value.empty() && !(fields >> extra);
}

MapLoadResult parse_movingai(const std::string& content, const MapLoadOptions& options) {
  std::istringstream in(content);
  std::string type;
  std::string height_text;
  std::string width_text;
  if (!read_header_value(in, "type", type)) return failure("MovingAI map: first line must be 'type <name>'");
  if (!read_header_value(in, "height", height_text)) return failure("MovingAI map: second line must be 'height H'");
  if (!read_header_value(in, "width", width_text)) return failure("MovingAI map: third line must be 'width W'");
  int height = 0;
  int width = 0;
  constexpr int kSanity = 1 << 20;
  if (!parse_positive_int(height_text, kSanity, height))
    return failure("MovingAI map: bad height '" + printable(height_text, 32) + "'");
  if (!parse_positive_int(width_text, kSanity, width))
    return failure("MovingAI map: bad width '" + printable(width_text, 32) + "'");
  if (width > options.max_width || height > options.max_height)
    return failure(size_limit_message(width, height, options));
  std::string line;
  if (!std::getline(in, line)) return failure("MovingAI map: missing 'map' line");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "map") return failure("MovingAI map: fourth line must be 'map'");
  MapLoadResult result;
  result.map.width = width;
  result.map.height = height;
  result.map.blocked.assign(static_cast<std::size_t>(width) * height, 1);
  for (int y = 0; y < height; ++y) {
    if (!std::getline(in, line)) {
      return failure("MovingAI map: " + std::to_string(height) + " rows declared but only " + std::to_string(y) +
                     " found");
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (static_cast<int>(line.size()) != width) {
      return failure("MovingAI map: row " + std::to_string(y) + " has " + std::to_string(line.size()) +
                     " cells, expected " + std::to_string(width));
    }
    for (int x = 0; x < width; ++x) {
      const char c = line[static_cast<std::size_t>(x)];
      const bool free_cell = c == '.' || c == 'G' || c == 'S';
      result.map.blocked[static_cast<std::size_t>(y) * width + x] = free_cell ? 0 : 1;
    }
  }
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty()) return failure("MovingAI map: unexpected text after the last row");
  }
  result.ok = true;
  return result;
}

// PGM header token, skipping white space and '#' comments.
bool next_pgm_token(const std::string& s, std::size_t& pos, std::string& token) {
  token.clear();
  while (pos < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[pos]);
    if (c == '#') {
      while (pos < s.size() && s[pos] != '\n') ++pos;
    } else if (std::isspace(c)) {
      ++pos;
    } else {
      break;
    }
  }
  while (pos < s.size() && !std::isspace(static_cast<unsigned char>(s[pos])) && s[pos] != '#') token += s[pos++];
  return !token.empty();
}

MapLoadResult parse_pgm(const std::string& content, const MapLoadOptions& options) {
  const bool binary = content[1] == '5';
  std::size_t pos = 2;
  std::string token;
  int width = 0;
  int height = 0;
  int maxval = 0;
  constexpr int kSanity = 1 << 20;
  if (!next_pgm_token(content, pos, token) || !parse_positive_int(token, kSanity, width))
    return failure("PGM: bad width");
  if (!next_pgm_token(content, pos, token) || !parse_positive_int(token, kSanity, height))
    return failure("PGM: bad height");
  if (!next_pgm_token(content, pos, token) || !parse_positive_int(token, 65535, maxval))
    return failure("PGM: bad maxval (1..65535)");
  if (width > options.max_width || height > options.max_height)
    return failure(size_limit_message(width, height, options));
  const std::size_t count = static_cast<std::size_t>(width) * height;
  std::vector<int> pixels(count);
  if (binary) {
    if (pos >= content.size() || !std::isspace(static_cast<unsigned char>(content[pos])))
      return failure("PGM: missing white space after maxval");
    ++pos;  // exactly one white-space byte before the raster
    const std::size_t bytes_per_pixel = maxval > 255 ? 2 : 1;
    if (content.size() - pos < count * bytes_per_pixel) return failure("PGM: raster is truncated");
    for (std::size_t i = 0; i < count; ++i) {
      const auto hi = static_cast<unsigned char>(content[pos + i * bytes_per_pixel]);
      pixels[i] = bytes_per_pixel == 2 ? (hi << 8) | static_cast<unsigned char>(content[pos + i * 2 + 1]) : hi;
    }
  } else {
    for (std::size_t i = 0; i < count; ++i) {
      if (!next_pgm_token(content, pos, token) || !parse_int_in_range(token, 0, 65535, pixels[i])) {
        return failure("PGM: raster is truncated or not a number at pixel " + std::to_string(i));
      }
    }
  }
  MapLoadResult result;
  result.map.width = width;
  result.map.height = height;
  result.map.blocked.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    if (pixels[i] > maxval) return failure("PGM: pixel value above maxval");
    result.map.blocked[i] = pixels[i] < options.pgm_threshold * maxval ? 1 : 0;
  }
  result.ok = true;
  return result;
}

}  // namespace

MapLoadResult parse_map_text(const std::string& content, const MapLoadOptions& options) {
  if (content.size() >= 2 && content[0] == 'P' && (content[1] == '2' || content[1] == '5'))
    return parse_pgm(content, options);
  if (content.compare(0, 5, "type ") == 0) return parse_movingai(content, options);
  return failure("unknown map format: expected a MovingAI .map ('type ...') or a PGM (P2/P5)");
}

std::string to_map_text(const GridMap& map) {
  std::string text =
      "type octile\nheight " + std::to_string(map.height) + "\nwidth " + std::to_string(map.width) + "\nmap\n";
  text.reserve(text.size() + static_cast<std::size_t>(map.width + 1) * static_cast<std::size_t>(map.height));
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) text += map.is_blocked(x, y) ? '@' : '.';
    text += '\n';
  }
  return text;
}

MapLoadResult load_map_file(const std::string& path, const MapLoadOptions& options) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return failure("cannot open map file '" + printable(path, 200) + "'");
  std::string content;
  char buffer[1 << 16];
  while (file.read(buffer, sizeof buffer) || file.gcount() > 0) {
    content.append(buffer, static_cast<std::size_t>(file.gcount()));
    if (content.size() > kMaxFileBytes) return failure("map file '" + printable(path, 200) + "' is larger than 64 MiB");
  }
  if (file.bad()) return failure("error reading map file '" + printable(path, 200) + "'");
  MapLoadResult result = parse_map_text(content, options);
  if (!result.ok) result.error = printable(path, 200) + ": " + result.error;
  return result;
}

}  // namespace safepath::posix

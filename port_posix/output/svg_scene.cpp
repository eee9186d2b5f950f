#include "port_posix/output/svg_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "port_posix/output/png.h"

namespace safepath::posix {
namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", v);
  std::string s = buffer;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

}  // namespace

void colour_ramp(double t, std::uint8_t rgb[3]) {
  static const double kStops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  for (int c = 0; c < 3; ++c) {
    rgb[c] = static_cast<std::uint8_t>(std::lround(kStops[i][c] + (kStops[i + 1][c] - kStops[i][c]) * f));
  }
}

std::vector<SvgScene::Segment> contour_segments(int width, int height, const std::vector<double>& values,
                                                const std::vector<double>& levels) {
  std::vector<SvgScene::Segment> segments;
  auto at = [&](int x, int y) { return values[static_cast<std::size_t>(y) * width + x]; };
  for (double level : levels) {
    for (int y = 0; y + 1 < height; ++y) {
      for (int x = 0; x + 1 < width; ++x) {
        // Corners counter-clockwise from top-left, at cell centres.
        const double v[4] = {at(x, y), at(x + 1, y), at(x + 1, y + 1), at(x, y + 1)};
        const Point2 p[4] = {{x + 0.5, y + 0.5}, {x + 1.5, y + 0.5}, {x + 1.5, y + 1.5}, {x + 0.5, y + 1.5}};
        Point2 crossings[4];
        int n = 0;
        for (int e = 0; e < 4; ++e) {
          const double a = v[e];
          const double b = v[(e + 1) % 4];
          if ((a >= level) == (b >= level)) continue;
          // A -inf corner puts the crossing at the finite corner's side.
          double f = 0.5;
          if (std::isfinite(a) && std::isfinite(b))
            f = (level - a) / (b - a);
          else
            f = std::isfinite(a) ? 0.05 : 0.95;
          crossings[n++] = {p[e].x + (p[(e + 1) % 4].x - p[e].x) * f, p[e].y + (p[(e + 1) % 4].y - p[e].y) * f};
        }
        if (n == 2) segments.push_back({crossings[0], crossings[1]});
        if (n == 4) {
          segments.push_back({crossings[0], crossings[1]});
          segments.push_back({crossings[2], crossings[3]});
        }
      }
    }
  }
  return segments;
}

std::string render_svg(const SvgScene& scene) {
  const double longest = std::max(scene.width_cells, scene.height_cells);
  const double scale = std::max(1.0, std::min(16.0, 900.0 / longest));  // px per cell
  std::string svg;
  svg += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"" +
         number(scene.width_cells * scale) + "\" height=\"" + number(scene.height_cells * scale + 24.0) +
         "\" viewBox=\"0 0 " + number(scene.width_cells) + " " + number(scene.height_cells + 24.0 / scale) + "\">\n";
  if (!scene.title.empty()) svg += "<title>" + escape(scene.title) + "</title>\n";
  svg += "<rect x=\"0\" y=\"0\" width=\"" + number(scene.width_cells) + "\" height=\"" + number(scene.height_cells) +
         "\" fill=\"#ffffff\"/>\n";
  if (!scene.raster_rgb.empty()) {
    const std::string png = base64_encode(encode_png_rgb(scene.width_cells, scene.height_cells, scene.raster_rgb));
    svg += "<image x=\"0\" y=\"0\" width=\"" + number(scene.width_cells) + "\" height=\"" + number(scene.height_cells) +
           "\" preserveAspectRatio=\"none\" style=\"image-rendering:pixelated\" xlink:href=\"data:image/png;base64," +
           png + "\"/>\n";
  }
  if (!scene.contours.empty()) {
    svg += "<path fill=\"none\" stroke=\"#ffffff\" stroke-opacity=\"0.55\" stroke-width=\"" + number(0.9 / scale) +
           "\" d=\"";
    for (const auto& s : scene.contours) {
      svg += "M" + number(s.a.x) + " " + number(s.a.y) + "L" + number(s.b.x) + " " + number(s.b.y);
    }
    svg += "\"/>\n";
  }
  for (const auto& line : scene.polylines) {
    if (line.points.empty()) continue;
    svg += "<polyline fill=\"none\" stroke=\"" + line.colour + "\" stroke-width=\"" +
           number(std::max(line.width_cells, 1.5 / scale)) +
           "\" stroke-linejoin=\"round\" stroke-linecap=\"round\" points=\"";
    for (const auto& p : line.points) svg += number(p.x) + "," + number(p.y) + " ";
    svg += "\">";
    if (!line.label.empty()) svg += "<title>" + escape(line.label) + "</title>";
    svg += "</polyline>\n";
  }
  const double radius = std::max(0.8, 5.0 / scale);
  for (const auto& m : scene.markers) {
    svg += "<circle cx=\"" + number(m.at.x) + "\" cy=\"" + number(m.at.y) + "\" r=\"" + number(radius) + "\" fill=\"" +
           m.colour + "\" stroke=\"#000000\" stroke-width=\"" + number(radius * 0.2) + "\"/>\n";
    svg += "<text x=\"" + number(m.at.x + radius * 1.2) + "\" y=\"" + number(m.at.y - radius * 1.2) +
           "\" font-size=\"" + number(radius * 2.4) +
           "\" font-family=\"sans-serif\" font-weight=\"bold\" fill=\"#000000\" stroke=\"#ffffff\" stroke-width=\"" +
           number(radius * 0.25) + "\" paint-order=\"stroke\">" + escape(m.label) + "</text>\n";
  }
  // Legend line under the map.
  double x = 0.5;
  const double y = scene.height_cells + 16.0 / scale;
  const double font = 12.0 / scale;
  for (const auto& line : scene.polylines) {
    if (line.label.empty()) continue;
    svg += "<rect x=\"" + number(x) + "\" y=\"" + number(y - font * 0.8) + "\" width=\"" + number(font * 1.5) +
           "\" height=\"" + number(font * 0.8) + "\" fill=\"" + line.colour + "\"/>";
    svg += "<text x=\"" + number(x + font * 1.8) + "\" y=\"" + number(y) + "\" font-size=\"" + number(font) +
           "\" font-family=\"sans-serif\">" + escape(line.label) + "</text>\n";
    x += font * (2.5 + 0.6 * static_cast<double>(line.label.size()));
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace safepath::posix

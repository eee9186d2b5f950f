// A drawing in map cell units, rendered as one SVG file: an optional raster
// (one pixel per cell, embedded as PNG), contour segments, polylines through
// cell centres and labelled markers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace safepath::posix {

struct Point2 {
  double x;
  double y;
};

struct SvgScene {
  struct Segment {
    Point2 a;
    Point2 b;
  };
  struct Polyline {
    std::vector<Point2> points;  // cell units; a cell centre is (x + 0.5, y + 0.5)
    std::string colour;
    double width_cells = 0.4;
    std::string label;
  };
  struct Marker {
    Point2 at;
    std::string colour;
    std::string label;
  };

  int width_cells = 0;
  int height_cells = 0;
  std::string title;
  std::vector<std::uint8_t> raster_rgb;  // width*height*3, or empty
  std::vector<Segment> contours;
  std::vector<Polyline> polylines;
  std::vector<Marker> markers;
};

std::string render_svg(const SvgScene& scene);

// Perceptually ordered ramp from dark blue (t = 0) to yellow (t = 1).
void colour_ramp(double t, std::uint8_t rgb[3]);

// Marching squares over values at cell centres (-inf allowed, below every level).
std::vector<SvgScene::Segment> contour_segments(int width, int height, const std::vector<double>& values,
                                                const std::vector<double>& levels);

}  // namespace safepath::posix

// Uncompressed (stored-deflate) PNG encoder: enough to embed a one-pixel-
// per-cell raster in an SVG without any third-party library.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace safepath::posix {

// rgb: width * height * 3 bytes, row-major from the top-left.
std::vector<std::uint8_t> encode_png_rgb(int width, int height, const std::vector<std::uint8_t>& rgb);
std::string base64_encode(const std::vector<std::uint8_t>& bytes);

}  // namespace safepath::posix

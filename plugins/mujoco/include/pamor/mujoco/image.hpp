// An 8-bit RGB image, its PNG file form (libpng) and tiling into a contact sheet.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pamor/util/error.hpp"

namespace pamor::mujoco {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< row-major from the top row, 3 bytes per pixel
  Image() = default;
  Image(int w, int h, std::uint8_t fill = 0)
      : width(w), height(h), rgb(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3, fill) {}
  std::uint8_t* pixel(int x, int y) { return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x); }
  const std::uint8_t* pixel(int x, int y) const { return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x); }
};

/// Writes `<path>.partial` and renames it into place; throws pamor::Error (nothing left behind).
void write_png(const std::string& path, const Image& image);
/// Reads any PNG as 8-bit RGB; throws pamor::Error naming the file.
Image read_png(const std::string& path);

/// Tiles of equal size in rows of `cols`, left to right, top to bottom; empty cells stay `fill`.
Image tile_images(const std::vector<Image>& tiles, int cols, std::uint8_t fill = 255);

}  // namespace pamor::mujoco

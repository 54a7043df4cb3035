#include "pamor/mujoco/image.hpp"

#include <png.h>

#include <cstring>

#include "pamor/io/numeric_csv.hpp"  // AtomicFileWriter
#include "pamor/util/error.hpp"

namespace pamor::mujoco {

// libpng's simplified API (1.6): no setjmp/longjmp in our code, errors come back in png_image.
void write_png(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3)
    throw Error(path + ": cannot write an empty or inconsistent image");
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, image.rgb.data(), 0, nullptr))
    throw Error(path + ": PNG encoding failed: " + png.message);
  std::vector<unsigned char> bytes(size);
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.rgb.data(), 0, nullptr))
    throw Error(path + ": PNG encoding failed: " + png.message);
  AtomicFileWriter w(path);
  w.stream().write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(size));
  w.commit();
}

Image read_png(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) throw Error(path + ": not a readable PNG: " + png.message);
  png.format = PNG_FORMAT_RGB;
  Image img(static_cast<int>(png.width), static_cast<int>(png.height));
  if (!png_image_finish_read(&png, nullptr, img.rgb.data(), 0, nullptr)) {
    png_image_free(&png);
    throw Error(path + ": PNG decoding failed: " + png.message);
  }
  return img;
}

Image tile_images(const std::vector<Image>& tiles, int cols, std::uint8_t fill) {
  if (tiles.empty() || cols <= 0) throw Error("contact sheet: no tiles");
  const int w = tiles[0].width, h = tiles[0].height;
  const int n = static_cast<int>(tiles.size());
  const int rows = (n + cols - 1) / cols;
  Image sheet(w * std::min(cols, n), h * rows, fill);
  for (int i = 0; i < n; ++i) {
    if (tiles[static_cast<std::size_t>(i)].width != w || tiles[static_cast<std::size_t>(i)].height != h)
      throw Error("contact sheet: tiles differ in size");
    const int x0 = (i % cols) * w, y0 = (i / cols) * h;
    for (int y = 0; y < h; ++y)
      std::memcpy(sheet.pixel(x0, y0 + y), tiles[static_cast<std::size_t>(i)].pixel(0, y), static_cast<std::size_t>(w) * 3);
  }
  return sheet;
}

}  // namespace pamor::mujoco

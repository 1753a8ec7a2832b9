#pragma once
// Inside the ROS map reader: a PNG image as 8-bit RGBA pixels (libpng's
// simplified API: gray, gray+alpha, palette, RGB and RGBA, 8 or 16 bits; the
// colours as stored, not premultiplied by alpha).
#include <cstdint>
#include <string>
#include <vector>

namespace taut::io_detail {

struct PngRaster {
  int width = 0, height = 0;
  bool has_alpha = false;            // an alpha channel or a transparent colour
  std::vector<std::uint8_t> rgba;    // row 0 (the top) first, 4 bytes a pixel
};

// `data` is the file's contents; errors throw Error(InputError) naming `source`.
PngRaster read_png(const std::string& data, const std::string& source);

}  // namespace taut::io_detail

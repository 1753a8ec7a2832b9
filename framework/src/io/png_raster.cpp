#include "png_raster.hpp"

#include <png.h>

#include <cstring>

#include "taut/io/memory_limit.hpp"
#include "text_file.hpp"

namespace taut::io_detail {

PngRaster read_png(const std::string& data, const std::string& source) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  auto fail = [&](const std::string& what) {
    const std::string why = image.message[0] ? std::string(image.message) : what;
    png_image_free(&image);
    return input_error(source, 1, "not a readable PNG image: " + why);
  };
  if (!png_image_begin_read_from_memory(&image, data.data(), data.size())) throw fail("unreadable header");
  PngRaster r;
  r.width = int(image.width), r.height = int(image.height);
  r.has_alpha = (image.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  const std::uint64_t cells = std::uint64_t(image.width) * image.height;
  const std::string size = std::to_string(image.width) + "x" + std::to_string(image.height);
  if (image.width > (1u << 20) || image.height > (1u << 20) || cells > INT32_MAX) {
    png_image_free(&image);
    throw input_error(source, 1, "a " + size + " image is too large");
  }
  check_memory(source, cells * 5, "a " + size + " image");
  image.format = PNG_FORMAT_RGBA;
  r.rgba.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, r.rgba.data(), 0, nullptr)) throw fail("corrupt image data");
  png_image_free(&image);
  return r;
}

}  // namespace taut::io_detail

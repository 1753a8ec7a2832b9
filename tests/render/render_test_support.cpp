#include "render/render_test_support.hpp"

#include <cairo.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstring>

namespace taut::test_support {

CliResult run(const std::string& command) {
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  CliResult r;
  if (!p) return r;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) r.output.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

CliResult taut_cli(const std::string& args) { return run(std::string(TAUT_CLI) + " " + args); }

Image read_png(const std::string& path) {
  Image img;
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    cairo_surface_flush(s);
    img.width = cairo_image_surface_get_width(s);
    img.height = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    img.pixels.resize(static_cast<std::size_t>(img.width) * img.height);
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        std::uint32_t v;  // native-endian 0xAARRGGBB
        std::memcpy(&v, data + static_cast<std::size_t>(y) * stride + 4 * x, 4);
        img.pixels[static_cast<std::size_t>(y) * img.width + x] = {static_cast<std::uint8_t>(v >> 16),
                                                                    static_cast<std::uint8_t>(v >> 8),
                                                                    static_cast<std::uint8_t>(v)};
      }
  }
  cairo_surface_destroy(s);
  return img;
}

}  // namespace taut::test_support

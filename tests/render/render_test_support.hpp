#pragma once
// Helpers for the render tests: running the CLI, decoding PNG files, and
// where a plan point lands in a picture.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "render/canvas.hpp"

namespace taut::test_support {

struct CliResult {
  int code = -1;
  std::string output;  // stdout and stderr
};
// Runs `command` through the shell.
CliResult run(const std::string& command);
// Runs the taut CLI with `args`.
CliResult taut_cli(const std::string& args);

struct Image {
  int width = 0, height = 0;
  std::vector<render::Rgb> pixels;  // row-major
  render::Rgb at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};
// Decodes a PNG with Cairo; an empty image when it cannot.
Image read_png(const std::string& path);

// Pixels within `radius` of (x, y) (a square) that satisfy `pred`.
template <typename Pred>
int count_near(const Image& img, int x, int y, int radius, Pred pred) {
  int n = 0;
  for (int v = y - radius; v <= y + radius; ++v)
    for (int u = x - radius; u <= x + radius; ++u)
      if (u >= 0 && v >= 0 && u < img.width && v < img.height && pred(img.at(u, v))) ++n;
  return n;
}

inline bool is_red(render::Rgb c) { return c.r > 190 && c.g < 70 && c.b < 70; }
inline bool near(render::Rgb a, render::Rgb b, int tol = 12) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}
// A saturated colour: an agent, not the white floor, the grey walls or the page.
inline bool is_agent_colour(render::Rgb c) {
  const int hi = std::max({c.r, c.g, c.b}), lo = std::min({c.r, c.g, c.b});
  return hi - lo > 90 && !is_red(c);
}

}  // namespace taut::test_support

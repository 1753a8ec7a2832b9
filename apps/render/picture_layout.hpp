#pragma once
// Where things go on a static picture (SVG, PNG): a title line above the map
// (the map's name, how many agents, the time span, the conflicts), the map at
// `scale` pixels per cell, and below it a legend saying what each mark means.
// Both canvases draw from the same layout, in plan coordinates: pixel
// (px, py) of the page is plan point ((px - map_x) / scale - 0.5,
// (py - map_y) / scale - 0.5).
#include <cstdint>
#include <string>
#include <vector>

#include "render/render_input.hpp"

namespace taut::render {

// A PNG holds at most this many pixels (8192 x 8192, 256 MB while drawn);
// `taut render` refuses a --scale past it (usage error).
inline constexpr std::int64_t kMaxPngPixels = std::int64_t(64) << 20;

// What a legend entry shows.
enum class Swatch { Start, Goal, Trajectory, Raw, Conflict, Wall, Note };

struct LegendEntry {
  Swatch swatch;
  std::string label;
  double x = 0, y = 0;  // the entry's top-left corner, in page pixels
};

struct PictureLayout {
  int scale = 1;                  // pixels per cell
  int cells_w = 0, cells_h = 0;   // the map, in cells
  int width = 0, height = 0;      // the page, in pixels
  int map_x = 0, map_y = 0;       // the map's top-left corner, in page pixels
  std::string title;
  double title_x = 0, title_y = 0;  // the title's baseline start, page pixels
  static constexpr double kTitleSize = 14;   // font size, pixels
  static constexpr double kLegendSize = 12;  // font size, pixels
  static constexpr double kSwatch = 14;      // a legend mark's box, pixels
  std::vector<LegendEntry> legend;

  std::int64_t pixels() const { return std::int64_t(width) * height; }
  // Page pixels to plan coordinates.
  double plan_x(double px) const { return (px - map_x) / scale - 0.5; }
  double plan_y(double py) const { return (py - map_y) / scale - 0.5; }
};

// The title: "<map name>: N agents, t = a to b, K conflicts".
std::string picture_title(const RenderInput& input);

PictureLayout lay_out(const RenderInput& input, int scale);

}  // namespace taut::render

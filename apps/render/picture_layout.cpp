// Laying out a static picture (see picture_layout.hpp).
#include "render/picture_layout.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace taut::render {

namespace {

constexpr double kMargin = 8;       // pixels around everything
constexpr double kLegendRow = 20;   // pixels per legend line
constexpr double kEntryGap = 16;    // pixels between legend entries

// The width of a text line, in pixels: an upper estimate for a sans-serif
// font (the SVG cannot measure, and both pictures share one layout).
double text_width(const std::string& text, double size) {
  std::size_t glyphs = 0;
  for (unsigned char c : text) glyphs += (c & 0xC0) != 0x80;  // UTF-8 lead bytes
  return 0.58 * size * static_cast<double>(glyphs);
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

}  // namespace

std::string picture_title(const RenderInput& in) {
  const TimeSpan span = time_span(in.plan);
  std::string name = in.plan.map.empty() ? in.grid.name : in.plan.map;
  name = std::filesystem::path(name).filename().string();
  std::string title = name.empty() ? "plan" : name;
  const std::size_t n = in.plan.agents.size(), k = in.conflicts.size();
  title += ": " + std::to_string(n) + (n == 1 ? " agent" : " agents");
  title += ", t = " + number(span.start) + " to " + number(span.end);
  title += k == 0 ? ", no conflict" : ", " + std::to_string(k) + (k == 1 ? " conflict" : " conflicts");
  return title;
}

PictureLayout lay_out(const RenderInput& in, int scale) {
  PictureLayout l;
  l.scale = scale;
  l.cells_w = in.grid.width();
  l.cells_h = in.grid.height();
  l.title = picture_title(in);
  std::vector<LegendEntry> entries{{Swatch::Start, "agent at its start"},
                                   {Swatch::Goal, "goal"},
                                   {Swatch::Trajectory, "trajectory"}};
  if (!in.raw.empty()) entries.push_back({Swatch::Raw, "raw grid path"});
  entries.push_back({Swatch::Conflict, "conflict (first contact)"});
  entries.push_back({Swatch::Wall, "blocked cell"});
  entries.push_back({Swatch::Note, "one colour per agent"});
  const auto entry_width = [](const LegendEntry& e) {
    const double mark = e.swatch == Swatch::Note ? 0 : PictureLayout::kSwatch + 5;
    return mark + text_width(e.label, PictureLayout::kLegendSize);
  };

  const double map_w = 1.0 * l.cells_w * scale, map_h = 1.0 * l.cells_h * scale;
  double content = std::max(map_w, text_width(l.title, PictureLayout::kTitleSize));
  for (const LegendEntry& e : entries) content = std::max(content, entry_width(e));
  // A small map gets a page wide enough for a legend of two or three entries a line.
  content = std::max(content, 320.0);
  l.width = static_cast<int>(std::ceil(content + 2 * kMargin));
  l.title_x = kMargin;
  l.title_y = kMargin + PictureLayout::kTitleSize;
  l.map_y = static_cast<int>(std::ceil(l.title_y + kMargin));
  l.map_x = static_cast<int>(std::floor((l.width - map_w) / 2));

  // Legend entries left to right, wrapping within the content width.
  double x = kMargin, y = l.map_y + map_h + kMargin;
  for (LegendEntry e : entries) {
    const double w = entry_width(e);
    if (x > kMargin && x + w > l.width - kMargin) x = kMargin, y += kLegendRow;
    e.x = x;
    e.y = y;
    l.legend.push_back(e);
    x += w + kEntryGap;
  }
  l.height = static_cast<int>(std::ceil(y + kLegendRow + kMargin));
  return l;
}

}  // namespace taut::render

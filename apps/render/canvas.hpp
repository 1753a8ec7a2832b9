#pragma once
// A drawing surface in plan coordinates (cell centres at integers, y down),
// over a whole page (see picture_layout.hpp): the title and the legend lie
// outside the map, at plan coordinates below 0 or past the map's size. The
// static pictures (SVG, PNG) draw a plan through this interface once, so
// both show the same thing.
#include <cstdint>
#include <string>
#include <vector>

#include "taut/core/geometry.hpp"
#include "taut/core/grid.hpp"

namespace taut::render {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  std::string hex() const;  // "#rrggbb"
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

// Colours every picture uses: agent i's hue, and the fixed ones.
Rgb agent_color(std::size_t index);
inline constexpr Rgb kFreeColor{0xff, 0xff, 0xff};
inline constexpr Rgb kBlockedColor{0x3c, 0x3f, 0x46};
inline constexpr Rgb kConflictColor{0xe6, 0x00, 0x00};
inline constexpr Rgb kPageColor{0xee, 0xee, 0xf1};  // around the map: title and legend
inline constexpr Rgb kTextColor{0x20, 0x22, 0x28};

// What a shape shows; the SVG writes it as the element's class.
enum class Layer { Raw, Trajectory, Goal, Start, Conflict, Title, Legend };
const char* layer_name(Layer layer);

class Canvas {
 public:
  virtual ~Canvas() = default;
  // The map: background and blocked cells.
  virtual void map(const Grid& grid) = 0;
  virtual void polyline(const std::vector<Vec2>& points, Rgb color, double width, bool dashed, Layer layer,
                        int agent_id) = 0;
  virtual void disk(Vec2 centre, double radius, Rgb fill, Layer layer, int agent_id) = 0;
  virtual void ring(Vec2 centre, double radius, Rgb stroke, double width, Layer layer, int agent_id) = 0;
  virtual void square(Vec2 centre, double half, Rgb stroke, double width, Layer layer, int agent_id) = 0;
  // A filled square (a legend's wall mark).
  virtual void block(Vec2 centre, double half, Rgb fill, Layer layer) = 0;
  // One line of UTF-8 text starting at `at` on its baseline, `size` cells high.
  virtual void text(Vec2 at, const std::string& line, double size, bool bold, Rgb color, Layer layer) = 0;
};

}  // namespace taut::render

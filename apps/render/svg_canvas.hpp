#pragma once
// An SVG picture of a plan. The view box is the page `layout` describes in
// plan coordinates (the map spans x from -0.5 to W - 0.5, y from -0.5 to
// H - 0.5, y down; the title above it, the legend below), so an element's
// coordinates are plan coordinates; every shape has class="<layer>" and,
// for an agent's shape, data-agent="<id>". The map's area is the rect of
// class "free".
#include <string>

#include "render/canvas.hpp"
#include "render/picture_layout.hpp"

namespace taut::render {

class SvgCanvas : public Canvas {
 public:
  explicit SvgCanvas(const PictureLayout& layout) : layout_(layout) {}
  void map(const Grid& grid) override;
  void polyline(const std::vector<Vec2>& points, Rgb color, double width, bool dashed, Layer layer,
                int agent_id) override;
  void disk(Vec2 centre, double radius, Rgb fill, Layer layer, int agent_id) override;
  void ring(Vec2 centre, double radius, Rgb stroke, double width, Layer layer, int agent_id) override;
  void square(Vec2 centre, double half, Rgb stroke, double width, Layer layer, int agent_id) override;
  void block(Vec2 centre, double half, Rgb fill, Layer layer) override;
  void text(Vec2 at, const std::string& line, double size, bool bold, Rgb color, Layer layer) override;
  // The whole document.
  std::string str() const;

 private:
  void open(const char* element, Layer layer, int agent_id);
  PictureLayout layout_;
  int width_ = 0, height_ = 0;
  std::string body_;
};

}  // namespace taut::render

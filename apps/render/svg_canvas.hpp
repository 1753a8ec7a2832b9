#pragma once
// An SVG picture of a plan. The view box is the map in plan coordinates
// (x from -0.5 to W - 0.5, y from -0.5 to H - 0.5, y down), so an element's
// coordinates are plan coordinates; every shape has class="<layer>" and,
// for an agent's shape, data-agent="<id>".
#include <string>

#include "render/canvas.hpp"

namespace taut::render {

class SvgCanvas : public Canvas {
 public:
  // pixels_per_cell sets the picture's width and height attributes.
  explicit SvgCanvas(double pixels_per_cell) : scale_(pixels_per_cell) {}
  void map(const Grid& grid) override;
  void polyline(const std::vector<Vec2>& points, Rgb color, double width, bool dashed, Layer layer,
                int agent_id) override;
  void disk(Vec2 centre, double radius, Rgb fill, Layer layer, int agent_id) override;
  void ring(Vec2 centre, double radius, Rgb stroke, double width, Layer layer, int agent_id) override;
  void square(Vec2 centre, double half, Rgb stroke, double width, Layer layer, int agent_id) override;
  // The whole document.
  std::string str() const;

 private:
  void open(const char* element, Layer layer, int agent_id);
  double scale_;
  int width_ = 0, height_ = 0;
  std::string body_;
};

}  // namespace taut::render

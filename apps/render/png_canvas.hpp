#pragma once
// A raster picture of a plan drawn with Cairo and written as PNG, on the page
// `layout` describes. Cell (x, y) covers pixels [mx + x*s, mx + (x+1)*s) x
// [my + y*s, my + (y+1)*s) for s pixels per cell and the map's corner (mx, my)
// = (layout.map_x, layout.map_y), so plan point (px, py) is pixel
// (mx + (px + 0.5) * s, my + (py + 0.5) * s).
#include <memory>
#include <string>

#include "render/canvas.hpp"
#include "render/picture_layout.hpp"

namespace taut::render {

class PngCanvas : public Canvas {
 public:
  // Throws Error(UsageError) past kMaxPngPixels or 32767 pixels a side.
  explicit PngCanvas(const PictureLayout& layout);
  ~PngCanvas() override;
  void map(const Grid& grid) override;
  void polyline(const std::vector<Vec2>& points, Rgb color, double width, bool dashed, Layer layer,
                int agent_id) override;
  void disk(Vec2 centre, double radius, Rgb fill, Layer layer, int agent_id) override;
  void ring(Vec2 centre, double radius, Rgb stroke, double width, Layer layer, int agent_id) override;
  void square(Vec2 centre, double half, Rgb stroke, double width, Layer layer, int agent_id) override;
  void block(Vec2 centre, double half, Rgb fill, Layer layer) override;
  void text(Vec2 at, const std::string& line, double size, bool bold, Rgb color, Layer layer) override;
  // Encodes the picture as PNG bytes (throws Error(InternalError) on failure).
  std::string png() const;

 private:
  void stroke(Rgb color, double width);
  struct Surface;
  std::unique_ptr<Surface> s_;
  int scale_;
};

}  // namespace taut::render

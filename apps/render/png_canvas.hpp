#pragma once
// A raster picture of a plan drawn with Cairo and written as PNG. Cell (x, y)
// covers pixels [x*s, (x+1)*s) x [y*s, (y+1)*s) for s pixels per cell, so
// plan point (px, py) is pixel ((px + 0.5) * s, (py + 0.5) * s).
#include <memory>
#include <string>

#include "render/canvas.hpp"

namespace taut::render {

class PngCanvas : public Canvas {
 public:
  PngCanvas(int width_cells, int height_cells, int pixels_per_cell);
  ~PngCanvas() override;
  void map(const Grid& grid) override;
  void polyline(const std::vector<Vec2>& points, Rgb color, double width, bool dashed, Layer layer,
                int agent_id) override;
  void disk(Vec2 centre, double radius, Rgb fill, Layer layer, int agent_id) override;
  void ring(Vec2 centre, double radius, Rgb stroke, double width, Layer layer, int agent_id) override;
  void square(Vec2 centre, double half, Rgb stroke, double width, Layer layer, int agent_id) override;
  // Encodes the picture as PNG bytes (throws Error(InternalError) on failure).
  std::string png() const;

 private:
  void stroke(Rgb color, double width);
  struct Surface;
  std::unique_ptr<Surface> s_;
  int scale_;
};

}  // namespace taut::render

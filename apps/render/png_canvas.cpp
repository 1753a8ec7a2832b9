// The Cairo canvas (see png_canvas.hpp).
#include "render/png_canvas.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>

#include "taut/core/status.hpp"

namespace taut::render {

struct PngCanvas::Surface {
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
};

namespace {

void set_color(cairo_t* cr, Rgb c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, alpha);
}

}  // namespace

PngCanvas::PngCanvas(const PictureLayout& layout)
    : s_(std::make_unique<Surface>()), scale_(layout.scale) {
  const long long w = layout.width, h = layout.height;
  if (w <= 0 || h <= 0 || w > 32767 || h > 32767 || layout.pixels() > kMaxPngPixels)
    throw Error(Code::UsageError, "render: a " + std::to_string(w) + "x" + std::to_string(h) +
                                      " pixel PNG is too large (at most " + std::to_string(kMaxPngPixels) +
                                      " pixels, 32767 a side); lower --scale");
  s_->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(w), static_cast<int>(h));
  if (cairo_surface_status(s_->surface) != CAIRO_STATUS_SUCCESS)
    throw Error(Code::OutOfMemory, "render: cannot allocate a " + std::to_string(w) + "x" + std::to_string(h) +
                                       " pixel picture");
  s_->cr = cairo_create(s_->surface);
  cairo_translate(s_->cr, layout.map_x, layout.map_y);
  cairo_scale(s_->cr, scale_, scale_);
  cairo_translate(s_->cr, 0.5, 0.5);
  cairo_set_line_join(s_->cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(s_->cr, CAIRO_LINE_CAP_ROUND);
}

PngCanvas::~PngCanvas() {
  if (s_->cr) cairo_destroy(s_->cr);
  if (s_->surface) cairo_surface_destroy(s_->surface);
}

void PngCanvas::map(const Grid& grid) {
  cairo_t* cr = s_->cr;
  set_color(cr, kPageColor);
  cairo_paint(cr);
  // Cells are whole pixels: no antialiasing, so neighbouring cells leave no seams.
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
  set_color(cr, kFreeColor);
  cairo_rectangle(cr, -0.5, -0.5, grid.width(), grid.height());
  cairo_fill(cr);
  set_color(cr, kBlockedColor);
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width();) {
      if (!grid.blocked(x, y)) {
        ++x;
        continue;
      }
      int end = x;
      while (end < grid.width() && grid.blocked(end, y)) ++end;
      cairo_rectangle(cr, x - 0.5, y - 0.5, end - x, 1.0);
      x = end;
    }
  cairo_fill(cr);
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
}

void PngCanvas::stroke(Rgb color, double width) {
  set_color(s_->cr, color);
  cairo_set_line_width(s_->cr, std::max(width, 1.0 / scale_));  // at least one pixel
  cairo_stroke(s_->cr);
}

void PngCanvas::polyline(const std::vector<Vec2>& points, Rgb color, double width, bool dashed, Layer,
                         int) {
  if (points.empty()) return;
  cairo_t* cr = s_->cr;
  cairo_move_to(cr, points[0].x(), points[0].y());
  for (std::size_t k = 1; k < points.size(); ++k) cairo_line_to(cr, points[k].x(), points[k].y());
  if (points.size() == 1) cairo_line_to(cr, points[0].x(), points[0].y());
  if (dashed) {
    const double dash[] = {0.25, 0.15};
    cairo_set_dash(cr, dash, 2, 0.0);
  }
  stroke(color, width);
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

void PngCanvas::disk(Vec2 centre, double radius, Rgb fill, Layer, int) {
  cairo_new_sub_path(s_->cr);
  cairo_arc(s_->cr, centre.x(), centre.y(), radius, 0.0, 2 * M_PI);
  set_color(s_->cr, fill);
  cairo_fill(s_->cr);
}

void PngCanvas::ring(Vec2 centre, double radius, Rgb stroke_color, double width, Layer, int) {
  cairo_new_sub_path(s_->cr);
  cairo_arc(s_->cr, centre.x(), centre.y(), radius, 0.0, 2 * M_PI);
  stroke(stroke_color, width);
}

void PngCanvas::square(Vec2 centre, double half, Rgb stroke_color, double width, Layer, int) {
  cairo_rectangle(s_->cr, centre.x() - half, centre.y() - half, 2 * half, 2 * half);
  stroke(stroke_color, width);
}

void PngCanvas::block(Vec2 centre, double half, Rgb fill, Layer) {
  cairo_rectangle(s_->cr, centre.x() - half, centre.y() - half, 2 * half, 2 * half);
  set_color(s_->cr, fill);
  cairo_fill(s_->cr);
}

void PngCanvas::text(Vec2 at, const std::string& line, double size, bool bold, Rgb color, Layer) {
  cairo_t* cr = s_->cr;
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  set_color(cr, color);
  cairo_move_to(cr, at.x(), at.y());
  cairo_show_text(cr, line.c_str());
  cairo_new_path(cr);
}

namespace {

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

std::string PngCanvas::png() const {
  cairo_surface_flush(s_->surface);
  std::string out;
  if (cairo_surface_write_to_png_stream(s_->surface, append_bytes, &out) != CAIRO_STATUS_SUCCESS)
    throw Error(Code::InternalError, "render: PNG encoding failed");
  return out;
}

}  // namespace taut::render

// The SVG canvas (see svg_canvas.hpp).
#include "render/svg_canvas.hpp"

#include <charconv>
#include <cmath>

namespace taut::render {

namespace {

// Shortest round-trip form, rounded to 1/1000 cell (plenty for a picture).
void num(std::string& out, double v) {
  v = std::round(v * 1000.0) / 1000.0;
  if (v == 0.0) v = 0.0;  // no "-0"
  char buf[32];
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

void attr(std::string& out, const char* name, double v) {
  out += ' ';
  out += name;
  out += "=\"";
  num(out, v);
  out += '"';
}

void attr(std::string& out, const char* name, const std::string& v) {
  out += ' ';
  out += name;
  out += "=\"";
  out += v;
  out += '"';
}

// Text content: the five XML specials escaped.
std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  return out;
}

}  // namespace

void SvgCanvas::open(const char* element, Layer layer, int agent_id) {
  body_ += '<';
  body_ += element;
  attr(body_, "class", layer_name(layer));
  if (agent_id >= 0) attr(body_, "data-agent", std::to_string(agent_id));
}

void SvgCanvas::map(const Grid& grid) {
  width_ = grid.width();
  height_ = grid.height();
  body_ += "<rect class=\"free\" x=\"-0.5\" y=\"-0.5\"";
  attr(body_, "width", width_);
  attr(body_, "height", height_);
  attr(body_, "fill", kFreeColor.hex());
  body_ += "/>\n<path class=\"blocked\"";
  attr(body_, "fill", kBlockedColor.hex());
  body_ += " d=\"";
  // One rectangle per run of blocked cells in a row.
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_;) {
      if (!grid.blocked(x, y)) {
        ++x;
        continue;
      }
      int end = x;
      while (end < width_ && grid.blocked(end, y)) ++end;
      body_ += 'M';
      num(body_, x - 0.5);
      body_ += ' ';
      num(body_, y - 0.5);
      body_ += 'h';
      num(body_, end - x);
      body_ += "v1h";
      num(body_, x - end);
      body_ += 'z';
      x = end;
    }
  body_ += "\"/>\n";
}

void SvgCanvas::polyline(const std::vector<Vec2>& points, Rgb color, double width, bool dashed, Layer layer,
                         int agent_id) {
  if (points.empty()) return;
  open("polyline", layer, agent_id);
  body_ += " fill=\"none\"";
  attr(body_, "stroke", color.hex());
  attr(body_, "stroke-width", width);
  body_ += " stroke-linejoin=\"round\" stroke-linecap=\"round\"";
  if (dashed) body_ += " stroke-dasharray=\"0.25 0.15\" stroke-opacity=\"0.7\"";
  body_ += " points=\"";
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (k) body_ += ' ';
    num(body_, points[k].x());
    body_ += ',';
    num(body_, points[k].y());
  }
  body_ += "\"/>\n";
}

void SvgCanvas::disk(Vec2 centre, double radius, Rgb fill, Layer layer, int agent_id) {
  open("circle", layer, agent_id);
  attr(body_, "cx", centre.x());
  attr(body_, "cy", centre.y());
  attr(body_, "r", radius);
  attr(body_, "fill", fill.hex());
  body_ += "/>\n";
}

void SvgCanvas::ring(Vec2 centre, double radius, Rgb stroke, double width, Layer layer, int agent_id) {
  open("circle", layer, agent_id);
  attr(body_, "cx", centre.x());
  attr(body_, "cy", centre.y());
  attr(body_, "r", radius);
  body_ += " fill=\"none\"";
  attr(body_, "stroke", stroke.hex());
  attr(body_, "stroke-width", width);
  body_ += "/>\n";
}

void SvgCanvas::square(Vec2 centre, double half, Rgb stroke, double width, Layer layer, int agent_id) {
  open("rect", layer, agent_id);
  attr(body_, "x", centre.x() - half);
  attr(body_, "y", centre.y() - half);
  attr(body_, "width", 2 * half);
  attr(body_, "height", 2 * half);
  body_ += " fill=\"none\"";
  attr(body_, "stroke", stroke.hex());
  attr(body_, "stroke-width", width);
  body_ += "/>\n";
}

void SvgCanvas::block(Vec2 centre, double half, Rgb fill, Layer layer) {
  open("rect", layer, -1);
  attr(body_, "x", centre.x() - half);
  attr(body_, "y", centre.y() - half);
  attr(body_, "width", 2 * half);
  attr(body_, "height", 2 * half);
  attr(body_, "fill", fill.hex());
  body_ += "/>\n";
}

void SvgCanvas::text(Vec2 at, const std::string& line, double size, bool bold, Rgb color, Layer layer) {
  open("text", layer, -1);
  attr(body_, "x", at.x());
  attr(body_, "y", at.y());
  attr(body_, "font-size", size);
  body_ += " font-family=\"DejaVu Sans, Verdana, sans-serif\"";
  if (bold) body_ += " font-weight=\"bold\"";
  attr(body_, "fill", color.hex());
  body_ += '>';
  body_ += escaped(line);
  body_ += "</text>\n";
}

std::string SvgCanvas::str() const {
  const PictureLayout& l = layout_;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"";
  attr(out, "width", l.width);
  attr(out, "height", l.height);
  std::string box;
  for (double v : {l.plan_x(0), l.plan_y(0), 1.0 * l.width / l.scale, 1.0 * l.height / l.scale}) {
    if (!box.empty()) box += ' ';
    num(box, v);
  }
  attr(out, "viewBox", box);
  out += ">\n<rect class=\"page\"";
  attr(out, "x", l.plan_x(0));
  attr(out, "y", l.plan_y(0));
  attr(out, "width", 1.0 * l.width / l.scale);
  attr(out, "height", 1.0 * l.height / l.scale);
  attr(out, "fill", kPageColor.hex());
  out += "/>\n";
  out += body_;
  out += "</svg>\n";
  return out;
}

}  // namespace taut::render

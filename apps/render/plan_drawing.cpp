// Drawing a plan (see plan_drawing.hpp).
#include "render/plan_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace taut::render {

namespace {

Vec2 centre(Cell c) { return Vec2(static_cast<double>(c.x), static_cast<double>(c.y)); }

}  // namespace

std::string Rgb::hex() const {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", r, g, b);
  return buf;
}

Rgb agent_color(std::size_t index) {
  // Hues spread by the golden angle over 30..330 degrees (no red: that is for
  // conflicts), saturated and darkish so they read on white.
  const double h = (30.0 + std::fmod(static_cast<double>(index) * 137.50776, 300.0)) / 60.0;
  const double s = 0.85, v = 0.80;
  const double c = v * s, x = c * (1.0 - std::abs(std::fmod(h, 2.0) - 1.0)), m = v - c;
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h)) {
    case 0: r = c, g = x; break;
    case 1: r = x, g = c; break;
    case 2: g = c, b = x; break;
    case 3: g = x, b = c; break;
    case 4: r = x, b = c; break;
    default: r = c, b = x; break;
  }
  const auto byte = [m](double u) { return static_cast<std::uint8_t>(std::lround((u + m) * 255.0)); };
  return {byte(r), byte(g), byte(b)};
}

const char* layer_name(Layer layer) {
  switch (layer) {
    case Layer::Raw: return "raw";
    case Layer::Trajectory: return "trajectory";
    case Layer::Goal: return "goal";
    case Layer::Start: return "start";
    case Layer::Conflict: return "conflict";
    case Layer::Title: return "title";
    case Layer::Legend: return "legend";
  }
  return "";
}

void draw_plan(const RenderInput& in, Canvas& canvas, double min_marker) {
  const PlanFile& plan = in.plan;
  const std::size_t n = plan.agents.size();
  canvas.map(in.grid);
  for (std::size_t i = 0; i < in.raw.size(); ++i) {
    std::vector<Vec2> pts;
    for (const Cell& c : in.raw[i])
      if (pts.empty() || pts.back() != centre(c)) pts.push_back(centre(c));
    canvas.polyline(pts, agent_color(i), 0.06, true, Layer::Raw, plan.agents[i].id);
  }
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<Vec2> pts;
    for (const Waypoint& w : plan.trajectories[i].waypoints) pts.push_back(w.pos());
    canvas.polyline(pts, agent_color(i), 0.1, false, Layer::Trajectory, plan.agents[i].id);
  }
  for (std::size_t i = 0; i < n; ++i)
    canvas.square(centre(plan.goals[i]), std::max(plan.agents[i].radius, min_marker / 2), agent_color(i), 0.08, Layer::Goal,
                  plan.agents[i].id);
  for (std::size_t i = 0; i < n; ++i)
    canvas.disk(centre(plan.starts[i]), std::max(plan.agents[i].radius, min_marker / 2), agent_color(i), Layer::Start,
                plan.agents[i].id);
  for (const ConflictMark& c : in.conflicts) {
    const Vec2 pa = plan.trajectories[c.a].at(c.time);
    canvas.ring(pa, plan.agents[c.a].radius + 0.1, kConflictColor, 0.12, Layer::Conflict, plan.agents[c.a].id);
    if (c.b < 0) continue;
    const Vec2 pb = plan.trajectories[c.b].at(c.time);
    canvas.ring(pb, plan.agents[c.b].radius + 0.1, kConflictColor, 0.12, Layer::Conflict, plan.agents[c.b].id);
    canvas.polyline({pa, pb}, kConflictColor, 0.12, false, Layer::Conflict, plan.agents[c.a].id);
  }
}

void draw_caption(const PictureLayout& l, Canvas& canvas) {
  const double cell = 1.0 / l.scale;  // one page pixel, in cells
  const auto at = [&](double px, double py) { return Vec2(l.plan_x(px), l.plan_y(py)); };
  canvas.text(at(l.title_x, l.title_y), l.title, PictureLayout::kTitleSize * cell, true, kTextColor, Layer::Title);
  const Rgb example = agent_color(0);
  const double box = PictureLayout::kSwatch;
  for (const LegendEntry& e : l.legend) {
    const Vec2 mid = at(e.x + box / 2, e.y + box / 2);
    const double half = box / 2 * cell;
    switch (e.swatch) {
      case Swatch::Start: canvas.disk(mid, half * 0.8, example, Layer::Legend, -1); break;
      case Swatch::Goal: canvas.square(mid, half * 0.7, example, 2 * cell, Layer::Legend, -1); break;
      case Swatch::Trajectory:
        canvas.polyline({at(e.x, e.y + box / 2), at(e.x + box, e.y + box / 2)}, example, 3 * cell, false,
                        Layer::Legend, -1);
        break;
      case Swatch::Raw:
        canvas.polyline({at(e.x, e.y + box / 2), at(e.x + box, e.y + box / 2)}, example, 2 * cell, true,
                        Layer::Legend, -1);
        break;
      case Swatch::Conflict: canvas.ring(mid, half * 0.75, kConflictColor, 2.5 * cell, Layer::Legend, -1); break;
      case Swatch::Wall: canvas.block(mid, half * 0.8, kBlockedColor, Layer::Legend); break;
      case Swatch::Note: break;
    }
    const double text_x = e.swatch == Swatch::Note ? e.x : e.x + box + 5;
    canvas.text(at(text_x, e.y + box / 2 + PictureLayout::kLegendSize * 0.35), e.label,
                PictureLayout::kLegendSize * cell, false, kTextColor, Layer::Legend);
  }
}

void draw_picture(const RenderInput& in, const PictureLayout& layout, Canvas& canvas) {
  draw_plan(in, canvas, 5.0 / layout.scale);  // markers at least 5 px across
  draw_caption(layout, canvas);
}

}  // namespace taut::render

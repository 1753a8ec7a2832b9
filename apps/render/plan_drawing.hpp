#pragma once
// Draws a plan on a Canvas: the map, every agent's raw grid path (dashed)
// and trajectory (solid) in its colour, goals as squares, agents as disks at
// their starts, and conflicts in red: a ring around each agent where it was
// at first contact and a line joining the pair. Markers are at least
// `min_marker` cells across (so they show on large maps at few pixels per cell).
#include "render/canvas.hpp"
#include "render/picture_layout.hpp"
#include "render/render_input.hpp"

namespace taut::render {

void draw_plan(const RenderInput& input, Canvas& canvas, double min_marker = 0.0);

// The title and the legend, where `layout` puts them.
void draw_caption(const PictureLayout& layout, Canvas& canvas);

// The whole picture: the plan (markers at least 5 pixels across), then the caption.
void draw_picture(const RenderInput& input, const PictureLayout& layout, Canvas& canvas);

}  // namespace taut::render

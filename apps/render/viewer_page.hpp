#pragma once
// The HTML viewer: one self-contained page (apps/render/viewer.html,
// embedded at build time) with the plan packed into it. The plan travels as
// base64 of zlib-compressed bytes: little-endian int32 arrays of each agent's
// waypoint count, id, radius (x pq), goal column and goal row (cells); the
// map, one byte per cell (1 =
// blocked); then, as zigzag LEB128 varints, over all waypoints agent by
// agent, the deltas of t (x tq, from t0), then of x, then of y (x pq).
// Deltas of quantised values are small and compress well.
#include <optional>
#include <string>

#include "render/render_input.hpp"

namespace taut::render {

struct ViewerOptions {
  std::optional<double> from, to;  // keep only this time window (lifelong runs)
};

// Throws Error(UsageError) when the window is empty.
std::string viewer_html(const RenderInput& input, const ViewerOptions& options);

// The template itself (generated from viewer.html).
extern const char* const kViewerTemplate;

}  // namespace taut::render

#pragma once
// The HTML viewer: one self-contained page (apps/render/viewer.html,
// embedded at build time) with the plan packed into it. The plan travels as
// base64 of zlib-compressed little-endian int32 arrays: per agent its
// waypoint count, id and radius (x pq); then, over all waypoints agent by
// agent, the deltas of t (x tq, from t0), x and y (x pq); then the map, one
// byte per cell (1 = blocked). Deltas of quantised values compress well.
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

// taut render: pictures of a plan. The output's extension picks the kind:
// .svg and .png draw the whole plan at once (map, raw grid paths, trajectories,
// starts, goals, conflicts in red); .html is a self-contained animated viewer.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "render/plan_drawing.hpp"
#include "render/png_canvas.hpp"
#include "render/render_input.hpp"
#include "render/svg_canvas.hpp"
#include "render/viewer_page.hpp"
#include "taut/core/status.hpp"
#include "taut/io/plan_file.hpp"

namespace taut::cli {

namespace {

struct RenderOptions {
  render::RenderSources sources;
  std::string out;
  std::optional<int> scale;
  std::optional<double> from, to;
  bool quiet = false;
};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && std::equal(tail.rbegin(), tail.rend(), s.rbegin(),
                                               [](char a, char b) { return std::tolower(a) == b; });
}

int run_render(const RenderOptions& o) {
  const bool svg = ends_with(o.out, ".svg"), png = ends_with(o.out, ".png"), html = ends_with(o.out, ".html");
  if (!svg && !png && !html)
    return report_error(static_cast<int>(Code::UsageError),
                        "render: --out must end in .svg, .png or .html (got '" + o.out + "')");
  if ((o.from || o.to) && !html)
    return report_error(static_cast<int>(Code::UsageError), "render: --from and --to are for .html output");
  if (o.scale && (*o.scale < 1 || *o.scale > 256))
    return report_error(static_cast<int>(Code::UsageError), "render: --scale must be in [1, 256]");
  const render::RenderInput in = render::load_render_input(o.sources);
  // Pixels per cell: the whole map in about 1600 pixels, 2 to 32 per cell.
  const int longest = std::max(in.grid.width(), in.grid.height());
  const int scale = o.scale.value_or(std::clamp(static_cast<int>(1600 / longest), 2, 32));
  std::string bytes;
  if (svg) {
    render::SvgCanvas canvas(scale);
    render::draw_plan(in, canvas, 5.0 / scale);  // markers at least 5 px across
    bytes = canvas.str();
  } else if (png) {
    render::PngCanvas canvas(in.grid.width(), in.grid.height(), scale);
    render::draw_plan(in, canvas, 5.0 / scale);  // markers at least 5 px across
    bytes = canvas.png();
  } else {
    bytes = render::viewer_html(in, {o.from, o.to});
  }
  write_file_atomically(o.out, bytes);
  if (!o.quiet)
    std::cout << "wrote " << o.out << ": " << in.plan.agents.size() << " agents, " << in.conflicts.size()
              << " conflict(s)" << (in.conflicts_from_plan ? " listed in the plan" : " found by validation")
              << ", " << bytes.size() << " bytes\n";
  return 0;
}

}  // namespace

void add_render_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Draw a plan: .svg or .png (the whole plan), or .html (a self-contained animated viewer)");
  cmd->add_option("plan", o->sources.plan, "plan file: taut plan JSON, or taut run output (.json or compact .tpc)")->required();
  cmd->add_option("--map", o->sources.map, "the map the plan is for (MovingAI .map or ROS .yaml)")->required();
  cmd->add_option("--out", o->out, "output file: .svg, .png or .html")->required();
  cmd->add_option("--raw", o->sources.raw,
                  "the raw grid plan to overlay: taut plan --format mapf-vis output, or a plan file");
  cmd->add_option("--scale", o->scale, "pixels per cell for .svg/.png (default: about 1600 px across)");
  cmd->add_option("--from", o->from, "html: show the plan from this time on (long lifelong runs)");
  cmd->add_option("--to", o->to, "html: show the plan up to this time");
  cmd->add_flag("--quiet,-q", o->quiet, "print nothing on success");
  cmd->callback([o, &exit_code] { exit_code = run_render(*o); });
}

}  // namespace taut::cli

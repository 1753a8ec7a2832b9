// taut render: pictures of a plan. The output's extension picks the kind:
// .svg and .png draw the whole plan at once (title, map, raw grid paths,
// trajectories, starts, goals, conflicts in red, legend); .html is a
// self-contained animated viewer. The map is --map, a pipeline's graph stage
// (--config), or the map the plan records.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "plan_map.hpp"
#include "render/picture_layout.hpp"
#include "path_clash.hpp"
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
  PlanMapOptions grid;
  std::string out;
  std::optional<int> scale;
  std::optional<double> from, to;
  bool quiet = false;
};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && std::equal(tail.rbegin(), tail.rend(), s.rbegin(),
                                               [](char a, char b) { return std::tolower(a) == b; });
}

std::string show(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

[[noreturn]] void usage(const std::string& what) { throw Error(Code::UsageError, "render: " + what); }

// --from and --to: numbers, in order, and overlapping the plan's time span.
void check_window(const RenderOptions& o, const render::TimeSpan& span) {
  for (const auto& [flag, v] : {std::pair{"--from", o.from}, std::pair{"--to", o.to}})
    if (v && std::isnan(*v)) usage(std::string(flag) + " nan: is not a number (a time, e.g. 12.5)");
    else if (v && !std::isfinite(*v)) usage(std::string(flag) + " " + show(*v) + ": must be a finite time");
  if (o.from && o.to && *o.from > *o.to)
    usage("--from " + show(*o.from) + " must not be after --to " + show(*o.to));
  const std::string run = " (the plan runs from t = " + show(span.start) + " to " + show(span.end) + ")";
  if (o.from && *o.from > span.end) usage("--from " + show(*o.from) + " is after the plan ends" + run);
  if (o.to && *o.to < span.start) usage("--to " + show(*o.to) + " is before the plan starts" + run);
}

int run_render(const RenderOptions& o) {
  const bool svg = ends_with(o.out, ".svg"), png = ends_with(o.out, ".png"), html = ends_with(o.out, ".html");
  if (!svg && !png && !html) usage("--out must end in .svg, .png or .html (got '" + o.out + "')");
  if ((o.from || o.to) && !html) usage("--from and --to are for .html output");
  if (o.scale && (*o.scale < 1 || *o.scale > 256)) usage("--scale must be in [1, 256]");
  refuse_path_clashes("render", {{"--out", o.out}},
                      {{"plan", o.sources.plan}, {"--map", o.grid.map}, {"--raw", o.sources.raw}});
  PlanFile plan = render::read_plan_to_draw(o.sources.plan);
  if (html) check_window(o, render::time_span(plan));
  PlanGrid g = load_plan_grid("render", o.sources.plan, plan.map, o.grid);
  const render::RenderInput in = render::load_render_input(o.sources, std::move(plan), std::move(g.grid), g.name);
  // Pixels per cell: the whole map in about 1600 pixels, 2 to 32 per cell.
  const int longest = std::max(in.grid.width(), in.grid.height());
  const int scale = o.scale.value_or(std::clamp(static_cast<int>(1600 / longest), 2, 32));
  std::string bytes;
  if (svg || png) {
    const render::PictureLayout layout = render::lay_out(in, scale);
    if (png && layout.pixels() > render::kMaxPngPixels) {
      int fits = scale;
      while (fits > 1 && render::lay_out(in, fits).pixels() > render::kMaxPngPixels) --fits;
      usage("--scale " + std::to_string(scale) + " makes a " + std::to_string(layout.width) + "x" +
            std::to_string(layout.height) + " pixel PNG, more than the bound of " +
            std::to_string(render::kMaxPngPixels) + " pixels (" + std::to_string(render::kMaxPngPixels >> 20) +
            " Mpx); give --scale " + std::to_string(fits) + " or less, or write .svg");
    }
    if (svg) {
      render::SvgCanvas canvas(layout);
      render::draw_picture(in, layout, canvas);
      bytes = canvas.str();
    } else {
      render::PngCanvas canvas(layout);
      render::draw_picture(in, layout, canvas);
      bytes = canvas.png();
    }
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
  add_plan_map_options(cmd, o->grid);
  cmd->add_option("--out", o->out, "output file: .svg, .png or .html")->required();
  cmd->add_option("--raw", o->sources.raw,
                  "the raw grid plan to overlay: taut plan --format mapf-vis output, or a plan file");
  cmd->add_option("--scale", o->scale,
                  "pixels per cell for .svg/.png, 1 to 256 (default: about 1600 px across); a PNG has at most " +
                      std::to_string(render::kMaxPngPixels >> 20) + " Mpx");
  cmd->add_option("--from", o->from, "html: show the plan from this time on (long lifelong runs)");
  cmd->add_option("--to", o->to, "html: show the plan up to this time");
  cmd->add_flag("--quiet,-q", o->quiet, "print nothing on success");
  cmd->callback([o, &exit_code] { exit_code = run_render(*o); });
}

}  // namespace taut::cli

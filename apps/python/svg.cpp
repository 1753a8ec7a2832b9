#include "svg.hpp"

#include <algorithm>

#include "render/picture_layout.hpp"
#include "render/plan_drawing.hpp"
#include "render/svg_canvas.hpp"

namespace taut::python {

namespace {

// The picture taut render draws (title, map, legend), about 640 pixels across.
std::string draw(const render::RenderInput& in) {
  const int scale = std::clamp(640 / std::max(in.grid.width(), in.grid.height()), 1, 32);
  const render::PictureLayout layout = render::lay_out(in, scale);
  render::SvgCanvas canvas(layout);
  render::draw_picture(in, layout, canvas);
  return canvas.str();
}

}  // namespace

std::string grid_svg(const Grid& grid) {
  render::RenderInput in;
  in.grid = grid;
  in.plan.map = grid.name;
  in.plan.width = grid.width();
  in.plan.height = grid.height();
  return draw(in);
}

std::string plan_svg(const PyPlan& plan, const Grid& grid) {
  render::RenderInput in;
  in.grid = grid;
  in.plan = plan.file;
  if (!plan.raw.configs.empty())
    for (std::size_t i = 0; i < plan.raw.agents(); ++i) {
      std::vector<Cell> cells;
      for (const CellId c : plan.raw.path(i)) cells.push_back(grid.cell(c));
      in.raw.push_back(std::move(cells));
    }
  in.conflicts = render::validate_conflicts(grid, plan.file);
  return draw(in);
}

}  // namespace taut::python

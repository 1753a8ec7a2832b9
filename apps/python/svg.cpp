#include "svg.hpp"

#include <algorithm>

#include "render/plan_drawing.hpp"
#include "render/svg_canvas.hpp"

namespace taut::python {

namespace {

std::string draw(const render::RenderInput& in) {
  const double scale = std::clamp(640.0 / std::max(in.grid.width(), in.grid.height()), 1.0, 32.0);
  render::SvgCanvas canvas(scale);
  render::draw_plan(in, canvas, 5.0 / scale);  // markers at least 5 px across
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

#pragma once
// Pictures for notebooks (_repr_svg_): taut render's SVG of a grid, or of a
// plan on its grid (raw paths dashed, trajectories solid, conflicts in red),
// about 640 pixels across.
#include <string>

#include "py_plan.hpp"

namespace taut::python {

std::string grid_svg(const Grid& grid);
std::string plan_svg(const PyPlan& plan, const Grid& grid);

}  // namespace taut::python

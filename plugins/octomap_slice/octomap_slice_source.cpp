// The octomap_slice graph source: reads an OctoMap (.bt or .ot) and plans on
// the 2-D projection of a height band (see octree_slicer.hpp).
#include <cmath>
#include <filesystem>
#include <new>
#include <optional>
#include <string>

#include <spdlog/fmt/fmt.h>
#include <spdlog/logger.h>

#include "octree_file.hpp"
#include "octree_slicer.hpp"
#include "taut/plugin/descriptor.hpp"
#include "taut/plugin/graph_source.hpp"

namespace taut::octomap_slice {

class OctomapSliceSource : public GraphSource {
 public:
  Status configure(const Params& params) override {
    params_ = params;
    file_ = params.get_path("file", "");
    options_.z_min = finite(params, "z_min", 0.1);
    options_.z_max = finite(params, "z_max", 1.8);
    if (!(options_.z_min < options_.z_max)) {
      params.fail(params.has("z_max") ? "z_max" : "z_min",
                  "the band [z_min, z_max) is empty: z_min must be below z_max");
    }
    resolution_ = finite(params, "resolution", 0.0);
    if (resolution_ < 0.0) params.fail("resolution", "must be positive (metres per cell)");
    const std::string unknown = params.get_string("unknown", "blocked");
    if (unknown == "blocked") {
      options_.unknown = UnknownPolicy::Blocked;
    } else if (unknown == "free") {
      options_.unknown = UnknownPolicy::Free;
    } else {
      params.fail("unknown", "must be \"blocked\" or \"free\", not \"" + unknown + "\"");
    }
    options_.inflate = finite(params, "inflate", 0.0);
    if (options_.inflate < 0.0) params.fail("inflate", "must be zero or positive (metres)");
    const std::int64_t min_occupied = params.get_int("min_occupied", 1);
    if (min_occupied < 1 || min_occupied > (std::int64_t{1} << 30)) {
      params.fail("min_occupied", "must be a positive number of voxels");
    }
    options_.min_occupied = static_cast<int>(min_occupied);
    options_.min_x = optional(params, "min_x");
    options_.max_x = optional(params, "max_x");
    options_.min_y = optional(params, "min_y");
    options_.max_y = optional(params, "max_y");
    if (options_.min_x && options_.max_x && !(*options_.min_x < *options_.max_x)) {
      params.fail("max_x", "must be greater than min_x");
    }
    if (options_.min_y && options_.max_y && !(*options_.min_y < *options_.max_y)) {
      params.fail("max_y", "must be greater than min_y");
    }
    return Status::success();
  }

  Status build(const GraphRequest& request, Grid& out, const Deadline& deadline) override {
    const std::string path = file_.empty() ? request.map_path : file_;
    if (path.empty()) {
      return Status::error(Code::InputError,
                           "no OctoMap file: set `file` in the graph table or pass a map path");
    }
    try {
      const OctreeFile octree = load_octree(path);
      const double tree_res = octree.tree->getResolution();
      const std::optional<int> multiple = resolution_multiple(resolution_, tree_res);
      if (!multiple) {
        params_.fail("resolution", fmt::format("{} m is not a whole multiple of the octree "
                                               "resolution {} m of {}",
                                               resolution_, tree_res, path));
      }
      SliceOptions options = options_;
      options.cell_voxels = *multiple;
      Slice slice = slice_octree(octree, options, deadline);
      log().info("{}: {} x {} cells of {} m, band [{}, {}) m: {} occupied, {} free, {} unknown, {} inflated",
                 path, slice.grid.width(), slice.grid.height(), slice.grid.frame.resolution,
                 options.z_min, options.z_max, slice.counts.occupied, slice.counts.free,
                 slice.counts.unknown, slice.counts.inflated);
      // A map with nowhere to stand is no map to plan on: say why, write nothing.
      if (slice.grid.free_count() == 0)
        return Status::error(
            Code::InputError,
            fmt::format("{}: no free cell in the band [{}, {}) m{}", path, options.z_min, options.z_max,
                        slice.counts.inflated > 0
                            ? fmt::format(" after inflating by {} m ({} cells blocked by inflation)",
                                          options.inflate, slice.counts.inflated)
                            : std::string()));
      out = std::move(slice.grid);
      return Status::success();
    } catch (const Error& e) {
      return Status::error(e.code(), e.what());
    } catch (const std::bad_alloc&) {
      return Status::error(Code::OutOfMemory, path + ": out of memory while slicing");
    } catch (const std::exception& e) {
      return Status::error(Code::InputError, path + ": " + e.what());
    }
  }

 private:
  static double finite(const Params& params, std::string_view key, double fallback) {
    const double v = params.get_double(key, fallback);
    if (!std::isfinite(v)) params.fail(key, "must be a finite number");
    return v;
  }
  static std::optional<double> optional(const Params& params, std::string_view key) {
    if (!params.has(key)) return std::nullopt;
    return finite(params, key, 0.0);
  }

  Params params_;
  std::string file_;
  double resolution_ = 0.0;  // 0: the octree's own
  SliceOptions options_;
};

}  // namespace taut::octomap_slice

TAUT_REGISTER_PLUGIN(taut::octomap_slice::OctomapSliceSource, "octomap_slice",
                     "2-D grid from a height band of an OctoMap (.bt / .ot)")

#pragma once
// The world the planner works in: a W x H occupancy grid.
//
// Cell (x, y) is column x, row y, counted from the top-left as in MovingAI
// files. In plan coordinates its centre is the point (x, y) and it covers
// [x - 1/2, x + 1/2] x [y - 1/2, y + 1/2]. A WorldFrame travels with the grid
// for maps that come from the real world (OctoMap slices).
#include <cstdint>
#include <string>
#include <vector>

#include "taut/core/export.hpp"

namespace taut {

using CellId = std::int32_t;
inline constexpr CellId kNoCell = -1;

struct Cell {
  int x = 0;
  int y = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
};

// Where the grid sits in the world, ROS map_server style: origin_x/origin_y
// are the world coordinates (metres) of the outer corner of the bottom-left
// cell (column 0, row H-1); resolution is metres per cell.
struct WorldFrame {
  double origin_x = 0.0;
  double origin_y = 0.0;
  double resolution = 1.0;
  std::string frame_id = "map";
};

class TAUT_API Grid {
 public:
  Grid() = default;
  Grid(int width, int height);  // all cells free

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t size() const { return blocked_.size(); }

  bool in_bounds(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  // Out-of-bounds cells count as blocked.
  bool blocked(int x, int y) const { return !in_bounds(x, y) || blocked_[index(x, y)] != 0; }
  bool free(int x, int y) const { return !blocked(x, y); }
  bool free(CellId c) const { return c >= 0 && c < static_cast<CellId>(size()) && blocked_[c] == 0; }
  void set_blocked(int x, int y, bool value) { blocked_[index(x, y)] = value ? 1 : 0; }
  std::size_t free_count() const;

  // Cells whose state the source did not know (OctoMap unknown space). They
  // are blocked or free like any cell; the flag only lets writers (PGM) say
  // "unknown". Empty unless a source marks some cell.
  bool unknown(int x, int y) const { return !unknown_.empty() && in_bounds(x, y) && unknown_[index(x, y)]; }
  void set_unknown(int x, int y, bool value);
  bool has_unknown() const { return !unknown_.empty(); }

  CellId id(int x, int y) const { return static_cast<CellId>(y) * width_ + x; }
  CellId id(Cell c) const { return id(c.x, c.y); }
  Cell cell(CellId c) const { return {c % width_, c / width_}; }
  int x_of(CellId c) const { return c % width_; }
  int y_of(CellId c) const { return c / width_; }

  // World coordinates (metres) of a point given in plan coordinates.
  double world_x(double px) const { return frame.origin_x + (px + 0.5) * frame.resolution; }
  double world_y(double py) const {
    return frame.origin_y + (height_ - 1 - py + 0.5) * frame.resolution;
  }

  // A label for messages and plan files (usually the map file name).
  std::string name;
  WorldFrame frame;

 private:
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> blocked_;
  std::vector<std::uint8_t> unknown_;
};

}  // namespace taut

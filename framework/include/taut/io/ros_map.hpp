#pragma once
// ROS map_server maps: a YAML file (`image`, `resolution`, `origin`, `negate`,
// `occupied_thresh`, `free_thresh`, optional `mode`: trinary (default), scale
// or raw) naming a PGM image (P5 or P2, any maxval) relative to the YAML.
//
// Each pixel becomes an occupancy value exactly as Nav2's map_server computes
// it: shade = pixel / maxval, occ = negate ? shade : 1 - shade; trinary: 100
// if occupied_thresh < occ, 0 if occ < free_thresh, else -1 (unknown); scale:
// the same but values in between become rint((occ - free) / (occupied - free)
// * 100); raw: round(shade * 255) if in [0, 100], else -1. taut then reads the
// values as Nav2's static costmap layer does by default: 100 is blocked, -1 is
// unknown (blocked or free as `unknown` says; the grid marks it unknown), any
// other value is free. Image row 0 is the grid's row 0 (the top).
//
// PNG images (gray, gray+alpha, palette, RGB, RGBA; read with libpng) are
// classified as map_server classifies them: the shade is the mean of red,
// green and blue, and in trinary mode an image with alpha averages the alpha
// (255 = opaque) in as a fourth channel; in scale mode a pixel that is not
// fully opaque is unknown; raw mode uses the mean of red, green and blue.
//
// The grid's WorldFrame takes `resolution` and `origin` (x, y); an origin
// with a non-zero yaw is refused (taut's frame has no rotation). JPEG and BMP
// images are refused with a message. Errors throw
// taut::Error(Code::InputError) with "file:line: message".
#include <cstdint>
#include <string>

#include "taut/core/grid.hpp"

namespace taut {

enum class UnknownCells { Blocked, Free };

// "blocked" or "free"; throws Error(InputError) naming `what` otherwise.
TAUT_API UnknownCells unknown_cells_from_string(const std::string& s, const std::string& what);

enum class RosMapMode { Trinary, Scale, Raw };

struct RosMapInfo {
  std::string image;  // as written in the YAML
  RosMapMode mode = RosMapMode::Trinary;
  double resolution = 0.0;
  double origin_x = 0.0, origin_y = 0.0, origin_yaw = 0.0;
  bool negate = false;
  double occupied_thresh = 0.0;
  double free_thresh = 0.0;
};

TAUT_API RosMapInfo parse_ros_map_yaml(const std::string& text, const std::string& source);

// map_server's occupancy value (-1, or 0..100) of a pixel of shade in [0, 1];
// `opaque`: its alpha is full (scale mode counts other pixels unknown).
TAUT_API int ros_occupancy(double shade, const RosMapInfo& info, bool opaque = true);

TAUT_API Grid read_ros_map(const std::string& yaml_path, UnknownCells unknown = UnknownCells::Blocked);

}  // namespace taut

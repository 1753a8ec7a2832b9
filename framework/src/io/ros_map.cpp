// ROS map_server maps: the YAML, its PGM image, and map_server's pixel rules
// (Nav2 nav2_map_server, map_io: loadMapYaml and loadMapFromFile).
#include "taut/io/ros_map.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string_view>
#include <vector>

#include "taut/core/status.hpp"
#include "taut/io/memory_limit.hpp"
#include "png_raster.hpp"
#include "text_file.hpp"

namespace taut {

using io_detail::input_error;

namespace {

constexpr long long kMaxCells = INT32_MAX;

std::string_view trim(std::string_view s) {
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// A value without a trailing comment and without its quotes.
std::string_view yaml_scalar(std::string_view v) {
  v = trim(v);
  if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'')) {
    const std::size_t close = v.find(v.front(), 1);
    if (close != std::string_view::npos) return v.substr(1, close - 1);
  }
  if (const std::size_t hash = v.find(" #"); hash != std::string_view::npos) v = v.substr(0, hash);
  return trim(v);
}

struct YamlValue {
  std::string text;
  int line = 0;
};

bool parse_double(std::string_view s, double& out) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, out);
  return !s.empty() && ec == std::errc() && ptr == end && std::isfinite(out);
}

class YamlKeys {
 public:
  YamlKeys(const std::string& text, const std::string& source) : source_(source) {
    io_detail::LineCursor lines(text);
    while (const auto raw = lines.next()) {
      const std::string_view line = trim(*raw);
      if (line.empty() || line.front() == '#' || line == "---") continue;
      const std::size_t colon = line.find(':');
      if (colon == std::string_view::npos || colon == 0)
        throw input_error(source, lines.line_no(), "expected 'key: value', got '" + std::string(line) + "'");
      const std::string key(trim(line.substr(0, colon)));
      if (keys_.count(key)) throw input_error(source, lines.line_no(), "duplicate key '" + key + "'");
      keys_[key] = {std::string(yaml_scalar(line.substr(colon + 1))), lines.line_no()};
    }
  }

  const YamlValue* find(const std::string& key) const {
    const auto it = keys_.find(key);
    return it == keys_.end() ? nullptr : &it->second;
  }
  const YamlValue& need(const std::string& key) const {
    if (const YamlValue* v = find(key)) return *v;
    throw input_error(source_, 1, "missing key '" + key + "' (map_server needs image, resolution, origin, "
                                  "negate, occupied_thresh and free_thresh)");
  }
  double number(const std::string& key) const {
    const YamlValue& v = need(key);
    double d = 0.0;
    if (!parse_double(v.text, d))
      throw input_error(source_, v.line, key + ": '" + v.text + "' is not a finite number");
    return d;
  }
  Error error(const YamlValue& v, const std::string& what) const { return input_error(source_, v.line, what); }

 private:
  std::string source_;
  std::map<std::string, YamlValue> keys_;
};

void parse_origin(const YamlKeys& keys, RosMapInfo& info) {
  const YamlValue& v = keys.need("origin");
  std::string_view s = trim(v.text);
  if (s.size() < 2 || s.front() != '[' || s.back() != ']')
    throw keys.error(v, "origin: expected [x, y, yaw], got '" + v.text + "'");
  s = s.substr(1, s.size() - 2);
  std::vector<double> xs;
  while (true) {
    const std::size_t comma = s.find(',');
    double d = 0.0;
    if (!parse_double(s.substr(0, comma), d))
      throw keys.error(v, "origin: expected [x, y, yaw] of finite numbers, got '" + v.text + "'");
    xs.push_back(d);
    if (comma == std::string_view::npos) break;
    s = s.substr(comma + 1);
  }
  if (xs.size() != 3) throw keys.error(v, "origin: expected [x, y, yaw], got " + std::to_string(xs.size()) + " numbers");
  info.origin_x = xs[0], info.origin_y = xs[1], info.origin_yaw = xs[2];
}

// The PGM raster: pixel values (row 0 first) and maxval.
struct Pgm {
  int width = 0, height = 0, maxval = 0;
  std::vector<std::uint16_t> pixels;
};

class PgmReader {
 public:
  PgmReader(const std::string& data, const std::string& source) : d_(data), source_(source) {}

  Pgm read() {
    if (d_.size() < 2 || d_[0] != 'P' || (d_[1] != '5' && d_[1] != '2'))
      throw input_error(source_, 1, "not a PGM image (expected 'P5' or 'P2')");
    const bool binary = d_[1] == '5';
    pos_ = 2;
    Pgm p;
    p.width = header_number("width", 1, 1 << 20);
    p.height = header_number("height", 1, 1 << 20);
    p.maxval = header_number("maxval", 1, 65535);
    const long long cells = static_cast<long long>(p.width) * p.height;
    const std::string size = std::to_string(p.width) + "x" + std::to_string(p.height);
    if (cells > kMaxCells) throw input_error(source_, line_, "a " + size + " image is too large");
    check_memory(source_, static_cast<std::uint64_t>(cells) * 3, "a " + size + " image");
    if (pos_ >= d_.size() || !std::isspace(static_cast<unsigned char>(d_[pos_])))
      throw input_error(source_, line_, "expected whitespace after maxval");
    if (d_[pos_] == '\n') ++line_;
    ++pos_;
    p.pixels.resize(static_cast<std::size_t>(cells));
    if (binary) {
      const std::size_t bytes = p.maxval > 255 ? 2 : 1;
      if (d_.size() - pos_ < static_cast<std::size_t>(cells) * bytes)
        throw input_error(source_, line_, "the raster is truncated: " + size + " pixels need " +
                                              std::to_string(cells * bytes) + " bytes, the file has " +
                                              std::to_string(d_.size() - pos_));
      for (std::size_t i = 0; i < p.pixels.size(); ++i) {
        const auto* b = reinterpret_cast<const unsigned char*>(d_.data() + pos_ + i * bytes);
        p.pixels[i] = bytes == 2 ? static_cast<std::uint16_t>(b[0] << 8 | b[1]) : b[0];
        if (p.pixels[i] > p.maxval)
          throw input_error(source_, line_, "pixel " + std::to_string(i) + " is " + std::to_string(p.pixels[i]) +
                                                ", above maxval " + std::to_string(p.maxval));
      }
    } else {
      for (std::size_t i = 0; i < p.pixels.size(); ++i)
        p.pixels[i] = static_cast<std::uint16_t>(
            header_number(("pixel " + std::to_string(i)).c_str(), 0, p.maxval));
    }
    return p;
  }

 private:
  void skip_space() {
    while (pos_ < d_.size()) {
      const char c = d_[pos_];
      if (c == '#') {
        while (pos_ < d_.size() && d_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        line_ += c == '\n';
        ++pos_;
      } else {
        break;
      }
    }
  }
  int header_number(const std::string& what, long long lo, long long hi) {
    skip_space();
    const std::size_t start = pos_;
    long long v = 0;
    while (pos_ < d_.size() && std::isdigit(static_cast<unsigned char>(d_[pos_])) && v <= hi)
      v = v * 10 + (d_[pos_++] - '0');
    if (pos_ == start) throw input_error(source_, line_, "expected " + what + (pos_ >= d_.size() ? ", file ends" : ""));
    if (v < lo || v > hi)
      throw input_error(source_, line_, what + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<int>(v);
  }

  const std::string& d_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

// An image as map_server sees it: each pixel's shade in [0, 1] and whether
// it is opaque (empty: all are).
struct Raster {
  int width = 0, height = 0;
  std::vector<double> shade;
  std::vector<std::uint8_t> opaque;
};

Raster pgm_shades(const Pgm& pgm) {
  Raster r{pgm.width, pgm.height, {}, {}};
  r.shade.reserve(pgm.pixels.size());
  for (const std::uint16_t p : pgm.pixels) r.shade.push_back(static_cast<double>(p) / pgm.maxval);
  return r;
}

// map_server's shade of a colour pixel: the mean of red, green and blue; in
// trinary mode an image with alpha averages the alpha (opacity) in as a
// fourth channel. Scale mode counts a pixel that is not fully opaque as
// unknown (ros_occupancy's `opaque`).
Raster png_shades(const io_detail::PngRaster& png, const RosMapInfo& info) {
  Raster r{png.width, png.height, {}, {}};
  const std::size_t n = static_cast<std::size_t>(png.width) * png.height;
  const bool alpha_in = png.has_alpha && info.mode == RosMapMode::Trinary;
  r.shade.resize(n);
  if (png.has_alpha) r.opaque.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = &png.rgba[4 * i];
    const double sum = double(p[0]) + p[1] + p[2] + (alpha_in ? p[3] : 0);
    r.shade[i] = sum / (alpha_in ? 4.0 : 3.0) / 255.0;
    if (png.has_alpha) r.opaque[i] = p[3] == 255;
  }
  return r;
}

}  // namespace

UnknownCells unknown_cells_from_string(const std::string& s, const std::string& what) {
  if (s == "blocked") return UnknownCells::Blocked;
  if (s == "free") return UnknownCells::Free;
  throw Error(Code::InputError, what + ": unknown must be \"blocked\" or \"free\", got \"" + s + "\"");
}

RosMapInfo parse_ros_map_yaml(const std::string& text, const std::string& source) {
  const YamlKeys keys(text, source);
  RosMapInfo info;
  info.image = keys.need("image").text;
  if (info.image.empty()) throw keys.error(keys.need("image"), "image: empty file name");
  if (const YamlValue* m = keys.find("mode")) {
    if (m->text == "trinary") info.mode = RosMapMode::Trinary;
    else if (m->text == "scale") info.mode = RosMapMode::Scale;
    else if (m->text == "raw") info.mode = RosMapMode::Raw;
    else throw keys.error(*m, "mode: expected trinary, scale or raw, got '" + m->text + "'");
  }
  info.resolution = keys.number("resolution");
  if (!(info.resolution > 0.0)) throw keys.error(keys.need("resolution"), "resolution must be positive (metres per cell)");
  parse_origin(keys, info);
  if (info.origin_yaw != 0.0)
    throw keys.error(keys.need("origin"), "origin: a rotated map (yaw " + keys.need("origin").text +
                                              ") is not supported; taut's world frame has no rotation");
  const YamlValue& neg = keys.need("negate");
  if (neg.text == "0" || neg.text == "false") info.negate = false;
  else if (neg.text == "1" || neg.text == "true") info.negate = true;
  else throw keys.error(neg, "negate: expected 0 or 1, got '" + neg.text + "'");
  info.occupied_thresh = keys.number("occupied_thresh");
  info.free_thresh = keys.number("free_thresh");
  for (const char* k : {"occupied_thresh", "free_thresh"}) {
    const double v = keys.number(k);
    if (v < 0.0 || v > 1.0) throw keys.error(keys.need(k), std::string(k) + " must be in [0, 1]");
  }
  if (info.free_thresh > info.occupied_thresh ||
      (info.mode == RosMapMode::Scale && info.free_thresh == info.occupied_thresh))
    throw keys.error(keys.need("free_thresh"), "free_thresh must be below occupied_thresh");
  return info;
}

int ros_occupancy(double shade, const RosMapInfo& info, bool opaque) {
  const double occ = info.negate ? shade : 1.0 - shade;
  switch (info.mode) {
    case RosMapMode::Trinary:
      if (info.occupied_thresh < occ) return 100;
      if (occ < info.free_thresh) return 0;
      return -1;
    case RosMapMode::Scale:
      if (!opaque) return -1;
      if (info.occupied_thresh < occ) return 100;
      if (occ < info.free_thresh) return 0;
      return static_cast<int>(
          std::rint((occ - info.free_thresh) / (info.occupied_thresh - info.free_thresh) * 100.0));
    case RosMapMode::Raw: {
      const double percent = std::round(shade * 255);
      return percent >= 0 && percent <= 100 ? static_cast<int>(percent) : -1;
    }
  }
  return -1;
}

Grid read_ros_map(const std::string& yaml_path, UnknownCells unknown) {
  const std::string text = io_detail::read_text_file(yaml_path);
  const RosMapInfo info = parse_ros_map_yaml(text, yaml_path);
  const int image_line = io_detail::line_of_quoted(text, "'" + info.image + "'");
  std::filesystem::path image(info.image);
  if (image.is_relative()) image = std::filesystem::path(yaml_path).parent_path() / image;
  const std::string image_path = image.string();
  std::string ext = image.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".jpg" || ext == ".jpeg" || ext == ".bmp")
    throw input_error(yaml_path, image_line, "image '" + info.image + "': " + ext.substr(1) +
                                                 " images are not read; convert it to PGM or PNG");
  std::string data;
  try {
    data = io_detail::read_text_file(image_path);
  } catch (const Error& e) {
    throw input_error(yaml_path, image_line, "image '" + info.image + "': " + e.what());
  }
  const bool png = data.rfind("\x89PNG", 0) == 0;
  const Raster raster = png ? png_shades(io_detail::read_png(data, image_path), info) : pgm_shades(PgmReader(data, image_path).read());

  Grid grid(raster.width, raster.height);
  const bool unknown_blocked = unknown == UnknownCells::Blocked;
  for (int y = 0; y < raster.height; ++y) {
    for (int x = 0; x < raster.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * raster.width + x;
      const int value = ros_occupancy(raster.shade[i], info, raster.opaque.empty() || raster.opaque[i]);
      if (value == -1) {
        grid.set_unknown(x, y, true);
        grid.set_blocked(x, y, unknown_blocked);
      } else {
        grid.set_blocked(x, y, value == 100);
      }
    }
  }
  grid.name = io_detail::base_name(yaml_path);
  grid.frame.origin_x = info.origin_x;
  grid.frame.origin_y = info.origin_y;
  grid.frame.resolution = info.resolution;
  return grid;
}

}  // namespace taut

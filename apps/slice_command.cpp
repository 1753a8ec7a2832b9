// taut slice: an OctoMap height band as a 2-D map, through the octomap_slice
// plugin. Writes, for --out F.map:
//   F.map   MovingAI map (unknown cells as --unknown says)
//   F.json  the world frame: origin (outer corner of the bottom-left cell,
//           metres), resolution (metres per cell), size and cell counts
//   F.pgm   P5 image, free 254, occupied 0, unknown 205
//   F.yaml  ROS map_server metadata for F.pgm (mode trinary)
// The four files are written all or nothing: when slicing or any write fails,
// every old file keeps its content. Ctrl-C cancels the slice (exit 21).
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <spdlog/logger.h>
#include <spdlog/sinks/stdout_sinks.h>

#include "commands.hpp"
#include "interrupt.hpp"
#include "path_clash.hpp"
#include "plugin_path_option.hpp"
#include "taut/io/movingai.hpp"
#include "taut/io/plan_file.hpp"
#include "taut/plugin/graph_source.hpp"
#include "taut/runtime/registry.hpp"

namespace taut::cli {

namespace {

constexpr const char* kSource = "taut slice";

struct SliceOptions {
  std::string octomap, out, unknown = "blocked";
  double z_min = 0.0, z_max = 0.0;
  std::optional<double> resolution, inflate, min_x, max_x, min_y, max_y;
  std::optional<int> min_occupied;
  std::vector<std::string> plugin_paths;
};

// Shortest text that reads back to the same double, always with a '.' or 'e'.
std::string number(double v) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, ec == std::errc() ? end : buf);
  if (std::isfinite(v) && s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += esc;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string params_toml(const SliceOptions& o) {
  std::string t = "file = " + toml_string(o.octomap) + "\n";
  t += "z_min = " + number(o.z_min) + "\nz_max = " + number(o.z_max) + "\n";
  t += "unknown = " + toml_string(o.unknown) + "\n";
  auto add = [&t](const char* key, const std::optional<double>& v) {
    if (v) t += std::string(key) + " = " + number(*v) + "\n";
  };
  add("resolution", o.resolution);
  add("inflate", o.inflate);
  add("min_x", o.min_x);
  add("max_x", o.max_x);
  add("min_y", o.min_y);
  add("max_y", o.max_y);
  if (o.min_occupied) t += "min_occupied = " + std::to_string(*o.min_occupied) + "\n";
  return t;
}

// "taut slice:4:1: params.resolution: why" -> "--resolution: why": the parameters
// came from flags, so name the flag rather than a line of generated TOML.
std::string as_flag_message(const std::string& message) {
  const std::string prefix = std::string(kSource) + ":";
  if (message.rfind(prefix, 0) != 0) return message;
  std::size_t i = prefix.size();
  for (int field = 0; field < 2 && i < message.size(); ++field) {  // line, then column
    while (i < message.size() && std::isdigit(static_cast<unsigned char>(message[i]))) ++i;
    if (i < message.size() && message[i] == ':') ++i;
  }
  std::string rest = message.substr(i);
  if (!rest.empty() && rest[0] == ' ') rest.erase(0, 1);
  const std::size_t colon = rest.find(':');
  if (colon == std::string::npos) return rest;
  std::string key = rest.substr(0, colon);
  if (const std::size_t dot = key.rfind('.'); dot != std::string::npos) key.erase(0, dot + 1);
  for (char& c : key) c = c == '_' ? '-' : c;
  return "--" + key + rest.substr(colon);
}

std::string pgm(const Grid& g) {
  std::string img = "P5\n" + std::to_string(g.width()) + " " + std::to_string(g.height()) + "\n255\n";
  img.reserve(img.size() + g.size());
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      img += static_cast<char>(g.unknown(x, y) ? 205 : g.blocked(x, y) ? 0 : 254);
    }
  }
  return img;
}

std::string ros_yaml(const Grid& g, const std::string& image) {
  return "image: " + image + "\nmode: trinary\nresolution: " + number(g.frame.resolution) +
         "\norigin: [" + number(g.frame.origin_x) + ", " + number(g.frame.origin_y) +
         ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
}

struct Counts {
  std::size_t blocked = 0, free = 0, unknown = 0;
};

Counts count(const Grid& g) {
  Counts c;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      (g.blocked(x, y) ? c.blocked : c.free) += 1;
      c.unknown += g.unknown(x, y) ? 1 : 0;
    }
  }
  return c;
}

std::string frame_json(const Grid& g, const SliceOptions& o, const std::string& map_name,
                       const Counts& c) {
  nlohmann::ordered_json j;
  j["format"] = "taut-world-frame";
  j["version"] = 1;
  j["map"] = map_name;
  j["width"] = g.width();
  j["height"] = g.height();
  j["resolution"] = g.frame.resolution;
  j["origin"] = {g.frame.origin_x, g.frame.origin_y};
  j["frame_id"] = g.frame.frame_id;
  j["source"] = o.octomap;
  j["z_min"] = o.z_min;
  j["z_max"] = o.z_max;
  j["unknown"] = o.unknown;
  j["cells"] = {{"blocked", c.blocked}, {"free", c.free}, {"unknown", c.unknown}};
  return j.dump(2) + "\n";
}

// The plugin's parameters came from flags: what it calls a config error is a
// usage error here.
Code flag_code(Code c) { return c == Code::ConfigError ? Code::UsageError : c; }

int fail(Code code, const std::string& message) {
  return report_error(static_cast<int>(code), "slice: " + message);
}

// The command line's own mistakes, as one short usage message ("" if none).
std::string usage_problem(const SliceOptions& o) {
  if (!std::isfinite(o.z_min) || !std::isfinite(o.z_max)) return "--z-min and --z-max must be finite";
  if (!(o.z_min < o.z_max))
    return "--z-min (" + number(o.z_min) + ") must be below --z-max (" + number(o.z_max) + ")";
  if (o.resolution && !(*o.resolution > 0.0 && std::isfinite(*o.resolution)))
    return "--resolution must be a positive number of metres";
  if (o.inflate && !(*o.inflate >= 0.0 && std::isfinite(*o.inflate)))
    return "--inflate must be zero or a positive number of metres";
  if (o.min_occupied && *o.min_occupied < 1) return "--min-occupied must be a positive number of voxels";
  for (const auto& v : {o.min_x, o.max_x, o.min_y, o.max_y})
    if (v && !std::isfinite(*v)) return "crop bounds must be finite";
  return {};
}

// The four files written for --out F.map: F.map, F.json, F.pgm, F.yaml.
std::vector<std::string> output_paths(const std::string& out) {
  std::filesystem::path base(out);
  if (base.extension() == ".map") base.replace_extension();
  return {out, base.string() + ".json", base.string() + ".pgm", base.string() + ".yaml"};
}

int run_slice(const SliceOptions& o) {
  if (const std::string why = usage_problem(o); !why.empty()) return fail(Code::UsageError, why);
  const std::vector<std::string> outs = output_paths(o.out);
  refuse_path_clashes("slice", {{"--out", outs[0]}, {"--out (its .json)", outs[1]}, {"--out (its .pgm)", outs[2]},
                                {"--out (its .yaml)", outs[3]}},
                      {{"--octomap", o.octomap}});
  Grid grid;
  try {
    Registry registry;
    add_plugin_paths(registry, o.plugin_paths);
    registry.scan();
    std::shared_ptr<GraphSource> source = registry.create<GraphSource>("octomap_slice");
    auto logger = std::make_shared<spdlog::logger>("slice", std::make_shared<spdlog::sinks::stderr_sink_st>());
    logger->set_level(spdlog::level::warn);
    source->set_context({"slice", logger});
    const Params params = Params::from_toml(params_toml(o), kSource);
    if (Status s = source->configure(params); !s.ok())
      return fail(flag_code(s.code), as_flag_message(s.message));
    if (Status s = source->build({}, grid, Deadline(Deadline::Clock::time_point::max(), interrupt_flag())); !s.ok())
      return fail(flag_code(s.code), as_flag_message(s.message));
  } catch (const Error& e) {
    return fail(flag_code(e.code()), as_flag_message(e.what()));
  }

  const std::filesystem::path out(o.out);
  const std::string &json_path = outs[1], &pgm_path = outs[2], &yaml_path = outs[3];
  const Counts counts = count(grid);
  if (interrupted()) return fail(Code::Cancelled, "cancelled; nothing written");
  try {
    write_files_atomically(
        {{out.string(), movingai_map_text(grid)},
         {json_path, frame_json(grid, o, out.filename().string(), counts)},
         {pgm_path, pgm(grid)},
         {yaml_path, ros_yaml(grid, std::filesystem::path(pgm_path).filename().string())}});
  } catch (const Error& e) {
    return fail(e.code(), e.what());
  }
  std::cout << o.octomap << " [" << number(o.z_min) << ", " << number(o.z_max) << ") m -> "
            << grid.width() << " x " << grid.height() << " cells of " << number(grid.frame.resolution)
            << " m, origin (" << number(grid.frame.origin_x) << ", " << number(grid.frame.origin_y)
            << "): " << counts.blocked << " blocked, " << counts.free << " free, " << counts.unknown
            << " unknown; wrote " << out.string() << ", " << json_path << ", " << pgm_path << ", "
            << yaml_path << "\n";
  return 0;
}

}  // namespace

void add_slice_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SliceOptions>();
  CLI::App* cmd = app.add_subcommand(
      "slice", "Slice a height band of an OctoMap (.bt/.ot) into a 2-D map: F.map (MovingAI), "
               "F.json (world frame), F.pgm + F.yaml (ROS map_server)");
  cmd->add_option("--octomap", o->octomap, "OctoMap file (.bt or .ot)")->required();
  cmd->add_option("--z-min", o->z_min, "bottom of the height band, metres (inclusive)")->required();
  cmd->add_option("--z-max", o->z_max, "top of the height band, metres (exclusive)")->required();
  cmd->add_option("--out", o->out, "output MovingAI map F.map (F.json, F.pgm, F.yaml beside it)")
      ->required();
  cmd->add_option("--resolution", o->resolution,
                  "metres per cell: the octree's resolution (default) or a whole multiple of it");
  cmd->add_option("--unknown", o->unknown, "how unknown cells plan (default blocked)")
      ->check(CLI::IsMember({"blocked", "free"}));
  cmd->add_option("--inflate", o->inflate, "inflate obstacles by this radius, metres (default 0)");
  cmd->add_option("--min-occupied", o->min_occupied,
                  "occupied voxels a cell's column needs in the band to block it (default 1)");
  cmd->add_option("--min-x", o->min_x, "crop: smallest world x, metres");
  cmd->add_option("--max-x", o->max_x, "crop: largest world x, metres (exclusive)");
  cmd->add_option("--min-y", o->min_y, "crop: smallest world y, metres");
  cmd->add_option("--max-y", o->max_y, "crop: largest world y, metres (exclusive)");
  add_plugin_path_option(cmd, o->plugin_paths);
  cmd->callback([o, &exit_code] { exit_code = run_slice(*o); });
}

}  // namespace taut::cli

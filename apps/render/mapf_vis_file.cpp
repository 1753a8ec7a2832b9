// The mapf-visualizer plan text (see mapf_vis_file.hpp).
#include "render/mapf_vis_file.hpp"
#include "taut/io/input_file.hpp"

#include <charconv>
#include <fstream>
#include <iostream>

#include "taut/core/status.hpp"
#include "taut/io/plan_file.hpp"

namespace taut::render {

std::string mapf_vis_text(const Grid& grid, const DiscretePlan& plan) {
  std::string out;
  out.reserve(plan.configs.size() * (plan.agents() * 10 + 8));
  for (std::size_t k = 0; k < plan.configs.size(); ++k) {
    out += std::to_string(k);
    out += ':';
    for (CellId c : plan.configs[k]) {
      out += '(';
      out += std::to_string(grid.x_of(c));
      out += ',';
      out += std::to_string(grid.y_of(c));
      out += "),";
    }
    out += '\n';
  }
  return out;
}

void write_mapf_vis_file(const Grid& grid, const DiscretePlan& plan, const std::string& path) {
  if (path != "-") return write_file_atomically(path, mapf_vis_text(grid, plan));
  const std::string text = mapf_vis_text(grid, plan);
  std::cout.write(text.data(), static_cast<std::streamsize>(text.size()));
  std::cout.flush();
  if (!std::cout) throw Error(Code::InputError, "--out -: cannot write the plan to standard output");
}

namespace {

// Parses "(x,y)," at `at`, advancing it; false if the text there is not one.
bool parse_cell(const std::string& line, std::size_t& at, Cell& c) {
  const char* p = line.data() + at;
  const char* end = line.data() + line.size();
  if (p == end || *p != '(') return false;
  auto rx = std::from_chars(p + 1, end, c.x);
  if (rx.ec != std::errc() || rx.ptr == end || *rx.ptr != ',') return false;
  auto ry = std::from_chars(rx.ptr + 1, end, c.y);
  if (ry.ec != std::errc() || ry.ptr == end || *ry.ptr != ')') return false;
  p = ry.ptr + 1;
  if (p != end && *p == ',') ++p;
  at = static_cast<std::size_t>(p - line.data());
  return true;
}

}  // namespace

std::vector<std::vector<Cell>> read_mapf_vis_file(const std::string& path) {
  check_input_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(Code::InputError, path + ": cannot open");
  std::vector<std::vector<Cell>> paths;
  std::string line;
  int line_no = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t colon = line.find(":(");
    if (colon == std::string::npos) continue;
    const std::string where = path + ":" + std::to_string(line_no) + ": ";
    std::size_t at = colon + 1;
    std::vector<Cell> config;
    Cell c;
    while (at < line.size()) {
      if (!parse_cell(line, at, c) || c.x < 0 || c.y < 0)
        throw Error(Code::InputError, where + "expected (x,y), at column " + std::to_string(at + 1));
      config.push_back(c);
    }
    if (first) {
      paths.resize(config.size());
      first = false;
    } else if (config.size() != paths.size()) {
      throw Error(Code::InputError, where + std::to_string(config.size()) + " agents, the first line has " +
                                        std::to_string(paths.size()));
    }
    for (std::size_t i = 0; i < config.size(); ++i) paths[i].push_back(config[i]);
  }
  if (first) throw Error(Code::InputError, path + ": no plan lines (\"t:(x,y),...\")");
  return paths;
}

}  // namespace taut::render

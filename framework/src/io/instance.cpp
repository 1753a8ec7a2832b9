#include "taut/io/instance.hpp"

#include <algorithm>
#include <random>
#include <string>
#include <unordered_map>

#include "taut/core/moves.hpp"
#include "taut/core/status.hpp"
#include "text_file.hpp"

namespace taut {

namespace {

std::string cell_text(Cell c) {
  std::string s = "(";
  s += std::to_string(c.x);
  s += ", ";
  s += std::to_string(c.y);
  return s + ")";
}

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// Uniform integer in [0, n) from raw 64-bit draws by rejection, so that a
// seed gives the same query with every standard library.
std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;  // multiple of n
  std::uint64_t v;
  do v = rng();
  while (v >= limit);
  return v % n;
}

void check_connectivity(int connectivity) {
  if (connectivity != 4 && connectivity != 8)
    throw Error(Code::InputError, "connectivity must be 4 or 8, got " + std::to_string(connectivity));
}

// Throws "scen:line: <what>" for entry `e`.
[[noreturn]] void entry_error(const Scenario& scen, const ScenarioEntry& e, const std::string& what) {
  throw io_detail::input_error(scen.path, e.line, what);
}

}  // namespace

std::vector<int> connected_components(const Grid& grid, int connectivity) {
  check_connectivity(connectivity);
  const int moves = connectivity == 8 ? 9 : 5;  // kMoves: stay, 4 orthogonal, 4 diagonal
  std::vector<int> label(grid.size(), -1);
  std::vector<CellId> stack;
  int next = 0;
  for (CellId seed = 0; seed < static_cast<CellId>(grid.size()); ++seed) {
    if (!grid.free(seed) || label[seed] != -1) continue;
    label[seed] = next;
    stack.push_back(seed);
    while (!stack.empty()) {
      const CellId c = stack.back();
      stack.pop_back();
      const int x = grid.x_of(c), y = grid.y_of(c);
      for (int m = 1; m < moves; ++m) {
        const auto [dx, dy] = kMoves[m];
        if (!move_allowed(grid, x, y, dx, dy)) continue;
        const CellId n = grid.id(x + dx, y + dy);
        if (label[n] != -1) continue;
        label[n] = next;
        stack.push_back(n);
      }
    }
    ++next;
  }
  return label;
}

Query query_from_scenario(const Grid& grid, const Scenario& scen, int agents, double radius) {
  if (agents <= 0)
    throw Error(Code::InputError, scen.path + ": the number of agents must be positive, got " +
                                      std::to_string(agents));
  if (static_cast<std::size_t>(agents) > scen.entries.size())
    throw Error(Code::InputError, scen.path + ": asked for " + std::to_string(agents) +
                                      " agents but the scenario holds " +
                                      std::to_string(scen.entries.size()));
  const std::vector<int> component = connected_components(grid, 8);
  std::unordered_map<CellId, int> start_line, goal_line;
  Query q;
  for (int i = 0; i < agents; ++i) {
    const ScenarioEntry& e = scen.entries[i];
    if (e.width != grid.width() || e.height != grid.height())
      entry_error(scen, e, "scenario says " + size_text(e.width, e.height) + ", map is " +
                               size_text(grid.width(), grid.height()));
    for (auto [cell, what, seen] : {std::tuple{e.start, "start", &start_line},
                                    std::tuple{e.goal, "goal", &goal_line}}) {
      if (!grid.in_bounds(cell.x, cell.y))
        entry_error(scen, e, std::string(what) + " " + cell_text(cell) + " is outside the " +
                                 size_text(grid.width(), grid.height()) + " map");
      if (grid.blocked(cell.x, cell.y))
        entry_error(scen, e, std::string(what) + " " + cell_text(cell) + " is on an obstacle");
      const auto [it, fresh] = seen->emplace(grid.id(cell), e.line);
      if (!fresh)
        entry_error(scen, e, std::string(what) + " " + cell_text(cell) + " is also the " + what +
                                 " of the entry at line " + std::to_string(it->second));
    }
    if (component[grid.id(e.start)] != component[grid.id(e.goal)])
      entry_error(scen, e, "goal " + cell_text(e.goal) + " is not reachable from start " +
                               cell_text(e.start));
    q.agents.push_back({i, radius});
    q.starts.push_back(grid.id(e.start));
    q.goals.push_back(grid.id(e.goal));
  }
  try {
    check_query(grid, q);
  } catch (const Error& err) {
    throw Error(err.code(), scen.path + ": " + err.what());
  }
  return q;
}

std::vector<CellId> largest_component(const Grid& grid, int connectivity) {
  const std::vector<int> label = connected_components(grid, connectivity);
  // Labels are numbered from the lowest cell on: the lowest label wins ties.
  std::vector<std::size_t> sizes;
  for (int l : label)
    if (l >= 0) {
      if (static_cast<std::size_t>(l) >= sizes.size()) sizes.resize(l + 1, 0);
      ++sizes[l];
    }
  std::vector<CellId> cells;
  if (sizes.empty()) return cells;
  const int best = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  for (CellId c = 0; c < static_cast<CellId>(label.size()); ++c)
    if (label[c] == best) cells.push_back(c);
  return cells;
}

Query random_query(const Grid& grid, int agents, double radius, std::uint64_t seed,
                   int connectivity) {
  if (agents <= 0)
    throw Error(Code::InputError, "the number of agents must be positive, got " + std::to_string(agents));
  const std::vector<CellId> cells = largest_component(grid, connectivity);
  // Errors name the map file first, as the readers' do ("m.map: ...").
  const std::string map = grid.name.empty() ? std::string("map") : grid.name;
  if (cells.empty()) throw Error(Code::InputError, map + ": no free cell");
  const std::size_t n = agents;
  // Goals differ from their own start, so one agent needs two cells.
  if (cells.size() < std::max<std::size_t>(n, 2))
    throw Error(Code::InputError, map + ": the largest connected component has " +
                                      std::to_string(cells.size()) + " cells, too few for " +
                                      std::to_string(n) + " random agents");

  std::mt19937_64 rng(seed);
  Query q;
  q.seed = seed;
  // Starts: a partial Fisher-Yates shuffle picks n distinct cells.
  std::vector<CellId> pool = cells;
  for (std::size_t i = 0; i < n; ++i) std::swap(pool[i], pool[i + uniform_below(rng, pool.size() - i)]);
  q.starts.assign(pool.begin(), pool.begin() + n);
  // Goals: the same on a fresh pool, redrawing an agent's own start.
  pool = cells;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t left = pool.size() - i;
    if (left == 1 && pool[i] == q.starts[i]) {
      // Only the own start is left: trade goals with agent 0, whose start
      // differs from it and whose goal is not this start (it is still unused).
      q.goals.push_back(q.goals[0]);
      q.goals[0] = q.starts[i];
      continue;
    }
    std::size_t j;
    do j = i + uniform_below(rng, left);
    while (pool[j] == q.starts[i]);
    std::swap(pool[i], pool[j]);
    q.goals.push_back(pool[i]);
  }
  for (std::size_t i = 0; i < n; ++i) q.agents.push_back({static_cast<int>(i), radius});
  try {
    check_query(grid, q);
  } catch (const Error& err) {
    throw Error(err.code(), map + ": " + err.what());
  }
  return q;
}

}  // namespace taut

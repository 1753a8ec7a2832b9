#pragma once
// Traffic-aware guidance for windowed (lifelong) PIBT:
//   Z. Chen, D. Harabor, J. Li, P. J. Stuckey. "Traffic Flow Optimisation for
//   Lifelong Multi-Agent Path Finding." AAAI 2024.
//
// Every agent keeps a guide path to its current goal, found by A* on the grid
// whose move costs grow with the traffic the other agents' guide paths put
// there: moving u -> v costs its length (29 or 41) plus `contraflow` times
// the contraflow pairs it adds, (paths moving u -> v + 1) x (paths moving
// v -> u), plus `vertex` times the number of paths through v (both weights
// in orthogonal steps; the paper's sum of contraflow and vertex congestion),
// plus, when set, a one-way lane cost and a crowd cost measured from the
// agents' cells (GuidanceOptions). The agent's distance table is the A*
// heuristic (admissible and consistent: these costs only add). A path whose search exceeds its
// expansion budget is the plain shortest path (descent on the table).
//
// PIBT then ranks an agent's candidate cells by h(c) = rem(j), the path's
// remaining length, for a path cell c = p_j near the agent's position on
// it, else by c's exact distance to the goal plus the detour the path takes
// from the agent's path cell plus one step for leaving the path (the
// paper's distance to the path plus remaining length, where PIBT asks for
// it, exact across obstacles). An agent more
// than one cell away from its path falls back to its distance table and gets
// a new guide path at a next window, as does an agent whose goal changed;
// `refresh` more agents (round robin) are re-guided every window so the
// paths follow the traffic. The searches of a window share an expansion
// budget, so a window's cost is bounded whatever the jams. Only the candidate order changes, never the move
// rule, so plans stay disk-safe. Everything is in agent order: deterministic.
//
// Memory: one path (8 bytes per cell) per agent, 18 bytes per grid cell of
// traffic counts and 9 bytes per grid cell of search scratch.
#include <array>
#include <cstdint>
#include <vector>

#include "distance_table.hpp"
#include "grid_moves.hpp"
#include "taut/core/crowd_map.hpp"

namespace taut::pibt8 {

struct GuidanceOptions {
  double contraflow = 1.0;  // orthogonal steps per opposing guide path
  double vertex = 0.0;      // orthogonal steps per guide path through the cell
  int refresh = 0;          // agents re-guided per window besides the stale ones
  // A* expansions per window (all agents): agents whose goal changed come
  // first, then those off their paths, then the refreshed ones (each group
  // round robin); an agent left without a path to its goal uses its table.
  std::int64_t expansions = 200000;
  double weight = 1.0;  // f = g + weight * h (above 1: fewer expansions, longer paths)
  // The traffic cost of one move is at most this many orthogonal steps, so
  // a move costs at most 1 + cap times its length and, with weight >= 1 +
  // cap, the search is nearly greedy (few expansions).
  double cap = 1e6;
  // One-way lanes (highways: Cohen, Uras, Koenig, "Feasibility Study: Using
  // Highways for Bounded-Suboptimal MAPF", SoCS 2015): a move against its
  // lane's direction costs `one_way` orthogonal steps more. Rows are cut
  // into bands of `lane_rows` rows, alternately eastbound (the first band)
  // and westbound; columns into bands of `lane_columns` columns, alternately
  // southbound (y growing) and northbound. A diagonal move pays for each of
  // its parts that runs against its lane. 0: no lanes.
  double one_way = 0.0;
  int lane_rows = 1, lane_columns = 1;
  // Crowds: entering a cell costs up to `crowd` orthogonal steps more, in
  // proportion to how far the share of occupied free cells in the
  // (2 crowd_radius + 1)^2 square around it exceeds `crowd_threshold` (at
  // the agents' positions when the window starts), so new guide paths go
  // round a jam instead of feeding it. 0: off.
  double crowd = 0.0;
  double crowd_threshold = 0.5;
  int crowd_radius = 2;
};

struct GuidanceStats {
  std::int64_t paths = 0;        // guide paths searched
  std::int64_t expansions = 0;   // A* expansions
  std::int64_t fallbacks = 0;    // paths over budget (shortest path used)
  std::int64_t deferred = 0;     // agents left for a later window
};

class Guidance {
 public:
  // Forgets everything when the grid or the fleet size changed.
  void attach(const GridMoves& moves, std::size_t agents, const GuidanceOptions& options);

  // Before a window: new guide paths for the agents whose goal changed, who
  // left their path, who have none, and `refresh` more. `crowds` (measured
  // at `at` with options.crowd_radius) is needed iff options.crowd > 0.
  GuidanceStats update(const CellId* at, const std::vector<CellId>& goals,
                       const std::vector<const DistanceTable*>& tables,
                       const CrowdMap* crowds = nullptr);

  // After each step (and before the first): follows the agents along their
  // paths, releasing the traffic of the part walked.
  void advance(const CellId* at);

  // Agent i's heuristic at a cell next to it (table units).
  std::uint32_t h(int i, CellId c, const DistanceTable& table) const {
    const Guide& g = guides_[i];
    if (!g.near || !g.current) return table.at(c);
    return path_value(g, c, table);
  }

  // Agent i's guide path (start ... goal), for tests.
  const std::vector<CellId>& path(int i) const { return guides_[i].cells; }
  std::size_t cursor(int i) const { return guides_[i].cursor; }
  // Guide paths using move m (kMoves index, 1..8) out of cell c.
  int flow(CellId c, int m) const { return flow_[std::size_t(c) * 8 + std::size_t(m - 1)]; }
  std::size_t bytes() const;

 private:
  struct Guide {
    std::vector<CellId> cells;  // the path, goal last
    std::vector<std::uint32_t> rem;  // its remaining length from each cell
    CellId goal = kNoCell;
    std::uint32_t cursor = 0;  // index of the agent's cell (or last one it was on)
    bool near = false;        // the agent is on its path or next to it
    bool current = false;     // the path leads to the agent's goal
  };

  std::uint32_t path_value(const Guide& g, CellId c, const DistanceTable& table) const;
  std::uint32_t step_distance(CellId a, CellId b) const;  // obstacle-free, table units
  std::uint32_t lane_cost(CellId u, int m) const;  // one_way penalty of move m out of u
  void measure_crowds(const CrowdMap& crowds);  // crowd_ from the shares
  void add_flow(const Guide& g, std::uint32_t from, int sign);
  void search(CellId start, CellId goal, const DistanceTable& table, Guide& g,
              GuidanceStats& stats);
  void shortest(CellId start, CellId goal, const DistanceTable& table, Guide& g);
  void finish(Guide& g);  // rem from cells

  const GridMoves* moves_ = nullptr;
  GuidanceOptions options_;
  std::uint32_t contra_cost_ = 29, vertex_cost_ = 0;
  double weight_ = 1.0;
  std::uint32_t penalty_cap_ = 0;
  std::uint32_t one_way_cost_ = 0;
  std::uint32_t crowd_cost_ = 0;
  std::vector<std::uint16_t> crowd_;  // per cell: the crowd cost of entering it
  std::vector<Guide> guides_;
  std::vector<std::uint16_t> flow_;     // 8 per cell: paths leaving by each move
  std::vector<std::uint16_t> through_;  // paths through each cell
  // A* scratch, valid where stamp_ == generation_.
  std::vector<std::uint32_t> g_, stamp_;
  std::vector<std::uint8_t> parent_;
  std::vector<std::pair<std::uint64_t, CellId>> open_;
  std::uint32_t generation_ = 0;
  std::size_t refresh_next_ = 0;
  std::array<std::size_t, 3> round_{};  // where each group's round robin resumes
  std::int64_t budget_left_ = 0;        // expansions left in this window
  std::vector<std::uint8_t> redo_;
};

}  // namespace taut::pibt8

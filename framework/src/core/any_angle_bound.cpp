#include "taut/core/any_angle_bound.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <string>
#include <vector>

#include "taut/core/status.hpp"

namespace taut {

namespace {

// Doubled coordinates: a plan coordinate x maps to 2x + 1, so cell k covers
// [2k, 2k + 2], its centre is 2k + 1 and grid vertices sit at even values.
// Every point the search uses is a centre or a vertex, so all visibility
// tests are exact integer arithmetic.
struct Pt {
  int x = 0;
  int y = 0;
  friend bool operator==(const Pt&, const Pt&) = default;
};

double dist(Pt a, Pt b) { return std::hypot(double(b.x - a.x), double(b.y - a.y)); }

// A convex corner of the blocked region. sigma = sx * sy for the blocked
// quadrant (sx, sy) around the vertex (for a vertex where two diagonal cells
// are blocked both quadrants give the same sigma).
struct Corner {
  Pt p;
  int sigma;
};

// A line through the corner with direction d has the corner's blocked cell
// on one side (touching allowed) iff d.x * d.y * sigma <= 0. Shortest paths
// only arrive at and leave a corner along such lines.
bool tangent(const Corner& c, Pt d) {
  return static_cast<std::int64_t>(d.x) * d.y * c.sigma <= 0;
}

struct Edge {
  int to;
  double length;
};

}  // namespace

struct AnyAngleBound::Impl {
  Grid grid;
  std::vector<Corner> corners;
  std::vector<std::vector<Edge>> edges;
  std::vector<char> built;
  std::vector<double> g;      // A* scratch: best verified cost per node
  std::vector<char> closed;   // A* scratch

  explicit Impl(const Grid& gr) : grid(gr) {
    for (int n = 0; n <= grid.height(); ++n)
      for (int m = 0; m <= grid.width(); ++m) {
        const bool mm = grid.blocked(m - 1, n - 1), pm = grid.blocked(m, n - 1);
        const bool mp = grid.blocked(m - 1, n), pp = grid.blocked(m, n);
        const int count = mm + pm + mp + pp;
        const Pt p{2 * m, 2 * n};
        if (count == 1) corners.push_back({p, (mm || pp) ? 1 : -1});
        if (count == 2 && mm && pp) corners.push_back({p, 1});
        if (count == 2 && pm && mp) corners.push_back({p, -1});
      }
    edges.resize(corners.size());
    built.assign(corners.size(), 0);
  }

  bool blocked(int cx, int cy) const { return grid.blocked(cx, cy); }

  // Does the segment [a, b] meet the open interior of cell (k, l)? Separating
  // axes of a segment and a box: x, y and the segment's normal.
  static bool meets_open_cell(Pt a, Pt b, int k, int l) {
    const int x0 = 2 * k, x1 = 2 * k + 2, y0 = 2 * l, y1 = 2 * l + 2;
    if (std::max(a.x, b.x) <= x0 || std::min(a.x, b.x) >= x1) return false;
    if (std::max(a.y, b.y) <= y0 || std::min(a.y, b.y) >= y1) return false;
    const std::int64_t dx = b.x - a.x, dy = b.y - a.y;
    int pos = 0, neg = 0;
    for (int cx : {x0, x1})
      for (int cy : {y0, y1}) {
        const std::int64_t s = dx * (cy - a.y) - dy * (cx - a.x);
        pos += s > 0;
        neg += s < 0;
      }
    return pos > 0 && neg > 0;
  }

  // True iff [a, b] stays out of the interior of the union of blocked cells
  // (and of the outside of the map; a and b lie inside it).
  bool visible(Pt a, Pt b) const {
    if (a == b) return true;
    // Along a grid line: blocked on both sides is inside the union.
    if (a.x == b.x && a.x % 2 == 0) {
      const int m = a.x / 2;
      for (int l = std::min(a.y, b.y) / 2; 2 * l < std::max(a.y, b.y); ++l)
        if (blocked(m - 1, l) && blocked(m, l)) return false;
      return true;
    }
    if (a.y == b.y && a.y % 2 == 0) {
      const int n = a.y / 2;
      for (int k = std::min(a.x, b.x) / 2; 2 * k < std::max(a.x, b.x); ++k)
        if (blocked(k, n - 1) && blocked(k, n)) return false;
      return true;
    }
    // Otherwise it meets the union's interior iff it meets the open interior
    // of some blocked cell. Candidates column by column from a towards b (a
    // superset: the exact test decides; rays from a usually fail near a).
    const int xlo = std::min(a.x, b.x), xhi = std::max(a.x, b.x);
    const double slope = a.x == b.x ? 0.0 : double(b.y - a.y) / double(b.x - a.x);
    const int k0 = std::max(0, xlo / 2 - 1), k1 = std::min(grid.width() - 1, xhi / 2);
    const int dk = a.x <= b.x ? 1 : -1;
    for (int k = dk > 0 ? k0 : k1; k0 <= k && k <= k1; k += dk) {
      if (xhi <= 2 * k || xlo >= 2 * k + 2) continue;
      double ylo, yhi;
      if (a.x == b.x) {
        ylo = std::min(a.y, b.y);
        yhi = std::max(a.y, b.y);
      } else {
        const double ya = a.y + (std::max(xlo, 2 * k) - a.x) * slope;
        const double yb = a.y + (std::min(xhi, 2 * k + 2) - a.x) * slope;
        ylo = std::min(ya, yb);
        yhi = std::max(ya, yb);
      }
      const int l0 = std::max(0, static_cast<int>(std::floor(ylo / 2)) - 1);
      const int l1 = std::min(grid.height() - 1, static_cast<int>(std::floor(yhi / 2)) + 1);
      for (int l = l0; l <= l1; ++l)
        if (blocked(k, l) && meets_open_cell(a, b, k, l)) return false;
    }
    return true;
  }

  // Tangent, visible corner-to-corner edges of corner u (computed once).
  const std::vector<Edge>& edges_of(int u) {
    if (!built[u]) {
      const Corner& cu = corners[u];
      for (int v = 0; v < static_cast<int>(corners.size()); ++v) {
        if (v == u) continue;
        const Pt d{corners[v].p.x - cu.p.x, corners[v].p.y - cu.p.y};
        if (tangent(cu, d) && tangent(corners[v], d) && visible(cu.p, corners[v].p))
          edges[u].push_back({v, dist(cu.p, corners[v].p)});
      }
      built[u] = 1;
    }
    return edges[u];
  }

  // A* from s to t over the corners; returns the length in doubled units.
  double search(Pt s, Pt t) {
    if (s == t) return 0.0;
    if (visible(s, t)) return dist(s, t);
    const int n = static_cast<int>(corners.size());
    const int goal = n;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    g.assign(n + 1, kInf);
    closed.assign(n + 1, 0);
    // `from` is a corner, or -1 for the start. Lazy entries (edges from the
    // start and to the goal) are checked for visibility when popped.
    struct Entry {
      double f, g;
      int node, from;
      bool lazy;
      bool operator>(const Entry& o) const { return f > o.f; }
    };
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    for (int c = 0; c < n; ++c) {
      const Pt d{corners[c].p.x - s.x, corners[c].p.y - s.y};
      if (!tangent(corners[c], d)) continue;
      const double gc = dist(s, corners[c].p);
      open.push({gc + dist(corners[c].p, t), gc, c, -1, true});
    }
    while (!open.empty()) {
      const Entry e = open.top();
      open.pop();
      if (closed[e.node]) continue;
      if (e.lazy) {
        const Pt from = e.from < 0 ? s : corners[e.from].p;
        const Pt to = e.node == goal ? t : corners[e.node].p;
        if (!visible(from, to)) continue;
      }
      if (e.node == goal) return e.g;
      closed[e.node] = 1;
      const Corner& cu = corners[e.node];
      for (const Edge& ed : edges_of(e.node)) {
        const double gv = e.g + ed.length;
        if (closed[ed.to] || gv >= g[ed.to]) continue;
        g[ed.to] = gv;
        open.push({gv + dist(corners[ed.to].p, t), gv, ed.to, e.node, false});
      }
      const Pt d{t.x - cu.p.x, t.y - cu.p.y};
      if (tangent(cu, d)) {
        const double gt = e.g + dist(cu.p, t);
        open.push({gt, gt, goal, e.node, true});
      }
    }
    return kInf;
  }

  Pt centre(CellId c, const char* what) const {
    if (!grid.free(c))
      throw Error(Code::InputError, std::string("any-angle bound: ") + what + " cell " +
                                        std::to_string(c) + " is off the map or blocked");
    return {2 * grid.x_of(c) + 1, 2 * grid.y_of(c) + 1};
  }
};

AnyAngleBound::AnyAngleBound(const Grid& grid) : impl_(std::make_unique<Impl>(grid)) {}
AnyAngleBound::~AnyAngleBound() = default;
AnyAngleBound::AnyAngleBound(AnyAngleBound&&) noexcept = default;
AnyAngleBound& AnyAngleBound::operator=(AnyAngleBound&&) noexcept = default;

double AnyAngleBound::distance(CellId start, CellId goal) {
  const Pt s = impl_->centre(start, "start");
  const Pt t = impl_->centre(goal, "goal");
  return impl_->search(s, t) / 2.0;
}

double AnyAngleBound::sum(const Query& query) {
  if (query.starts.size() != query.goals.size())
    throw Error(Code::InputError, "any-angle bound: the query has " + std::to_string(query.starts.size()) +
                                      " starts but " + std::to_string(query.goals.size()) + " goals");
  double total = 0.0;
  for (std::size_t i = 0; i < query.starts.size(); ++i) total += distance(query.starts[i], query.goals[i]);
  return total;
}

std::size_t AnyAngleBound::corners() const { return impl_->corners.size(); }

double any_angle_distance(const Grid& grid, CellId start, CellId goal) {
  return AnyAngleBound(grid).distance(start, goal);
}

double any_angle_lower_bound(const Grid& grid, const Query& query) {
  return AnyAngleBound(grid).sum(query);
}

}  // namespace taut

// The validator (the model of README.md): exact continuous-time disk-disk tests
// on common linear pieces, candidate pairs from a spatial hash over time
// windows, and disk-obstacle clearance of every piece.
//
// Pairs: time is cut into windows [k, k + 1]. In each window every agent's
// swept bounding box (its positions over the window, grown by its radius) is
// put into a hashed uniform grid; two agents whose boxes share a bucket get
// the exact test restricted to the window. A pair is tested only in the
// bucket holding the lower corner of the two boxes' intersection, so no
// per-window set of seen pairs is needed. Agents whose box spans many buckets
// (very fast motion) are tested against everyone in that window instead.
// With max_conflicts the sweep stops after the window in which that many
// pairs have been found: the reported pairs are the earliest, but their
// min_clearance (and min_pair_clearance) cover only the windows examined.
#include "taut/core/validator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>

#include "taut/core/geometry.hpp"
#include "taut/core/status.hpp"

namespace taut {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr long kMaxBucketsPerBox = 16;   // more: the agent is tested against everyone
constexpr double kMaxWindows = 1 << 20;  // windows grow beyond unit length past this

// Walks one trajectory forward in time; k is the index of the first waypoint
// later than the last query.
struct Cursor {
  const Waypoint* w;
  std::size_t n;
  std::size_t k;

  void advance(double t) {
    while (k < n && w[k].t <= t) ++k;
  }
  Vec2 at(double t) {
    advance(t);
    if (k == 0) return w[0].pos();
    if (k == n) return w[n - 1].pos();
    const Waypoint& a = w[k - 1];
    const Waypoint& b = w[k];
    const double s = (t - a.t) / (b.t - a.t);
    return a.pos() + s * (b.pos() - a.pos());
  }
  // The first breakpoint after the last query (+inf past the end).
  double next() const { return k < n ? w[k].t : kInf; }
};

Cursor cursor_of(const Trajectory& t, std::size_t k = 0) {
  return {t.waypoints.data(), t.waypoints.size(), k};
}

struct PairResult {
  double first_contact = kInf;  // kInf: no contact
  double min_distance = kInf;
  double min_time = 0.0;
};

// The exact test of two agents over [lo, hi]: one quadratic per common linear
// piece. Both cursors must stand at or before lo. R is the contact distance
// (r_a + r_b - kContactTolerance).
void test_span(Cursor a, Cursor b, double lo, double hi, double R, PairResult& out) {
  Vec2 pa = a.at(lo), pb = b.at(lo);
  if (!(hi > lo)) {
    const double d = (pa - pb).norm();
    if (d < out.min_distance) out.min_distance = d, out.min_time = lo;
    if (d < R) out.first_contact = std::min(out.first_contact, lo);
    return;
  }
  double t = lo;
  while (t < hi) {
    const double tn = std::min({hi, a.next(), b.next()});
    const Vec2 qa = a.at(tn), qb = b.at(tn);
    const Vec2 w0 = pa - pb;
    // Unit parameter over the piece: stable however short the piece is.
    const PieceContact pc = piece_contact({w0, (qa - qb) - w0, 1.0}, R);
    const double dt = tn - t;
    if (pc.min_distance < out.min_distance) {
      out.min_distance = pc.min_distance;
      out.min_time = std::min(tn, t + pc.tau_min * dt);
    }
    if (pc.first_contact && out.first_contact == kInf)
      out.first_contact = std::min(tn, t + *pc.first_contact * dt);
    t = tn;
    pa = qa;
    pb = qb;
  }
}

bool well_formed(const Trajectory& t) {
  const auto& w = t.waypoints;
  if (w.empty()) return false;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!std::isfinite(w[i].t) || !std::isfinite(w[i].x) || !std::isfinite(w[i].y)) return false;
    if (i > 0 && !(w[i].t > w[i - 1].t)) return false;
  }
  return true;
}

void require_well_formed(const Trajectory& t, const char* which) {
  if (!well_formed(t))
    throw Error(Code::InputError, std::string("check_pair: trajectory ") + which +
                                      " is empty, has non-finite values or non-increasing t");
}

// ---------------------------------------------------------------- obstacles

double border_distance(const Grid& g, const Vec2& p) {
  return std::min({p.x() + 0.5, g.width() - 0.5 - p.x(), p.y() + 0.5, g.height() - 0.5 - p.y()});
}

// Describes a piece that segment_clear rejected: the nearest blocked cell
// (or the border, if nearer) and the clearance. Scans the cells near unit
// sub-pieces, so the work grows with the length, not the bounding box.
ObstacleViolation describe_hit(const Grid& g, int agent, double time, const Vec2& a, const Vec2& b,
                               double r) {
  ObstacleViolation v;
  v.agent = agent;
  v.time = time;
  double best = std::min(border_distance(g, a), border_distance(g, b));
  v.cell = {-1, -1};
  const double cap = 4.0 * (g.width() + g.height());
  const int parts = static_cast<int>(std::clamp(std::ceil((b - a).norm()), 1.0, cap));
  for (int s = 0; s < parts; ++s) {
    const Vec2 p = a + (b - a) * (static_cast<double>(s) / parts);
    const Vec2 q = a + (b - a) * (static_cast<double>(s + 1) / parts);
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min(p.x(), q.x()) - r + 0.5)));
    const int x1 =
        std::min(g.width() - 1, static_cast<int>(std::ceil(std::max(p.x(), q.x()) + r - 0.5)));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min(p.y(), q.y()) - r + 0.5)));
    const int y1 =
        std::min(g.height() - 1, static_cast<int>(std::ceil(std::max(p.y(), q.y()) + r - 0.5)));
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx) {
        if (!g.blocked(cx, cy)) continue;
        const double d = segment_cell_distance(a, b, cx, cy);
        if (d <= best) best = d, v.cell = {cx, cy};
      }
  }
  v.clearance = best - r;
  return v;
}

// Throws once the deadline has passed: the caller sees no partial report.
void check_deadline(const Deadline& d) {
  if (!d.expired()) return;
  if (d.cancelled()) throw Error(Code::Cancelled, "validation cancelled");
  throw Error(Code::Timeout, "time limit reached while validating");
}

constexpr std::size_t kAgentsPerDeadlineCheck = 256;

void check_obstacles(const Grid& g, const std::vector<Trajectory>& trajs,
                     const std::vector<double>& radii, const std::vector<int>& agents,
                     const Deadline& deadline, std::vector<ObstacleViolation>& out) {
  for (std::size_t k = 0; k < agents.size(); ++k) {
    if (k % kAgentsPerDeadlineCheck == 0) check_deadline(deadline);
    const int i = agents[k];
    const auto& w = trajs[i].waypoints;
    const double r = radii[i];
    const std::size_t pieces = std::max<std::size_t>(1, w.size() - 1);
    for (std::size_t p = 0; p < pieces; ++p) {
      const Vec2 a = w[p].pos(), b = w[std::min(p + 1, w.size() - 1)].pos();
      if (!segment_clear(g, a, b, r)) {
        out.push_back(describe_hit(g, i, w[p].t, a, b, r));
        break;
      }
    }
  }
}

// -------------------------------------------------------------------- lanes

// The corridor cell of the piece p-q that runs against its lane, if any: as
// against_lane (taut/core/lanes.hpp) for unit moves, and for longer pieces
// along a row (column) every corridor cell between their ends.
std::optional<Cell> against_lanes(const Grid& g, const Lanes& lanes, const Vec2& p, const Vec2& q) {
  constexpr double kTol = 1e-9;
  const double dx = q.x() - p.x(), dy = q.y() - p.y();
  auto nearest = [](double v) { return static_cast<int>(std::lround(v)); };
  if (lanes.rows != 0 && std::abs(dx) > kTol && std::abs(dy) < 0.5) {
    const int y = nearest((p.y() + q.y()) / 2);
    if ((dx > 0) != lanes.eastbound(y))
      for (int x = nearest(std::min(p.x(), q.x())); x <= nearest(std::max(p.x(), q.x())); ++x)
        if (g.free(x, y) && g.blocked(x, y - 1) && g.blocked(x, y + 1)) return Cell{x, y};
  }
  if (lanes.columns != 0 && std::abs(dy) > kTol && std::abs(dx) < 0.5) {
    const int x = nearest((p.x() + q.x()) / 2);
    if ((dy > 0) != lanes.southbound(x))
      for (int y = nearest(std::min(p.y(), q.y())); y <= nearest(std::max(p.y(), q.y())); ++y)
        if (g.free(x, y) && g.blocked(x - 1, y) && g.blocked(x + 1, y)) return Cell{x, y};
  }
  return std::nullopt;
}

void check_lanes(const Grid& g, const std::vector<Trajectory>& trajs, Lanes lanes,
                 const std::vector<int>& agents, const Deadline& deadline,
                 std::vector<LaneViolation>& out) {
  if (!lanes.on()) return;
  if (lanes.needs_fit()) lanes.fit(g);
  for (std::size_t k = 0; k < agents.size(); ++k) {
    if (k % kAgentsPerDeadlineCheck == 0) check_deadline(deadline);
    const int i = agents[k];
    const auto& w = trajs[i].waypoints;
    for (std::size_t p = 0; p + 1 < w.size(); ++p)
      if (const auto cell = against_lanes(g, lanes, w[p].pos(), w[p + 1].pos())) {
        out.push_back({i, w[p].t, *cell});
        break;
      }
  }
}

// -------------------------------------------------------------------- pairs

class PairSweep {
 public:
  PairSweep(const std::vector<Trajectory>& trajs, const std::vector<double>& radii,
            const std::vector<int>& agents, ValidationReport& report)
      : trajs_(trajs), radii_(radii), agents_(agents), report_(report) {
    const std::size_t n = agents.size();
    double max_r = 0.0;
    for (const int i : agents) max_r = std::max(max_r, radii[i]);
    inv_cell_ = 1.0 / (2.0 * max_r + std::sqrt(2.0));
    bits_ = 6;
    while ((std::size_t{1} << bits_) < 4 * n) ++bits_;
    cursor_.assign(n, 0);
    box_.resize(n);
    large_flag_.assign(n, 0);
    count_.resize((std::size_t{1} << bits_) + 1);
    raw_.reserve(4 * n);
    sorted_.reserve(4 * n);
  }

  void run(std::size_t max_conflicts, const Deadline& deadline) {
    if (agents_.size() < 2) return;
    double t_lo = kInf, t_hi = -kInf;
    for (const int i : agents_) {
      t_lo = std::min(t_lo, trajs_[i].start_time());
      t_hi = std::max(t_hi, trajs_[i].end_time());
    }
    // After t_hi everyone is static: the last window (which reaches t_hi)
    // already sees the final positions.
    const double len = std::max(1.0, std::ceil((t_hi - t_lo) / kMaxWindows));
    const double k0 = std::floor(t_lo);
    const long windows = std::max(1L, static_cast<long>(std::ceil((t_hi - k0) / len)));
    for (long k = 0; k < windows; ++k) {
      check_deadline(deadline);
      window(k0 + k * len, k0 + (k + 1) * len);
      if (max_conflicts > 0 && report_.conflicts.size() >= max_conflicts) break;
    }
  }

 private:
  struct Box {
    double x0, y0, x1, y1;
  };

  static bool overlap(const Box& a, const Box& b) {
    return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
  }
  std::int64_t bucket(double v) const {
    return static_cast<std::int64_t>(std::clamp(std::floor(v * inv_cell_), -1e9, 1e9));
  }
  std::uint32_t slot(std::int64_t bx, std::int64_t by) const {
    const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(bx)) << 32) |
                              static_cast<std::uint32_t>(by);
    return static_cast<std::uint32_t>((key * 0x9E3779B97F4A7C15ull) >> (64 - bits_));
  }

  // Swept box of local agent a over [lo, hi]; moves its cursor to lo.
  Box sweep_box(std::size_t a, double lo, double hi) {
    Cursor c = cursor_of(trajs_[agents_[a]], cursor_[a]);
    Vec2 p = c.at(lo);
    cursor_[a] = c.k;
    Box b{p.x(), p.y(), p.x(), p.y()};
    auto add = [&b](const Vec2& q) {
      b.x0 = std::min(b.x0, q.x()), b.x1 = std::max(b.x1, q.x());
      b.y0 = std::min(b.y0, q.y()), b.y1 = std::max(b.y1, q.y());
    };
    for (std::size_t k = c.k; k < c.n && c.w[k].t < hi; ++k) add(c.w[k].pos());
    add(c.at(hi));
    const double r = radii_[agents_[a]];
    return {b.x0 - r, b.y0 - r, b.x1 + r, b.y1 + r};
  }

  void window(double lo, double hi) {
    const std::size_t n = agents_.size();
    raw_.clear();
    large_.clear();
    for (std::size_t a = 0; a < n; ++a) {
      const Box& b = box_[a] = sweep_box(a, lo, hi);
      const std::int64_t bx0 = bucket(b.x0), bx1 = bucket(b.x1);
      const std::int64_t by0 = bucket(b.y0), by1 = bucket(b.y1);
      large_flag_[a] = (bx1 - bx0 + 1) * (by1 - by0 + 1) > kMaxBucketsPerBox;
      if (large_flag_[a]) {
        large_.push_back(a);
        continue;
      }
      const std::size_t first = raw_.size();
      for (std::int64_t by = by0; by <= by1; ++by)
        for (std::int64_t bx = bx0; bx <= bx1; ++bx) {
          const std::uint32_t s = slot(bx, by);
          bool dup = false;  // two buckets of one box may share a slot
          for (std::size_t e = first; e < raw_.size(); ++e) dup = dup || raw_[e].slot == s;
          if (!dup) raw_.push_back({s, static_cast<std::uint32_t>(a)});
        }
    }
    // Counting sort of the entries by slot.
    std::fill(count_.begin(), count_.end(), 0u);
    for (const Entry& e : raw_) ++count_[e.slot + 1];
    for (std::size_t s = 1; s < count_.size(); ++s) count_[s] += count_[s - 1];
    sorted_.resize(raw_.size());
    for (const Entry& e : raw_) sorted_[count_[e.slot]++] = e.agent;
    // count_[s] is now the end of slot s, and the start of slot s + 1.
    std::uint32_t begin = 0;
    for (std::size_t s = 0; s + 1 < count_.size(); ++s) {
      const std::uint32_t end = count_[s];
      for (std::uint32_t p = begin; p < end; ++p)
        for (std::uint32_t q = p + 1; q < end; ++q) {
          const std::uint32_t a = sorted_[p], b = sorted_[q];
          const Box &ba = box_[a], &bb = box_[b];
          if (!overlap(ba, bb)) continue;
          if (slot(bucket(std::max(ba.x0, bb.x0)), bucket(std::max(ba.y0, bb.y0))) != s) continue;
          test(a, b, lo, hi);
        }
      begin = end;
    }
    for (const std::size_t a : large_)
      for (std::size_t b = 0; b < n; ++b) {
        if (b == a || (large_flag_[b] && b < a)) continue;
        if (overlap(box_[a], box_[b])) test(a, b, lo, hi);
      }
  }

  void test(std::size_t la, std::size_t lb, double lo, double hi) {
    int i = agents_[la], j = agents_[lb];
    if (i > j) std::swap(i, j), std::swap(la, lb);
    const Trajectory &ti = trajs_[i], &tj = trajs_[j];
    const double from = std::max(lo, std::min(ti.start_time(), tj.start_time()));
    const double to = std::min(hi, std::max(ti.end_time(), tj.end_time()));
    if (from > to) return;  // this window is before or after the pair's motion
    const double R = radii_[i] + radii_[j];
    PairResult res;
    test_span(cursor_of(ti, cursor_[la]), cursor_of(tj, cursor_[lb]), from, to,
              R - kContactTolerance, res);
    const double clearance = res.min_distance - R;
    report_.min_pair_clearance = std::min(report_.min_pair_clearance, clearance);
    if (res.first_contact == kInf) return;
    const std::uint64_t key = (static_cast<std::uint64_t>(i) << 32) | static_cast<std::uint32_t>(j);
    const auto [it, fresh] = found_.try_emplace(key, report_.conflicts.size());
    if (fresh) {
      report_.conflicts.push_back({i, j, res.first_contact, clearance, res.min_time});
      return;
    }
    PairConflict& c = report_.conflicts[it->second];
    c.first_contact = std::min(c.first_contact, res.first_contact);
    if (clearance < c.min_clearance) c.min_clearance = clearance, c.min_time = res.min_time;
  }

  struct Entry {
    std::uint32_t slot;
    std::uint32_t agent;
  };

  const std::vector<Trajectory>& trajs_;
  const std::vector<double>& radii_;
  const std::vector<int>& agents_;  // the well-formed agents; local index -> agent
  ValidationReport& report_;
  double inv_cell_ = 1.0;
  int bits_ = 6;
  std::vector<std::size_t> cursor_;  // first waypoint later than the window start
  std::vector<Box> box_;
  std::vector<char> large_flag_;
  std::vector<std::size_t> large_;
  std::vector<std::uint32_t> count_;
  std::vector<Entry> raw_;
  std::vector<std::uint32_t> sorted_;
  std::unordered_map<std::uint64_t, std::size_t> found_;
};

}  // namespace

ValidationReport validate(const Grid& grid, const std::vector<Trajectory>& trajectories,
                          const std::vector<double>& radii, const ValidatorOptions& options) {
  if (radii.size() != trajectories.size())
    throw Error(Code::InputError, "validate: " + std::to_string(trajectories.size()) +
                                      " trajectories but " + std::to_string(radii.size()) +
                                      " radii");
  for (std::size_t i = 0; i < radii.size(); ++i)
    if (!(radii[i] >= 0.0) || !std::isfinite(radii[i]))
      throw Error(Code::InputError, "validate: agent " + std::to_string(i) + " has radius " +
                                        std::to_string(radii[i]));
  ValidationReport report;
  report.min_pair_clearance = kInf;
  std::vector<int> agents;
  agents.reserve(trajectories.size());
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    if (well_formed(trajectories[i]))
      agents.push_back(static_cast<int>(i));
    else
      report.malformed.push_back(static_cast<int>(i));
  }
  check_deadline(options.deadline);
  if (options.check_obstacles)
    check_obstacles(grid, trajectories, radii, agents, options.deadline, report.obstacles);
  check_lanes(grid, trajectories, options.lanes, agents, options.deadline, report.lanes);
  if (options.check_pairs)
    PairSweep(trajectories, radii, agents, report).run(options.max_conflicts, options.deadline);

  std::sort(report.conflicts.begin(), report.conflicts.end(),
            [](const PairConflict& x, const PairConflict& y) {
              if (x.first_contact != y.first_contact) return x.first_contact < y.first_contact;
              return x.a != y.a ? x.a < y.a : x.b < y.b;
            });
  if (options.max_conflicts > 0 && report.conflicts.size() > options.max_conflicts)
    report.conflicts.resize(options.max_conflicts);
  std::sort(report.obstacles.begin(), report.obstacles.end(),
            [](const ObstacleViolation& x, const ObstacleViolation& y) {
              return x.time != y.time ? x.time < y.time : x.agent < y.agent;
            });
  std::sort(report.lanes.begin(), report.lanes.end(),
            [](const LaneViolation& x, const LaneViolation& y) {
              return x.time != y.time ? x.time < y.time : x.agent < y.agent;
            });
  return report;
}

std::optional<PairConflict> check_pair(const Trajectory& a, const Trajectory& b, double ra,
                                       double rb) {
  require_well_formed(a, "a");
  require_well_formed(b, "b");
  const double R = ra + rb;
  PairResult res;
  test_span(cursor_of(a), cursor_of(b), std::min(a.start_time(), b.start_time()),
            std::max(a.end_time(), b.end_time()), R - kContactTolerance, res);
  if (res.first_contact == kInf) return std::nullopt;
  return PairConflict{0, 1, res.first_contact, res.min_distance - R, res.min_time};
}

}  // namespace taut

// The Action Dependency Graph on swept disks (see the header for the rules
// and why they are safe).
#include "taut/runtime/dependency_executor.hpp"

#include "taut/core/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace taut {

namespace {

// The smallest distance between two polylines (a single point is a polyline).
double polyline_distance(const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t np = std::max<std::size_t>(1, p.size() - 1), nq = std::max<std::size_t>(1, q.size() - 1);
  for (std::size_t i = 0; i < np; ++i)
    for (std::size_t j = 0; j < nq; ++j) {
      const Vec2& a = p[i];
      const Vec2& b = p[std::min(i + 1, p.size() - 1)];
      const Vec2& c = q[j];
      const Vec2& d = q[std::min(j + 1, q.size() - 1)];
      best = std::min(best, segment_segment_distance(a, b, c, d));
    }
  return best;
}

// The trajectory's polyline over t0..t1.
std::vector<Vec2> slice(const Trajectory& tr, double t0, double t1) {
  std::vector<Vec2> out{tr.at(t0)};
  for (const Waypoint& w : tr.waypoints)
    if (w.t > t0 && w.t < t1) out.push_back(w.pos());
  out.push_back(tr.at(t1));
  return out;
}

}  // namespace

void DependencyExecutor::start(std::size_t agents) {
  steps_.assign(agents, {});
  done_.assign(agents, 0);
  radius_.assign(agents, 0.0);
  grid_.clear();
  dependencies_ = couplings_ = 0;
}

void DependencyExecutor::buckets(const Sweep& s, double r, int& x0, int& y0, int& x1, int& y1) const {
  auto bucket = [](double v, int size) { return std::clamp(int(std::floor(v + 0.5)), 0, size - 1); };
  x0 = bucket(s.lo.x() - r, width_);
  x1 = bucket(s.hi.x() + r, width_);
  y0 = bucket(s.lo.y() - r, height_);
  y1 = bucket(s.hi.y() + r, height_);
}

const DependencyExecutor::Step* DependencyExecutor::step_of(std::int32_t agent, std::int64_t time) const {
  const auto& q = steps_[std::size_t(agent)];
  if (q.empty() || time < q.front().time || time > q.back().time) return nullptr;
  return &q[std::size_t(time - q.front().time)];
}

void DependencyExecutor::commit(const CommittedWindow& w) {
  const std::size_t n = w.trajectories->size();
  if (steps_.size() != n) start(n);
  if (grid_.empty()) {
    width_ = w.grid->width();
    height_ = w.grid->height();
    grid_.assign(std::size_t(width_) * std::size_t(height_), {});
  }
  radius_ = *w.radii;
  std::vector<Entry> seen;
  for (int k = 0; k < w.steps; ++k) {
    const std::int64_t a = w.first_step + k;
    for (std::size_t i = 0; i < n; ++i) {
      Step st;
      st.time = a;
      st.sweep.points = slice((*w.trajectories)[i], double(a), double(a + 1));
      st.sweep.lo = st.sweep.hi = st.sweep.points.front();
      for (const Vec2& p : st.sweep.points) {
        st.sweep.lo = st.sweep.lo.cwiseMin(p);
        st.sweep.hi = st.sweep.hi.cwiseMax(p);
      }
      st.sweep.still = st.sweep.lo == st.sweep.hi;
      int x0, y0, x1, y1;
      buckets(st.sweep, radius_[i], x0, y0, x1, y1);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) grid_[std::size_t(y) * std::size_t(width_) + std::size_t(x)].push_back({std::int32_t(i), a});
      steps_[i].push_back(std::move(st));
    }
    for (std::size_t i = 0; i < n; ++i) {
      Step& st = steps_[i].back();
      int x0, y0, x1, y1;
      buckets(st.sweep, radius_[i], x0, y0, x1, y1);
      seen.clear();
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          auto& b = grid_[std::size_t(y) * std::size_t(width_) + std::size_t(x)];
          std::size_t keep = 0;
          for (const Entry& e : b) {
            if (e.time < done_[std::size_t(e.agent)]) continue;  // executed: drop
            b[keep++] = e;
            if (e.agent == std::int32_t(i)) continue;
            bool dup = false;
            for (const Entry& s : seen) dup |= s.agent == e.agent && s.time == e.time;
            if (dup) continue;
            seen.push_back(e);
            const Step* other = step_of(e.agent, e.time);
            const double r = radius_[i] + radius_[std::size_t(e.agent)];
            if (other == nullptr || other->sweep.lo.x() > st.sweep.hi.x() + r || other->sweep.hi.x() < st.sweep.lo.x() - r ||
                other->sweep.lo.y() > st.sweep.hi.y() + r || other->sweep.hi.y() < st.sweep.lo.y() - r)
              continue;
            if (polyline_distance(st.sweep.points, other->sweep.points) >= r + 1e-9) continue;
            if (e.time == a) {
              // i may go while e.agent holds at the start of its step, if it
              // keeps clear of that point and e.agent's sweep keeps clear of
              // where i then waits (the end of i's step).
              const bool lead = polyline_distance(st.sweep.points, {other->sweep.points.front()}) >= r + 1e-9 &&
                                polyline_distance(other->sweep.points, {st.sweep.points.back()}) >= r + 1e-9;
              st.with.push_back({e.agent, lead});
              ++couplings_;
              continue;
            }
            auto it = std::find_if(st.after.begin(), st.after.end(), [&](const auto& p) { return p.first == e.agent; });
            if (it == st.after.end()) {
              st.after.push_back({e.agent, e.time});
              ++dependencies_;
            } else {
              it->second = std::max(it->second, e.time);
            }
          }
          b.resize(keep);
        }
    }
  }
}

// Among the agents `open` marks, those whose step prog[i] may start.
void DependencyExecutor::decide(const std::vector<std::int64_t>& prog, const std::vector<std::uint8_t>& open) {
  const std::size_t n = steps_.size();
  ready_.assign(n, 0);
  auto front = [&](std::size_t i) { return step_of(std::int32_t(i), prog[i]); };
  for (std::size_t i = 0; i < n; ++i) {
    const Step* st = open[i] ? front(i) : nullptr;
    if (st == nullptr) continue;
    bool ok = true;
    if (enforce_)
      for (const auto& [j, b] : st->after) ok = ok && prog[std::size_t(j)] > b;
    ready_[i] = ok;
  }
  if (!enforce_) return;
  // Rule (2): a step whose coupled partner does not take its own step now
  // (it holds, or has not reached it) waits too, unless it may lead it.
  work_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const Step* st = front(i);
    if (st == nullptr) continue;
    if (!ready_[i]) {
      work_.push_back(std::int32_t(i));
      continue;
    }
    for (const Couple& c : st->with)
      if (prog[std::size_t(c.agent)] < prog[i] && !c.lead) {
        ready_[i] = 0;
        work_.push_back(std::int32_t(i));
        break;
      }
  }
  while (!work_.empty()) {
    const std::size_t x = std::size_t(work_.back());
    work_.pop_back();
    const Step* sx = front(x);
    if (sx == nullptr) continue;
    for (const Couple& c : sx->with) {
      const std::size_t k = std::size_t(c.agent);
      if (!ready_[k] || prog[k] != prog[x]) continue;
      for (const Couple& back : front(k)->with)
        if (back.agent == std::int32_t(x) && !back.lead) {
          ready_[k] = 0;
          work_.push_back(std::int32_t(k));
          break;
        }
    }
  }
}

void DependencyExecutor::advance(std::int64_t, const std::vector<std::int64_t>& progress,
                                 const std::vector<std::uint8_t>& held, std::vector<std::uint8_t>& go) {
  const std::size_t n = steps_.size();
  go.assign(n, 0);
  std::int64_t lead = 0;
  for (std::size_t i = 0; i < n; ++i) {
    auto& q = steps_[i];
    while (!q.empty() && q.front().time < progress[i]) q.pop_front();
    lead = std::max(lead, progress[i]);
  }
  prog_ = progress;
  open_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) open_[i] = !held[i];
  // Rounds: an agent behind the lead that may run a planned wait runs it at
  // once (its plan time advances, its position does not) and is considered
  // again; any other step that may start takes the wall step.
  for (bool again = true; again;) {
    again = false;
    decide(prog_, open_);
    for (std::size_t i = 0; i < n; ++i) {
      if (!ready_[i]) {
        open_[i] = 0;
        continue;
      }
      const Step* st = step_of(std::int32_t(i), prog_[i]);
      ++go[i];
      if (st->sweep.still && go[i] < 200 && prog_[i] < lead && step_of(std::int32_t(i), prog_[i] + 1) != nullptr) {
        ++prog_[i];
        again = true;
      } else {
        open_[i] = 0;
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) done_[i] = progress[i] + go[i];
}

}  // namespace taut


#include "stretch_timing.hpp"

#include <algorithm>
#include <cmath>

namespace taut::string_pull {

namespace {

constexpr double kEps = 1e-9;

// Drops interior waypoints where the velocity does not change.
void drop_straight_through(std::vector<Waypoint>& w) {
  if (w.size() < 3) return;
  std::vector<Waypoint> out{w.front()};
  for (std::size_t i = 1; i + 1 < w.size(); ++i) {
    const Waypoint& p = out.back();
    const Waypoint& q = w[i];
    const Waypoint& n = w[i + 1];
    const Vec2 v1 = (q.pos() - p.pos()) / (q.t - p.t), v2 = (n.pos() - q.pos()) / (n.t - q.t);
    if ((v1 - v2).norm() > kEps) out.push_back(q);
  }
  out.push_back(w.back());
  w = std::move(out);
}

}  // namespace

double stretch_length(const std::vector<Waypoint>& w, int a, int b) {
  double s = 0.0;
  for (int k = a; k < b; ++k) s += (w[k + 1].pos() - w[k].pos()).norm();
  return s;
}

std::vector<Waypoint> straight_stretch(const std::vector<Waypoint>& w, int a, int b, Timing timing,
                                       double speed) {
  const Waypoint& A = w[a];
  const Waypoint& B = w[b];
  const Vec2 d = B.pos() - A.pos();
  switch (timing) {
    case Timing::Uniform:
      return {A, B};
    case Timing::Follow: {
      const double total = stretch_length(w, a, b);
      if (total <= kEps) return {A, B};
      std::vector<Waypoint> out{A};
      double s = 0.0;
      for (int k = a + 1; k < b; ++k) {
        s += (w[k].pos() - w[k - 1].pos()).norm();
        const Vec2 p = A.pos() + (s / total) * d;
        out.push_back({w[k].t, p.x(), p.y()});
      }
      out.push_back(B);
      drop_straight_through(out);
      return out;
    }
    case Timing::Early:
    case Timing::Late: {
      const double v = std::clamp(speed, kEps, kTopSpeed);
      const double move = std::max(d.norm() / v, kEps);
      if (move >= B.t - A.t - kEps) return {};
      if (timing == Timing::Early) return {A, {A.t + move, B.x, B.y}, B};
      return {A, {B.t - move, A.x, A.y}, B};
    }
  }
  return {};
}

}  // namespace taut::string_pull

#include "taut_testing_util.hpp"

#include <cmath>
#include <sstream>

namespace taut::testing {

namespace {

std::string waypoint_text(const Waypoint& w) {
  std::ostringstream s;
  s << "(t " << w.t << ", x " << w.x << ", y " << w.y << ")";
  return s.str();
}

}  // namespace

std::string first_difference(const Trajectory& before, const Trajectory& after) {
  const auto& a = before.waypoints;
  const auto& b = after.waypoints;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k)
    if (a[k].t != b[k].t || a[k].x != b[k].x || a[k].y != b[k].y)
      return "waypoint " + std::to_string(k) + " is " + waypoint_text(b[k]) + ", was " + waypoint_text(a[k]);
  if (a.size() != b.size())
    return std::to_string(b.size()) + " waypoints, was " + std::to_string(a.size());
  return {};
}

void check_endpoints(const std::string& at, std::size_t i, const Trajectory& in, const Trajectory& out,
                     bool keep_arrival, Violations& v) {
  const std::string who = at + "agent " + std::to_string(i) + " ";
  if (out.empty()) {
    v.push_back(who + "has an empty trajectory");
    return;
  }
  const Waypoint &s0 = in.waypoints.front(), &s1 = out.waypoints.front();
  const Waypoint &g0 = in.waypoints.back(), &g1 = out.waypoints.back();
  if (std::hypot(s1.x - s0.x, s1.y - s0.y) > 1e-9)
    v.push_back(who + "moved its start from " + point_text(s0.x, s0.y) + " to " + point_text(s1.x, s1.y));
  if (std::abs(s1.t - s0.t) > 1e-9)
    v.push_back(who + "starts at t " + std::to_string(s1.t) + ", its input started at t " + std::to_string(s0.t));
  if (std::hypot(g1.x - g0.x, g1.y - g0.y) > 1e-9)
    v.push_back(who + "moved its goal from " + point_text(g0.x, g0.y) + " to " + point_text(g1.x, g1.y));
  if (keep_arrival && std::abs(g1.t - g0.t) > 1e-9)
    v.push_back(who + "arrives at its goal at t " + std::to_string(g1.t) + ", the input arrived at t " +
                std::to_string(g0.t) + " (arrival times must be kept)");
}

std::string describe_report(const ValidationReport& r) {
  std::ostringstream s;
  s << r.conflicts.size() << " colliding pair(s)";
  if (!r.conflicts.empty()) {
    const PairConflict& c = r.conflicts.front();
    s << " (agents " << c.a << " and " << c.b << " first touch at t " << c.first_contact << ", overlap by "
      << -c.min_clearance << ")";
  }
  s << ", " << r.obstacles.size() << " obstacle hit(s)";
  if (!r.obstacles.empty()) s << " (agent " << r.obstacles.front().agent << ")";
  s << ", " << r.malformed.size() << " malformed trajectory(ies)";
  return s.str();
}

}  // namespace taut::testing

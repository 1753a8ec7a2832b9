#pragma once
// Timings of a straight shortcut for the exact string puller
// (exact_puller.hpp). A shortcut replaces the waypoints a..b of a trajectory
// by the straight segment from w[a] to w[b]; the ends keep their positions and
// times, so only the timing inside [t_a, t_b] is free. Each timing keeps the
// speed at most sqrt(2) (the grid's top speed):
//
//   Follow   the point at arc-length fraction f of the old stretch at time t
//            becomes the point at fraction f of the segment at t: the agent
//            keeps its old progress, pauses where it paused, and stays close
//            to where it was at every moment (speeds only drop, the segment
//            being no longer than the stretch).
//   Uniform  constant speed from t_a to t_b (the paper's rule).
//   Early    constant speed `speed` from t_a, then wait at w[b].
//   Late     wait at w[a], then constant speed `speed`, arriving at t_b.
#include <vector>

#include "taut/core/trajectory.hpp"

namespace taut::string_pull {

enum class Timing { Follow, Uniform, Early, Late };

inline constexpr double kTopSpeed = 1.4142135623730951;

// The waypoints from w[a] to w[b] (both included) of the shortcut a -> b
// timed as `timing`; empty if that timing does not apply (Early or Late when
// the stretch leaves no time to wait). `speed` is clamped to (0, sqrt(2)].
std::vector<Waypoint> straight_stretch(const std::vector<Waypoint>& w, int a, int b, Timing timing,
                                       double speed = 1.0);

// Length of the polyline w[a..b].
double stretch_length(const std::vector<Waypoint>& w, int a, int b);

}  // namespace taut::string_pull

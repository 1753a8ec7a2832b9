#pragma once
// Exact continuous-time contact between two agents' trajectories over a time
// window, with the framework's collision rule: disks of combined radius R
// collide iff their centres come closer than R - kContactTolerance. Every
// common linear piece is tested in closed form (taut::piece_contact); nothing
// is sampled.
#include <limits>
#include <optional>

#include "taut/core/geometry.hpp"
#include "taut/core/trajectory.hpp"

namespace taut::sipp {

inline constexpr double kForever = std::numeric_limits<double>::infinity();

// The earliest time in [from, to] at which a and b are closer than
// R - tolerance, or nothing. `to` may be kForever (the agents rest at their
// last waypoints after their trajectories end).
std::optional<double> first_contact(const Trajectory& a, const Trajectory& b, double R,
                                    double from = -kForever, double to = kForever,
                                    double tolerance = kContactTolerance);

// min over t in [from, to] of |a(t) - b(t)|.
double min_distance(const Trajectory& a, const Trajectory& b, double from = -kForever,
                    double to = kForever);

}  // namespace taut::sipp

#pragma once
// Closed-form timing constraints for safe-interval path planning against
// moving disks (Phillips and Likhachev, "SIPP: Safe Interval Path Planning for
// Dynamic Environments", ICRA 2011), in continuous time.
//
// - A cell's safe intervals: the maximal closed time intervals during which a
//   disk resting at the cell centre is at distance >= R from every obstacle
//   disk (R = sum of the radii). Each obstacle piece contributes the open
//   interval where |w(t)| < R (taut::unsafe_interval).
// - A move's bad departures: for a disk leaving point a with velocity u for
//   duration d, the set of departure times tau at which it comes within R of
//   an obstacle piece. In (sigma = time since departure, q = time into the
//   piece) the contact region is an ellipse (or strip) cut by a rectangle, a
//   convex set; tau = piece start + q - sigma is a linear image of it, so the
//   bad departures form one open interval, found from the set's extreme points.
#include <optional>
#include <vector>

#include "moving_obstacles.hpp"

namespace taut::sipp {

// Safe intervals of a disk of radius r resting at p, within [from, to]
// (to may be +inf; an interval reaching `to` ends there).
std::vector<Interval> safe_intervals(const std::vector<ObstaclePiece>& pieces, const Vec2& p,
                                     double r, double from, double to, double margin = 0.0);

// The open interval of departure times tau, within the piece's time span,
// at which a disk of radius r leaving a with velocity u for duration d
// overlaps the obstacle piece (combined radius r + piece.radius + margin), or
// nothing. Only the motion itself counts: the rest before and after is the
// cells' business.
std::optional<Interval> bad_departures(const Vec2& a, const Vec2& u, double d, double r,
                                       const ObstaclePiece& piece, double margin = 0.0);

// Merges intervals that overlap or touch (within eps); sorts first.
void merge_intervals(std::vector<Interval>& v, double eps = 1e-9);

}  // namespace taut::sipp

#include "validate_floor.hpp"

#include <iostream>

#include "commands.hpp"
#include "taut/core/floor_check.hpp"
#include "taut/core/status.hpp"
#include "taut/io/compact_plan.hpp"
#include "taut/io/floor_events.hpp"
#include "taut/io/plan_file.hpp"

namespace taut::cli {

namespace {

const char* what(FloorViolation::Kind k) {
  switch (k) {
    case FloorViolation::Kind::EnteredClosed: return "enters closed cell";
    case FloorViolation::Kind::StayedInClosed: return "is still in closed cell";
    case FloorViolation::Kind::MovedWhileDown: return "moves while broken down";
  }
  return "?";
}

}  // namespace

int validate_floor(const std::string& plan, const Grid& grid, const std::string& events_path, double leave_within,
                   int show) {
  FloorCheckOptions options;
  options.leave_within = leave_within;
  std::vector<FloorViolation> v;
  std::size_t agents = 0;
  if (is_compact_plan(plan)) {
    CompactPlanReader reader(plan);
    agents = reader.header().agents.size();
    std::vector<double> radii;
    for (const Agent& a : reader.header().agents) radii.push_back(a.radius);
    FloorChecker checker(grid, radii, read_floor_events(events_path, grid, agents), options);
    double t0 = 0.0;
    std::vector<Trajectory> window;
    // Hold each window until the next one arrives, so the last is known.
    std::vector<Trajectory> held;
    double held_t0 = 0.0;
    bool have = false;
    while (reader.next_window(t0, window)) {
      if (have) checker.check(held, held_t0, t0, false);
      held.swap(window);
      held_t0 = t0;
      have = true;
    }
    if (have) checker.check(held, held_t0, held_t0, true);
    v = checker.violations();
  } else {
    const PlanFile p = read_plan_file(plan);
    agents = p.agents.size();
    std::vector<double> radii;
    for (const Agent& a : p.agents) radii.push_back(a.radius);
    v = check_floor(grid, p.trajectories, radii, read_floor_events(events_path, grid, agents), options);
  }
  if (v.empty()) {
    std::cout << "ok: " << agents << " agents keep every event of " << events_path << '\n';
    return 0;
  }
  std::cout << "invalid: " << v.size() << " agent(s) break the events of " << events_path << '\n';
  int shown = 0;
  for (const FloorViolation& f : v) {
    if (shown++ >= show) break;
    std::cout << "  agent " << f.agent << " " << what(f.kind);
    if (f.cell.x >= 0) std::cout << " (" << f.cell.x << ", " << f.cell.y << ")";
    std::cout << " at t=" << f.time;
    if (f.event_line > 0) std::cout << " (" << events_path << ":" << f.event_line << ")";
    std::cout << '\n';
  }
  return report_error(int(Code::InvalidPlan), plan + ": " + std::to_string(v.size()) +
                                                   " agent(s) break the events of " + events_path);
}

}  // namespace taut::cli

#include "conflict_repair.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "taut/core/validator.hpp"

namespace taut::sipp {

namespace {
// Accepted replans keep this much more than the validator's tolerance.
constexpr double kAcceptTolerance = 0.1 * kContactTolerance;

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

ConflictRepair::ConflictRepair(const Problem& problem, const DiscretePlan& raw,
                               std::vector<Trajectory>& trajectories, const RepairOptions& options,
                               const Deadline& deadline)
    : problem_(problem),
      raw_plan_(raw),
      trajs_(trajectories),
      options_(options),
      sipp_(options.sipp),
      deadline_(deadline),
      t0_(problem.query.start_time),
      raw_paths_(problem.query.size()),
      total_budget_(deadline.within(options.total_time_budget)) {
  for (const Agent& a : problem.query.agents) radii_.push_back(a.radius);
  // The problem's lanes, numbered once here, not per planner.
  sipp_.lanes = problem.query.lanes;
  if (sipp_.lanes.needs_fit()) sipp_.lanes.fit(problem.grid);
}

ConflictRepair::~ConflictRepair() = default;

const RawPath& ConflictRepair::raw(int agent) {
  auto& r = raw_paths_[agent];
  if (!r) r.emplace(problem_.grid, raw_plan_, agent, t0_);
  return *r;
}

bool ConflictRepair::sipp_allowed() const {
  return allow_sipp_ && options_.time_budget > 0.0 && !deadline_.expired() &&
         !total_budget_.expired() &&
         (options_.total_expansions == 0 || expansions_used_ < options_.total_expansions);
}

void ConflictRepair::push(int a, int b, double t) {
  queue_.push({t, std::min(a, b), std::max(a, b)});
}

ValidationReport ConflictRepair::validate_now(RepairStats& stats) const {
  ++stats.validations;
  ValidatorOptions options;
  options.deadline = deadline_;  // throws Error(Timeout or Cancelled) past it
  return validate(problem_.grid, trajs_, radii_, options);
}

Status ConflictRepair::late(const RepairStats& stats) const {
  return Status::error(deadline_.cancelled() ? Code::Cancelled : Code::Timeout,
                       std::string(deadline_.cancelled() ? "cancelled" : "time limit reached") +
                           " while repairing conflicts (" + std::to_string(stats.resolved_by_sipp) +
                           " of " + std::to_string(stats.conflicts_found) + " fixed)");
}

std::vector<int> ConflictRepair::neighbours(int self, const Trajectory& tr, double from,
                                            double to) const {
  std::vector<int> out;
  std::vector<IndexHit> hits;
  const double reach = radius(self) + obstacles_->max_radius() + options_.sipp.margin;
  auto add = [&](const Vec2& p, const Vec2& q, double s, double e) {
    index_->query(p.cwiseMin(q), p.cwiseMax(q), reach, s, e, hits);
    for (const IndexHit& h : hits)
      if (h.agent != self) out.push_back(h.agent);
  };
  const auto& w = tr.waypoints;
  if (w.empty()) return out;
  if (from <= tr.start_time()) add(w.front().pos(), w.front().pos(), from, tr.start_time());
  for (std::size_t k = 0; k + 1 < w.size(); ++k)
    if (w[k + 1].t >= from && w[k].t <= to) add(w[k].pos(), w[k + 1].pos(), w[k].t, w[k + 1].t);
  if (to >= tr.end_time()) add(w.back().pos(), w.back().pos(), std::max(from, tr.end_time()), to);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void ConflictRepair::queue_conflicts(int self, double from, double to) {
  for (int j : neighbours(self, trajs_[self], from, to))
    if (auto t = first_contact(trajs_[self], trajs_[j], radius(self) + radius(j), from, to))
      push(self, j, *t);
}

void ConflictRepair::revert_whole(int agent) {
  trajs_[agent] = raw(agent).whole();
  if (index_) {
    index_->insert(agent, -kForever, kForever);
    queue_conflicts(agent, -kForever, kForever);
  }
}

bool ConflictRepair::revert_stretch(int agent, double contact) {
  const RawPath& rp = raw(agent);
  Trajectory& tr = trajs_[agent];
  if (rp.follows_at(tr, contact)) return false;
  const std::vector<int> anchors = rp.anchors(tr);
  int ka = -1, kb = -1;
  for (int k : anchors) {
    if (rp.time(k) <= contact) ka = k;
    if (rp.time(k) > contact && kb < 0) kb = k;
  }
  if (ka < 0) {
    revert_whole(agent);
    return true;
  }
  const double ta = rp.time(ka), tb = kb < 0 ? kForever : rp.time(kb);
  splice(tr, rp.waypoints(ka, kb), ta, tb);
  index_->insert(agent, ta, tb);
  queue_conflicts(agent, ta, tb);
  return true;
}

void ConflictRepair::mark_corridor(int agent, int k0, int k1) {
  const Grid& g = problem_.grid;
  if (corridor_.empty()) corridor_.assign(g.size(), 0);
  for (CellId c : corridor_set_) corridor_[c] = 0;
  corridor_set_.clear();
  const RawPath& rp = raw(agent);
  const int d = options_.corridor;
  auto mark = [&](const Vec2& p) {
    const int cx = static_cast<int>(std::lround(p.x())), cy = static_cast<int>(std::lround(p.y()));
    for (int y = std::max(0, cy - d); y <= std::min(g.height() - 1, cy + d); ++y)
      for (int x = std::max(0, cx - d); x <= std::min(g.width() - 1, cx + d); ++x) {
        const CellId c = g.id(x, y);
        if (!corridor_[c]) {
          corridor_[c] = 1;
          corridor_set_.push_back(c);
        }
      }
  };
  for (int k = k0; k <= k1; ++k) {
    mark(rp.pos(k));
    mark(trajs_[agent].at(rp.time(k)));
  }
}

bool ConflictRepair::replan(int agent, double contact, const Deadline& budget, RepairStats& stats) {
  if (problem_.query.is_held(std::size_t(agent))) return false;  // it stays where it is
  const RawPath& rp = raw(agent);
  const Trajectory& tr = trajs_[agent];
  const StretchEnds ends = stretch_ends(rp, tr, contact, options_.start_anchors,
                                        options_.rejoin_window, options_.max_rejoins);
  const std::vector<int>& rejoins = ends.rejoins;
  const bool to_end = ends.to_end;

  SippPlanner planner(problem_.grid, *obstacles_, sipp_);
  for (int s : ends.starts) {
    if (budget.expired()) break;
    SippQuery q{agent, radius(agent), rp.cell(s), rp.time(s), {}, nullptr};
    if (options_.corridor > 0) {
      mark_corridor(agent, s, to_end || rejoins.empty() ? rp.steps() : rejoins.back());
      q.allowed = &corridor_;
    }
    for (int k : rejoins) q.goals.push_back({rp.cell(k), rp.time(k)});
    if (to_end) q.goals.push_back({rp.cell(rp.steps()), kForever});
    if (q.goals.empty()) return false;
    const auto t_search = std::chrono::steady_clock::now();
    const SippResult res = planner.plan(q, budget);
    expansions_used_ += res.expansions;
    stats.sipp_search_ms += ms_since(t_search);
    ++stats.sipp_searches;
    if (!res.found) continue;
    const double ta = q.start_time, tb = q.goals[res.goal].time;
    Trajectory candidate = tr;
    splice(candidate, res.waypoints, ta, tb);
    // The exact test against everyone near the new stretch decides.
    bool clear = true;
    for (int j : neighbours(agent, candidate, ta, tb)) {
      if (first_contact(candidate, trajs_[j], radius(agent) + radius(j), ta, tb, kAcceptTolerance)) {
        clear = false;
        break;
      }
    }
    if (!clear) continue;
    trajs_[agent] = std::move(candidate);
    index_->insert(agent, ta, tb);
    return true;
  }
  return false;
}

void ConflictRepair::process(RepairStats& stats) {
  while (!queue_.empty()) {
    // Past the deadline run() stops with Timeout.
    if (deadline_.expired()) {
      stats.deadline_hit = true;
      return;
    }
    const Pending p = queue_.top();
    queue_.pop();
    const auto [a, b] = std::pair{p.a, p.b};
    const auto hit = first_contact(trajs_[a], trajs_[b], radius(a) + radius(b));
    if (!hit) continue;
    const double tc = *hit;
    // The agent with more path left after the contact keeps its trajectory.
    const double ra = remaining_length(trajs_[a], tc), rb = remaining_length(trajs_[b], tc);
    // A held agent always keeps its trajectory (two held agents never meet:
    // both stand on their own start cells).
    const bool a_keeps = problem_.query.is_held(std::size_t(a)) ||
                         (!problem_.query.is_held(std::size_t(b)) && ra >= rb);
    const int high = a_keeps ? a : b;
    const int low = high == a ? b : a;
    int& tries = attempts_[{a, b}];
    if (sipp_allowed() && tries < options_.max_pair_attempts) {
      ++tries;
      const Deadline budget = total_budget_.within(options_.time_budget);
      if (replan(low, tc, budget, stats) ||
          (options_.try_both && !budget.expired() && replan(high, tc, budget, stats))) {
        ++stats.resolved_by_sipp;
        push(a, b, tc);  // later contacts of the same pair, if any
        continue;
      }
    }
    if (deadline_.expired()) stats.deadline_hit = true;
    if (revert_stretch(low, tc) || revert_stretch(high, tc)) {
      ++stats.reverted;
      push(a, b, tc);
      continue;
    }
    // Both follow their raw moves at the contact: the raw plan itself collides.
    if (raw_conflict_.empty())
      raw_conflict_ = "the raw plan has agents " + std::to_string(a) + " and " + std::to_string(b) +
                      " colliding at t=" + std::to_string(tc);
  }
}

Status ConflictRepair::run(RepairStats& stats) {
  try {
    return repair(stats);
  } catch (const Error& e) {
    if (e.code() != Code::Timeout && e.code() != Code::Cancelled) throw;
    stats.deadline_hit = true;
    return late(stats);
  }
}

Status ConflictRepair::repair(RepairStats& stats) {
  const std::size_t n = problem_.query.size();
  if (trajs_.size() != n)
    return Status::error(Code::InputError, std::to_string(trajs_.size()) + " trajectories for " +
                                               std::to_string(n) + " agents");
  ValidationReport report = validate_now(stats);
  stats.conflicts_found = static_cast<int>(report.conflicts.size());
  if (report.ok()) return Status::success();
  if (raw_plan_.agents() != n || raw_plan_.configs.empty())
    return Status::error(Code::InvalidPlan, "the plan collides and there is no raw plan to fall back to");

  // Agents that hit the map or are malformed go back to their raw plans.
  std::vector<int> whole;
  for (const auto& o : report.obstacles) whole.push_back(o.agent);
  for (int i : report.malformed) whole.push_back(i);
  for (int i = 0; i < static_cast<int>(n); ++i)
    if (trajs_[i].empty()) whole.push_back(i);
  std::sort(whole.begin(), whole.end());
  whole.erase(std::unique(whole.begin(), whole.end()), whole.end());
  for (int i : whole) trajs_[i] = raw(i).whole();
  stats.obstacle_agents = static_cast<int>(whole.size());

  index_.emplace(problem_.grid, trajs_, t0_);
  obstacles_.emplace(*index_, trajs_, radii_);
  for (const auto& c : report.conflicts) push(c.a, c.b, c.first_contact);
  for (int i : whole) queue_conflicts(i, -kForever, kForever);
  process(stats);

  // The validator has the last word. What it still finds goes back to raw
  // moves: stretches first, then whole agents, then the whole raw plan.
  // Past the run's deadline the repair stops: its result would come late.
  allow_sipp_ = false;
  constexpr int kStretchRounds = 3;
  for (int round = 0;; ++round) {
    if (deadline_.expired()) {
      stats.deadline_hit = true;
      return late(stats);
    }
    report = validate_now(stats);
    if (report.ok() || round > kStretchRounds + 1) break;
    if (round < kStretchRounds) {
      for (const auto& c : report.conflicts) {
        const bool a_first = remaining_length(trajs_[c.a], c.first_contact) <
                             remaining_length(trajs_[c.b], c.first_contact);
        const int lo = a_first ? c.a : c.b, hi = a_first ? c.b : c.a;
        if (revert_stretch(lo, c.first_contact) || revert_stretch(hi, c.first_contact))
          ++stats.reverted;
      }
    } else {
      std::vector<int> agents;
      if (round == kStretchRounds) {
        for (const auto& c : report.conflicts) agents.insert(agents.end(), {c.a, c.b});
      } else {
        for (int i = 0; i < static_cast<int>(n); ++i) agents.push_back(i);
      }
      stats.reverted += static_cast<int>(report.conflicts.size());
      for (int i : agents) revert_whole(i);
    }
    for (const auto& o : report.obstacles) revert_whole(o.agent);
    for (int i : report.malformed) revert_whole(i);
    process(stats);
  }
  stats.conflicts_remaining = static_cast<int>(report.conflicts.size());
  if (!report.ok()) {
    std::string why = raw_conflict_.empty() ? "the plan still fails validation after falling back to the raw plan"
                                            : raw_conflict_;
    return Status::error(Code::InvalidPlan, why);
  }
  return Status::success();
}

}  // namespace taut::sipp

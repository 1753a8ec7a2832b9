// One receding-horizon window: generate `horizon` steps, keep `commit`, and
// smooth, repair and validate only the kept steps. The kept window's last
// configuration stands in for the goals of the later stages, so every window
// ends (and the next one starts) with every agent on a cell centre.
#include <algorithm>

#include "pipeline_impl.hpp"

namespace taut {

PipelineResult Pipeline::run_window(const Grid& grid, const Query& query, int commit,
                                    const Deadline& outer,
                                    const std::function<int(const DiscretePlan&)>& cut) {
  const auto t_start = Clock::now();
  const Deadline deadline = outer.within(impl_->settings.time_limit);
  PipelineResult r;
  auto finish = [&] {
    r.total_ms = ms_since(t_start);
    return r;
  };
  if (query.horizon <= 0 || commit < 1 || commit > query.horizon) {
    r.status = Status::error(Code::InternalError, "run_window needs 1 <= commit <= horizon");
    return finish();
  }
  try {
    check_query(grid, query);
  } catch (const Error& e) {
    r.status = Status::error(e.code(), e.what());
    return finish();
  }
  const Query q = with_lanes(grid, query, impl_->settings.lanes);
  const Problem problem{grid, q};
  // The query the later stages see: the committed window, ending on its last
  // configuration.
  Query kept = q;
  kept.horizon = commit;
  const Problem kept_problem{grid, kept};

  StageChecks checks;
  checks.later = &kept_problem;
  // The generator plans exactly the horizon (its configurations' sizes are
  // checked before this); the window keeps the first `commit` steps.
  checks.plan = [&](DiscretePlan& raw) -> std::string {
    if (raw.steps() != q.horizon)
      return "generator returned " + std::to_string(raw.steps()) + " steps for a window of " +
             std::to_string(q.horizon) + " (a window plans exactly its horizon)";
    if (cut) commit = std::clamp(cut(raw), 1, commit);
    kept.horizon = commit;
    raw.configs.resize(std::size_t(commit) + 1);
    kept.goals = raw.configs.back();
    raw.reached_goals = true;  // of the kept window
    return {};
  };
  checks.trajectories = [&](const std::vector<Trajectory>& trajs) -> std::string {
    for (std::size_t i = 0; i < trajs.size(); ++i)
      if (trajs[i].end_time() > q.start_time + commit + 1e-9)
        return "agent " + std::to_string(i) + " ends after the committed window";
    return {};
  };
  // Every agent is on a cell centre at both ends of the window and sits
  // still outside it, so checking each window alone checks the whole run.
  r.solved = run_stages(impl_->stages, problem, deadline, checks, r);
  return finish();
}

}  // namespace taut

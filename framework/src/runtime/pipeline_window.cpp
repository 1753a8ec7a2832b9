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
  const Problem problem{grid, query};
  // The query the later stages see: the committed window, ending on its last
  // configuration.
  Query kept = query;
  kept.horizon = commit;
  const Problem kept_problem{grid, kept};
  bool have_trajectories = false;
  for (Stage& s : impl_->stages) {
    const auto t0 = Clock::now();
    Status st;
    if (s.kind == PluginKind::Generator) {
      auto* g = static_cast<ConfigurationGenerator*>(s.plugin.get());
      st = guarded(s.id, s.type, [&] { return g->generate(problem, r.raw, deadline, r.stats); });
      if (st.ok() && (r.raw.configs.empty() || r.raw.configs.front() != query.starts ||
                      r.raw.steps() < commit))
        st = Status{Code::PluginError,
                    "generator returned " + std::to_string(r.raw.steps()) + " steps for a window of " +
                        std::to_string(commit) + " (or its first configuration is not the starts)",
                    s.id};
      if (st.ok()) {
        if (cut) commit = std::clamp(cut(r.raw), 1, commit);
        kept.horizon = commit;
        r.raw.configs.resize(std::size_t(commit) + 1);
        for (const Configuration& c : r.raw.configs)
          if (c.size() != query.size()) st = Status{Code::PluginError, "configuration size", s.id};
        kept.goals = r.raw.configs.back();
        r.raw.reached_goals = true;  // of the kept window
      }
    } else {
      if (!have_trajectories) {
        r.trajectories = to_trajectories(grid, r.raw, query.start_time);
        have_trajectories = true;
      }
      st = run_trajectory_stage(s, kept_problem, r.raw, r.trajectories, r.stats, deadline);
      if (st.ok())
        for (std::size_t i = 0; i < r.trajectories.size(); ++i)
          if (r.trajectories[i].end_time() > query.start_time + commit + 1e-9)
            st = Status{Code::PluginError,
                        "agent " + std::to_string(i) + " ends after the committed window", s.id};
    }
    r.timings.push_back({s.id, ms_since(t0)});
    if (!st.ok()) {
      r.status = st;
      return finish();
    }
  }
  if (!have_trajectories) r.trajectories = to_trajectories(grid, r.raw, query.start_time);

  // Every agent is on a cell centre at both ends of the window and sits
  // still outside it, so checking each window alone checks the whole run.
  const auto t0 = Clock::now();
  std::vector<double> radii;
  for (const Agent& a : query.agents) radii.push_back(a.radius);
  r.validation = validate(grid, r.trajectories, radii);
  r.timings.push_back({"validate", ms_since(t0)});
  if (!r.validation.ok())
    r.status = Status{Code::InvalidPlan, describe_failure(r.validation), "validate"};
  else
    r.solved = true;
  return finish();
}

}  // namespace taut

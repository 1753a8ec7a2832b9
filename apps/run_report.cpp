#include "run_report.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "progress.hpp"
#include "taut/core/status.hpp"

namespace taut::cli {

namespace {

double percentile(std::vector<float> v, double q) {
  if (v.empty()) return 0.0;
  const std::size_t k = std::min(v.size() - 1, std::size_t(std::ceil(q * double(v.size()))) - (q > 0));
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  return v[k];
}

// From this share of idle agent-steps on, the summary says tasks were the limit.
constexpr double kTasksLimitFraction = 0.2;

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

}  // namespace

RunReport::RunReport(std::unique_ptr<CompactPlanWriter> plan, const std::string& csv_path,
                     std::int64_t steps, bool quiet)
    : plan_(std::move(plan)),
      steps_(steps),
      quiet_(quiet),
      tty_(::isatty(2) != 0),
      start_(std::chrono::steady_clock::now()) {
  if (!csv_path.empty()) {
    csv_ = std::make_unique<AtomicWrite>(csv_path);
    csv_->write("step,tasks_finished,errands_finished,planning_ms,idle,stalled,cpu_ms\n");
  }
  // Room for the run's numbers up front, but never more than a few MB: the
  // vectors grow past it as steps come.
  const std::size_t room = std::size_t(std::clamp<std::int64_t>(steps, 0, 1 << 18));
  step_ms_.reserve(room);
  step_cpu_ms_.reserve(room);
  step_tasks_.reserve(room);
}

RunReport::~RunReport() = default;

void RunReport::on_window(const ExecutedWindow& w) {
  ++windows_;
  if (plan_) plan_->add_window(double(w.first_step), *w.trajectories);
}

void RunReport::on_step(const StepRecord& r) {
  step_ms_.push_back(float(r.planning_ms));
  step_cpu_ms_.push_back(float(r.cpu_ms));
  step_tasks_.push_back(r.tasks_finished);
  totals_.add(r);
  if (csv_) {
    char line[2048];
    const int n = std::snprintf(line, sizeof line, "%lld,%d,%d,%.4f,%d,%d,%.4f\n", static_cast<long long>(r.step),
                                r.tasks_finished, r.errands_finished, r.planning_ms, r.idle, r.stalled, r.cpu_ms);
    csv_->write(line, std::size_t(std::clamp(n, 0, int(sizeof line) - 1)));
  }
  if (quiet_) return;
  const std::int64_t done = r.step + 1;
  const double ms = totals_.planning_ms_mean();
  const double rate = double(totals_.tasks_finished()) / double(done);
  const long long finished = static_cast<long long>(totals_.tasks_finished());
  if (tty_) {
    if (done % 10 != 0 && done != steps_) return;
    const int width = 30, fill = int(width * std::min(done, steps_) / std::max<std::int64_t>(1, steps_));
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const std::string eta =
        done >= steps_ ? "0s" : Progress::format_seconds(elapsed / double(done) * double(steps_ - done));
    std::fprintf(stderr, "\r[%s%s] step %lld/%lld  tasks %lld  %.2f/step  %.1f ms/step  ETA %s\033[K",
                 std::string(std::size_t(fill), '#').c_str(), std::string(std::size_t(width - fill), '.').c_str(),
                 static_cast<long long>(done), static_cast<long long>(steps_), finished, rate, ms, eta.c_str());
    bar_open_ = true;
    if (done == steps_) end_progress();
    else std::fflush(stderr);
  } else {
    const std::int64_t every = std::max<std::int64_t>(100, steps_ / 20);
    if (done / every == last_line_ && done != steps_) return;
    last_line_ = done / every;
    std::fprintf(stderr, "step %lld/%lld: %lld tasks finished, %.2f tasks/step, %.1f ms/step\n",
                 static_cast<long long>(done), static_cast<long long>(steps_), finished, rate, ms);
  }
}

void RunReport::end_progress() {
  if (!bar_open_) return;
  std::fputc('\n', stderr);
  std::fflush(stderr);
  bar_open_ = false;
}

Stats RunReport::summary(const RunStats& s, std::size_t agents) const {
  Stats out;
  const double steps = double(std::max<std::int64_t>(1, s.steps));
  out["agents"] = double(agents);
  out["steps"] = double(s.steps);
  out["tasks_released"] = double(s.tasks_released);
  out["tasks_finished"] = double(s.tasks_finished);
  out["errands_finished"] = double(s.errands_finished);
  out["tasks_per_step"] = double(s.tasks_finished) / steps;
  out["replans"] = double(s.replans);
  out["stalls"] = double(s.stalls);
  out["escapes"] = double(s.escapes);
  out["reassignments"] = double(s.reassignments);
  out["parking_moves"] = double(s.parking_moves);
  out["planning_ms_mean"] = s.planning_ms / steps;
  out["planning_ms_p50"] = percentile(step_ms_, 0.5);
  out["planning_ms_p99"] = percentile(step_ms_, 0.99);
  out["planning_ms_max"] = step_ms_.empty() ? 0.0 : *std::max_element(step_ms_.begin(), step_ms_.end());
  out["cpu_ms_mean"] = s.cpu_ms / steps;
  out["cpu_ms_p50"] = percentile(step_cpu_ms_, 0.5);
  out["cpu_ms_p99"] = percentile(step_cpu_ms_, 0.99);
  out["cpu_ms_max"] = step_cpu_ms_.empty() ? 0.0 : *std::max_element(step_cpu_ms_.begin(), step_cpu_ms_.end());
  out["runner_tables_built"] = double(s.runner_tables_built);
  out["runner_tables_reused"] = double(s.runner_tables_reused);
  for (const char* k : {"distance_tables", "distance_tables_reused"})
    if (auto it = s.stage_totals.find(k); it != s.stage_totals.end()) out[std::string("generator_") + k] = it->second;
  if (auto it = s.stage_totals.find("conflicts_found"); it != s.stage_totals.end()) out["conflicts_repaired"] = it->second;
  out["collisions"] = 0.0;  // every window validated before it was written
  // What happened on the floor (executed, not planned).
  out["delay_events"] = double(s.delay_events);
  out["delayed_agent_steps"] = double(s.delayed_agent_steps);
  out["dependency_waits"] = double(s.dependency_waits);
  out["breakdowns"] = double(s.breakdowns);
  out["blocked_waits"] = double(s.blocked_waits);
  out["map_changes"] = double(s.map_changes);
  out["tables_rebuilt"] = double(s.tables_rebuilt);
  out["unreachable_tasks"] = double(s.unreachable_tasks);
  out["cut_agents"] = double(s.cut_agents);
  out["cuts_missed"] = double(s.cuts_missed);
  out["idle_without_task_fraction"] = totals_.starved_fraction();
  // No collapse: tasks per step over the last 500 steps against the best
  // 500-step window.
  const std::size_t span = std::min<std::size_t>(500, step_tasks_.size());
  if (span > 0) {
    double sum = 0.0, best = 0.0;
    for (std::size_t k = 0; k < step_tasks_.size(); ++k) {
      sum += step_tasks_[k];
      if (k >= span) sum -= step_tasks_[k - span];
      if (k + 1 >= span) best = std::max(best, sum);
    }
    out["tasks_per_step_last_500"] = sum / double(span);
    out["tasks_per_step_best_500"] = best / double(span);
    out["no_collapse_ratio"] = best > 0.0 ? sum / best : 1.0;
  }
  out["peak_memory_mb"] = peak_rss_mb();
  return out;
}

std::string RunReport::text(const Stats& m, const RunStats& s) const {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(2);
  auto whole = [&](const char* k) { return static_cast<long long>(m.at(k)); };
  os << "run: " << whole("steps") << " steps, " << whole("agents") << " agents; tasks finished "
     << whole("tasks_finished") << " (" << m.at("tasks_per_step") << " per step), errands "
     << whole("errands_finished") << "\nplanning ms per step: mean " << m.at("planning_ms_mean") << ", p50 "
     << m.at("planning_ms_p50") << ", p99 " << m.at("planning_ms_p99") << ", max " << m.at("planning_ms_max")
     << " (";
  bool first = true;
  for (const auto& [stage, ms] : s.stage_ms) {
    os << (first ? "" : ", ") << stage << " " << ms / std::max(1.0, m.at("steps"));
    first = false;
  }
  os << ")\nCPU ms per step (runner included): mean " << m.at("cpu_ms_mean") << ", p50 " << m.at("cpu_ms_p50")
     << ", p99 " << m.at("cpu_ms_p99") << ", max " << m.at("cpu_ms_max");
  os << "\nreplans " << s.replans << ", stalls " << s.stalls << ", escapes " << s.escapes << ", reassignments " << s.reassignments
     << ", parking moves " << s.parking_moves << ", distance tables built/reused: generator "
     << static_cast<long long>(m.count("generator_distance_tables") ? m.at("generator_distance_tables") : 0.0)
     << "/"
     << static_cast<long long>(m.count("generator_distance_tables_reused") ? m.at("generator_distance_tables_reused")
                                                                            : 0.0)
     << ", runner " << s.runner_tables_built << "/" << s.runner_tables_reused << "\n";
  if (s.delay_events > 0 || s.breakdowns > 0)
    os << "floor: " << s.delay_events << " delays (" << s.delayed_agent_steps << " agent-steps held), "
       << s.dependency_waits << " agent-steps waiting on others (dependencies), " << s.breakdowns
       << " breakdowns, " << s.blocked_waits << " agent-steps waiting for an errand a broken-down agent holds\n";
  if (s.map_changes > 0 || s.unreachable_tasks > 0)
    os << "map: " << s.map_changes << " changes applied, " << s.tables_rebuilt << " distance tables rebuilt, "
       << s.blocked_waits << " agent-steps waiting on a blocked errand, " << s.unreachable_tasks
       << " tasks dropped (every errand left closed or cut off), " << s.cut_agents
       << " agents' committed steps cut (" << s.cuts_missed << " could not be)\n";
  // Throughput capped by the task stream, not by the planner.
  if (m.at("idle_without_task_fraction") >= kTasksLimitFraction)
    os << "tasks were the limit: " << 100.0 * m.at("idle_without_task_fraction")
       << "% of agent-steps idle with no task waiting\n";
  if (m.count("no_collapse_ratio") && m.at("steps") > 500.0)
    os << "tasks per step: last 500 steps " << m.at("tasks_per_step_last_500") << ", best 500-step window "
       << m.at("tasks_per_step_best_500") << ", ratio " << m.at("no_collapse_ratio") << "\n";
  os << "tasks per 100 steps:";
  for (std::size_t k = 0; k < step_tasks_.size(); k += 100) {
    int sum = 0;
    for (std::size_t j = k; j < std::min(step_tasks_.size(), k + 100); ++j) sum += step_tasks_[j];
    os << ' ' << sum;
  }
  os << "\npeak memory " << m.at("peak_memory_mb") << " MB, collisions 0 (every window validated)";
  return os.str();
}

void RunReport::finish(const Stats& summary) {
  if (csv_) csv_->commit();
  if (plan_) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    j["solved"] = true;
    for (const auto& [k, v] : summary) j[k] = v;
    plan_->finish(j.dump());
  }
}

}  // namespace taut::cli

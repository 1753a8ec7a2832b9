#pragma once
// Shared by the runner's tests: a pipeline of the real plugins, a scripted
// task source, an observer that records everything, and the executed run
// joined into one trajectory per agent.
#include <string>
#include <vector>

#include "taut/runtime/registry.hpp"
#include "taut/runtime/runner.hpp"

namespace taut::test_support {

inline std::string pipeline_toml(int connectivity, bool smooth) {
  std::string t = std::string("[pipeline]\nplugin_path = [\"") + TAUT_PLUGIN_DIR + "\"]\n" +
                  (smooth ? "stages = [\"generator\", \"smoother\", \"resolver\"]\n" : "stages = [\"generator\"]\n") +
                  "[generator]\ntype = \"pibt8\"\nsearch = \"none\"\nconnectivity = " + std::to_string(connectivity) +
                  "\n";
  if (smooth)
    t += "[smoother]\ntype = \"string_pull\"\n[resolver]\ntype = \"sipp\"\nconnectivity = " +
         std::to_string(connectivity) + "\n";
  return t;
}

inline Registry& registry() {
  static Registry r;
  return r;
}

// A task source a user could write: fixed tasks at fixed steps.
class ScriptedSource : public TaskSource {
 public:
  explicit ScriptedSource(std::vector<Task> tasks) : tasks_(std::move(tasks)) {}
  Status start(const TaskSourceContext&) override { return Status::success(); }
  Status release(std::int64_t step, std::size_t, std::size_t, std::vector<Task>& out) override {
    for (const Task& t : tasks_)
      if (t.release_step == step) out.push_back(t);
    return Status::success();
  }

 private:
  std::vector<Task> tasks_;
};

struct Recorder : RunObserver {
  std::vector<DiscretePlan> raws;
  std::vector<std::vector<Trajectory>> windows;
  std::vector<std::int64_t> first_steps;
  std::vector<StepRecord> steps;
  std::vector<std::vector<CellId>> positions;  // after each step
  void on_window(const ExecutedWindow& w) override {
    raws.push_back(*w.raw);
    windows.push_back(*w.trajectories);
    first_steps.push_back(w.first_step);
  }
  void on_step(const StepRecord& r) override {
    steps.push_back(r);
    positions.push_back(*r.positions);
  }
  int finished() const {
    int n = 0;
    for (const auto& s : steps) n += s.tasks_finished;
    return n;
  }
  // The executed windows joined: one trajectory per agent over the run.
  std::vector<Trajectory> joined(std::size_t agents) const {
    std::vector<Trajectory> whole(agents);
    for (const auto& w : windows)
      for (std::size_t i = 0; i < agents; ++i) {
        auto& all = whole[i].waypoints;
        for (const Waypoint& p : w[i].waypoints)
          if (all.empty() || p.t > all.back().t) all.push_back(p);
      }
    return whole;
  }
};

}  // namespace taut::test_support

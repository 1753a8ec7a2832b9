#pragma once
// Shared by the execution tests: delay sources, the dependency executor
// watched for deadlocks, an assigner, and one run's inputs and outputs.
#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "run_helpers.hpp"
#include "taut/core/validator.hpp"
#include "taut/io/movingai.hpp"
#include "taut/plugin/task_assigner.hpp"
#include "taut/runtime/dependency_executor.hpp"
#include "taut/runtime/runner.hpp"

namespace taut::test_support {

// Delays at fixed steps.
class FixedDelays : public DelaySource {
 public:
  explicit FixedDelays(std::vector<DelayEvent> d) : d_(std::move(d)) {}
  void delays_at(std::int64_t step, const std::vector<std::uint8_t>& available, std::vector<DelayEvent>& out) override {
    for (const DelayEvent& e : d_)
      if (e.step == step && available[std::size_t(e.agent)]) out.push_back(e);
  }

 private:
  std::vector<DelayEvent> d_;
};

// Each available agent is delayed with probability p for 1..longest steps,
// from a hash of (seed, step, agent).
class RandomDelays : public DelaySource {
 public:
  RandomDelays(std::uint64_t seed, double p, int longest) : seed_(seed), p_(p), longest_(longest) {}
  void delays_at(std::int64_t step, const std::vector<std::uint8_t>& available, std::vector<DelayEvent>& out) override {
    for (std::size_t i = 0; i < available.size(); ++i) {
      if (!available[i]) continue;
      std::uint64_t h = (seed_ * 0x9E3779B97F4A7C15ull) ^ (std::uint64_t(step) * 0xBF58476D1CE4E5B9ull) ^
                        (std::uint64_t(i) * 0x94D049BB133111EBull);
      h ^= h >> 31;
      h *= 0xD6E8FEB86659FD93ull;
      h ^= h >> 32;
      if (double(h % 1000000) / 1e6 < p_)
        out.push_back({step, std::int32_t(i), std::int32_t(1 + (h >> 40) % std::uint64_t(longest_))});
    }
  }

 private:
  std::uint64_t seed_;
  double p_;
  int longest_;
};

// The dependency executor, watched: a step where nobody is delayed, someone
// has a committed step left and nobody moves is a deadlock.
class Watched : public Executor {
 public:
  explicit Watched(bool enforce = true) : inner_(enforce) {}
  void start(std::size_t n) override { inner_.start(n); }
  void commit(const CommittedWindow& w) override {
    inner_.commit(w);
    end_ = w.first_step + w.steps;
  }
  void advance(std::int64_t step, const std::vector<std::int64_t>& progress, const std::vector<std::uint8_t>& held,
               std::vector<std::uint8_t>& go) override {
    inner_.advance(step, progress, held, go);
    bool left = false, delayed = false, moved = false;
    for (std::size_t i = 0; i < go.size(); ++i) {
      left |= progress[i] < end_;
      delayed |= held[i] != 0;
      moved |= go[i] != 0;
    }
    if (left && !delayed && !moved) ++deadlocks;
  }
  int deadlocks = 0;
  DependencyExecutor inner_;

 private:
  std::int64_t end_ = 0;
};

// Task j (in release order) to agent j while it is free.
class OwnTask : public TaskAssigner {
 public:
  Status assign(const AssignmentView& v, std::vector<std::int32_t>& agent_of) override {
    agent_of.assign(v.tasks.size(), -1);
    for (std::size_t j = 0; j < v.tasks.size(); ++j)
      if (v.tasks[j]->id < std::int64_t(v.busy.size()) && !v.busy[std::size_t(v.tasks[j]->id)])
        agent_of[j] = std::int32_t(v.tasks[j]->id);
    return Status::success();
  }
};

struct Trial {
  Grid grid;
  std::vector<Agent> agents;
  std::vector<CellId> starts;
  Recorder rec;
  RunStats stats;
  Status status;
  std::vector<double> radii() const {
    std::vector<double> r;
    for (const Agent& a : agents) r.push_back(a.radius);
    return r;
  }
  bool executed_valid() const { return validate(grid, rec.joined(agents.size()), radii()).ok(); }
};


inline Trial fleet(const std::string& map, const std::vector<Cell>& starts, double radius = 0.35) {
  Trial r;
  r.grid = parse_movingai_map(map, "test-" + std::to_string(std::hash<std::string>{}(map)) + ".map");
  for (std::size_t i = 0; i < starts.size(); ++i) {
    r.agents.push_back({int(i), radius});
    r.starts.push_back(r.grid.id(starts[i]));
  }
  return r;
}

// One pipeline per map (its stages may keep tables of the map between runs).
inline Pipeline& pipeline(const Grid& g) {
  static std::map<std::string, Pipeline> by_map;
  const std::string key = g.name + ":" + std::to_string(g.width()) + "x" + std::to_string(g.height());
  auto it = by_map.find(key);
  if (it == by_map.end())
    it = by_map.emplace(key, Pipeline::from_string(test_support::pipeline_toml(8, true), "test.toml", registry()))
             .first;
  return it->second;
}

inline void execute(Trial& r, TaskSource& source, TaskAssigner& assigner, DelaySource* delays, Executor* executor,
             RunnerOptions o, std::int64_t steps, std::uint64_t seed = 0) {
  Runner runner(pipeline(r.grid), r.grid, source, assigner, o);
  runner.set_delays(delays);
  runner.set_executor(executor);
  r.status = runner.run(r.agents, r.starts, steps, seed, Deadline::never(), r.rec, r.stats);
}


}  // namespace taut::test_support

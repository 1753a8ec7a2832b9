// nearest: a task assigner written outside taut. Tasks keep their agents;
// each waiting task, oldest first, goes to the nearest idle agent by true
// distance to its first errand (nearest_agent finds only agents that can
// reach it).
#include <taut/plugin/descriptor.hpp>
#include <taut/plugin/task_assigner.hpp>

class NearestAssigner : public taut::TaskAssigner {
 public:
  taut::Status configure(const taut::Params& p) override {
    max_distance_ = p.get_double("max_distance", 1e9);
    if (!(max_distance_ > 0.0)) p.fail("max_distance", "must be > 0 (cells)");
    return taut::Status::success();
  }

  taut::Status assign(const taut::AssignmentView& v, std::vector<std::int32_t>& agent_of) override {
    agent_of = v.agent_of;
    std::vector<char> taken(v.positions.size(), 0);
    for (std::int32_t a : agent_of)
      if (a >= 0) taken[std::size_t(a)] = 1;
    for (std::size_t j = 0; j < agent_of.size(); ++j) {
      if (agent_of[j] >= 0) continue;
      const std::int32_t a = v.nearest_agent(
          v.tasks[j]->errands.front(),
          [&](std::int32_t i) { return !v.busy[std::size_t(i)] && !taken[std::size_t(i)]; }, max_distance_);
      if (a < 0) continue;
      agent_of[j] = a;
      taken[std::size_t(a)] = 1;
    }
    return taut::Status::success();
  }

 private:
  double max_distance_ = 1e9;
};

TAUT_REGISTER_PLUGIN(NearestAssigner, "nearest", "each waiting task to the nearest idle agent by true distance")

// every_source: a task source written outside taut. Every `every` steps it
// releases `tasks` tasks of `errands` errands each, on cells drawn (seeded by
// the run) from the free cells of the map's largest connected component, so
// every agent there can reach them.
#include <algorithm>
#include <random>

#include <taut/io/instance.hpp>
#include <taut/plugin/descriptor.hpp>
#include <taut/plugin/task_source.hpp>

class EverySource : public taut::TaskSource {
 public:
  taut::Status configure(const taut::Params& p) override {
    every_ = p.get_int("every", 4);
    if (every_ < 1) p.fail("every", "must be >= 1 (steps)");
    tasks_ = p.get_int("tasks", 2);
    if (tasks_ < 1) p.fail("tasks", "must be >= 1 (tasks per release)");
    errands_ = p.get_int("errands", 2);
    if (errands_ < 1) p.fail("errands", "must be >= 1 (errands per task)");
    return taut::Status::success();
  }

  taut::Status start(const taut::TaskSourceContext& c) override {
    rng_.seed(c.seed);  // same seed, same tasks
    const std::vector<int> comp = taut::connected_components(*c.grid);
    std::vector<std::size_t> size;
    for (int l : comp)
      if (l >= 0) {
        if (size.size() <= std::size_t(l)) size.resize(std::size_t(l) + 1, 0);
        ++size[std::size_t(l)];
      }
    if (size.empty()) return taut::Status::error(taut::Code::InputError, "every_source: the map has no free cell");
    const int largest = int(std::max_element(size.begin(), size.end()) - size.begin());
    cells_.clear();
    for (taut::CellId id = 0; id < taut::CellId(comp.size()); ++id)
      if (comp[std::size_t(id)] == largest) cells_.push_back(id);
    return taut::Status::success();
  }

  taut::Status release(std::int64_t step, std::size_t /*finished*/, std::size_t /*open*/,
                       std::vector<taut::Task>& out) override {
    if (step % every_ != 0) return taut::Status::success();
    for (std::int64_t k = 0; k < tasks_; ++k) {
      taut::Task t;  // the runner sets id and release_step
      while (std::int64_t(t.errands.size()) < errands_) t.errands.push_back(cells_[rng_() % cells_.size()]);
      out.push_back(std::move(t));  // append: keep what `out` holds
    }
    return taut::Status::success();
  }

 private:
  std::int64_t every_ = 4, tasks_ = 2, errands_ = 2;
  std::vector<taut::CellId> cells_;
  std::mt19937_64 rng_;
};

TAUT_REGISTER_PLUGIN(EverySource, "every_source", "tasks every `every` steps on the largest component's free cells")

// "lorr": the League of Robot Runners task stream. The pool holds
// numTasksReveal x team size revealed tasks; when k tasks finish, the next k
// of the file are revealed, in file order. With `repeat` (the LoRR start
// kit's rule: task i is line i modulo the file's tasks) the file starts over
// when it runs out; without, the pool shrinks.
#include <cmath>

#include "task_sources.hpp"
#include "unservable_tasks.hpp"
#include "taut/io/lorr.hpp"
#include "taut/plugin/task_source.hpp"

namespace taut {

namespace {

class LorrTaskSource : public TaskSource {
 public:
  Status configure(const Params& p) override {
    file_ = p.get_string("file", "");
    if (file_.empty()) p.fail("file", "the LoRR task file is required");
    reveal_ = p.get_double("reveal", 1.5, 0.0, 1000.0, "must be in (0, 1000] (numTasksReveal)");
    if (reveal_ == 0.0) p.fail("reveal", "must be in (0, 1000] (numTasksReveal)");
    repeat_ = p.get_bool("repeat", true);
    return Status::success();
  }
  Status start(const TaskSourceContext& c) override {
    tasks_ = read_lorr_tasks(file_, *c.grid);
    warn_unservable_tasks(*c.grid, c.starts, tasks_, file_);
    pool_ = std::size_t(std::floor(reveal_ * double(c.agents)));
    if (pool_ == 0) pool_ = 1;
    next_ = 0;
    return Status::success();
  }
  Status release(std::int64_t step, std::size_t finished, std::size_t, std::vector<Task>& out) override {
    const std::size_t k = step == 0 ? pool_ : finished;
    for (std::size_t i = 0; i < k && (repeat_ || next_ < tasks_.size()); ++i)
      out.push_back(tasks_[next_++ % tasks_.size()]);
    return Status::success();
  }

 private:
  std::string file_;
  double reveal_ = 1.5;
  bool repeat_ = true;
  std::vector<Task> tasks_;
  std::size_t pool_ = 0, next_ = 0;
};

}  // namespace

const PluginDescriptor kLorrTaskSourceDescriptor = {
    kPluginAbiVersion, TAUT_BUILD_FINGERPRINT, static_cast<int>(PluginKind::TaskSource), "lorr",
    "League of Robot Runners task file: a pool of numTasksReveal x agents revealed tasks (built in)",
    []() -> Plugin* { return new LorrTaskSource(); }};

}  // namespace taut

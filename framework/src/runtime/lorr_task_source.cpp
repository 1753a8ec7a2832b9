// "lorr": the League of Robot Runners task stream. The pool holds
// numTasksReveal x team size revealed tasks; when k tasks finish, the next k
// of the file are revealed, in file order. With `repeat` (the LoRR start
// kit's rule: task i is line i modulo the file's tasks) the file starts over
// when it runs out; without, the pool shrinks. A run's overrides (the task
// file and numTasksReveal of `taut run --problem`) replace `file` and
// `reveal`; reveal is at most 1000.
#include <cmath>

#include "task_sources.hpp"
#include "unservable_tasks.hpp"
#include "taut/io/lorr.hpp"
#include "taut/plugin/task_source.hpp"
#include "taut/runtime/lifelong_config.hpp"

namespace taut {

namespace {

class LorrTaskSource : public TaskSource {
 public:
  Status configure(const Params& p) override {
    file_ = p.get_string("file", "");  // required unless the run gives one
    reveal_ = p.get_double("reveal", 1.5);
    if (!reveal_ok(reveal_)) p.fail("reveal", reveal_bounds());
    repeat_ = p.get_bool("repeat", true);
    return Status::success();
  }
  Status start(const TaskSourceContext& c) override {
    const std::string file = c.overrides.file.value_or(file_);
    if (file.empty())
      return Status::error(Code::ConfigError, "tasks.file: the LoRR task file is required");
    const double reveal = c.overrides.reveal.value_or(reveal_);
    if (!reveal_ok(reveal))
      return Status::error(Code::InputError, "numTasksReveal " + std::to_string(reveal) + ": " + reveal_bounds());
    tasks_ = read_lorr_tasks(file, *c.grid);
    warn_unservable_tasks(*c.grid, c.starts, tasks_, file);
    pool_ = std::size_t(std::floor(reveal * double(c.agents)));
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
  static bool reveal_ok(double r) { return r > 0.0 && r <= LifelongLimits::kMaxReveal; }  // NaN fails
  static std::string reveal_bounds() {
    return "must be in (0, " + std::to_string(std::int64_t(LifelongLimits::kMaxReveal)) +
           "] (numTasksReveal: revealed tasks per agent)";
  }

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

// "timed_file": tasks with release steps from a plain text file
// (taut/io/timed_tasks.hpp). A run's override (taut run --tasks FILE)
// replaces `file`.
#include "task_sources.hpp"
#include "unservable_tasks.hpp"
#include "taut/io/timed_tasks.hpp"
#include "taut/plugin/task_source.hpp"

namespace taut {

namespace {

class TimedTaskSource : public TaskSource {
 public:
  Status configure(const Params& p) override {
    file_ = p.get_string("file", "");  // required unless the run gives one
    return Status::success();
  }
  Status start(const TaskSourceContext& c) override {
    const std::string file = c.overrides.file.value_or(file_);
    if (file.empty()) return Status::error(Code::ConfigError, "tasks.file: the timed task file is required");
    tasks_ = read_timed_tasks(file, *c.grid);
    warn_unservable_tasks(*c.grid, c.starts, tasks_, file);
    next_ = 0;
    return Status::success();
  }
  Status release(std::int64_t step, std::size_t, std::size_t, std::vector<Task>& out) override {
    while (next_ < tasks_.size() && tasks_[next_].release_step <= step) out.push_back(tasks_[next_++]);
    return Status::success();
  }

 private:
  std::string file_;
  std::vector<Task> tasks_;
  std::size_t next_ = 0;
};

}  // namespace

const PluginDescriptor kTimedTaskSourceDescriptor = {
    kPluginAbiVersion, TAUT_BUILD_FINGERPRINT, static_cast<int>(PluginKind::TaskSource), "timed_file",
    "tasks with release steps from a plain text file (built in)",
    []() -> Plugin* { return new TimedTaskSource(); }};

}  // namespace taut

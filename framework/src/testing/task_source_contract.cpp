// The task source contract suite (see task_source_contract.hpp).
#include "taut/testing/task_source_contract.hpp"

#include <deque>
#include <ostream>

#include "taut/io/map_file.hpp"
#include "taut/io/movingai.hpp"
#include "taut_testing_util.hpp"

namespace taut::testing {

namespace {

constexpr std::int64_t kSteps = 200;

// What a source released in the suite's run, in order.
struct Released {
  std::int64_t step = 0;
  int index = 0;  // among that step's tasks
  std::vector<CellId> errands;
};

struct SourceRun {
  Status status;
  std::vector<Released> tasks;
  std::int64_t dropped_at = -1;  // first step whose release() dropped what `out` held
};

std::string where(const Released& r) {
  return "task " + std::to_string(r.index) + " released at step " + std::to_string(r.step);
}

template <class F>
Status guarded(const char* what, F&& f) {
  try {
    return f();
  } catch (const Error& e) {
    return Status::error(e.code(), e.what());
  } catch (const std::exception& e) {
    return Status::error(Code::PluginError, std::string(what) + " threw: " + e.what());
  }
}

// Plays the runner: start(), then one release() per step. The team serves
// open tasks oldest first, each taking 2 steps plus 2 per errand; a call's
// `finished` counts the tasks that ended since the previous call.
SourceRun play(TaskSource& source, const Grid& grid, const TaskSourceSetup& setup) {
  SourceRun run;
  run.status = guarded("start()", [&] { return source.start({&grid, setup.map_path, setup.agents, setup.seed, {}, {}}); });
  if (!run.status.ok()) return run;
  std::deque<std::int64_t> waiting;  // service time of each open task not yet served
  std::vector<std::int64_t> serving;  // steps left of each task being served
  std::size_t finished = 0;
  Task sentinel;
  sentinel.id = -7;
  sentinel.errands = {CellId(12345)};
  for (std::int64_t step = 0; step < kSteps; ++step) {
    std::vector<Task> out{sentinel};
    run.status = guarded("release()", [&] {
      return source.release(step, finished, waiting.size() + serving.size(), out);
    });
    if (!run.status.ok()) {
      run.status.message = "at step " + std::to_string(step) + ": " + run.status.message;
      return run;
    }
    std::size_t first = 1;
    if (out.empty() || out.front().id != sentinel.id || out.front().errands != sentinel.errands) {
      if (run.dropped_at < 0) run.dropped_at = step;
      first = 0;
    }
    for (std::size_t k = first; k < out.size(); ++k) {
      run.tasks.push_back({step, int(k - first), out[k].errands});
      waiting.push_back(2 + 2 * std::int64_t(out[k].errands.size()));
    }
    finished = 0;
    for (std::size_t i = 0; i < serving.size();)
      if (--serving[i] <= 0) {
        serving[i] = serving.back();
        serving.pop_back();
        ++finished;
      } else {
        ++i;
      }
    while (serving.size() < setup.agents && !waiting.empty()) {
      serving.push_back(waiting.front());
      waiting.pop_front();
    }
  }
  return run;
}

// One run of a fresh instance, or null with the violations that stopped it.
struct Played {
  Grid grid;
  SourceRun run;
  bool ok = false;
};

Played play_fresh(const TaskSourceFactory& make, const TaskSourceSetup& setup, Violations& v) {
  Played p;
  try {
    p.grid = read_map(setup.map_path);
  } catch (const std::exception& e) {
    v.push_back(std::string("the suite cannot read the map it was given: ") + e.what());
    return p;
  }
  auto source = make_or_note(make, v);
  if (!source) return p;
  p.run = play(*source, p.grid, setup);
  if (!p.run.status.ok()) v.push_back("the run stopped: " + p.run.status.describe());
  p.ok = p.run.status.ok();
  return p;
}

std::string cells_text(const Grid& g, const std::vector<CellId>& cells) {
  std::string s = "[";
  for (CellId c : cells) {
    if (s.size() > 1) s += ' ';
    s += point_text(g.x_of(c), g.y_of(c));
  }
  return s + "]";
}

}  // namespace

void PrintTo(const TaskSourceParam& p, std::ostream* os) { *os << p.name; }

Violations check_task_source_releases(const TaskSourceFactory& make, const TaskSourceSetup& setup) {
  Violations v;
  const Played p = play_fresh(make, setup, v);
  if (p.ok && p.run.tasks.empty())
    v.push_back("released no task in the first " + std::to_string(kSteps) + " steps (" +
                std::to_string(setup.agents) + " agents on " + setup.map_path + "): a run would idle");
  return v;
}

Violations check_task_source_tasks_have_errands(const TaskSourceFactory& make, const TaskSourceSetup& setup) {
  Violations v;
  const Played p = play_fresh(make, setup, v);
  CappedViolations bad;
  for (const Released& r : p.run.tasks)
    if (r.errands.empty()) bad.add(where(r) + " has no errand (every task needs at least one)");
  bad.append_to(v, "tasks without errands");
  return v;
}

Violations check_task_source_errands_are_free_cells(const TaskSourceFactory& make, const TaskSourceSetup& setup) {
  Violations v;
  const Played p = play_fresh(make, setup, v);
  const Grid& g = p.grid;
  CappedViolations bad;
  for (const Released& r : p.run.tasks)
    for (std::size_t k = 0; k < r.errands.size(); ++k) {
      const CellId c = r.errands[k];
      if (g.free(c)) continue;
      const std::string at = "errand " + std::to_string(k) + " of " + where(r);
      if (c < 0 || c >= CellId(g.size()))
        bad.add(at + " is cell id " + std::to_string(c) + ", outside the " + std::to_string(g.width()) +
                               " x " + std::to_string(g.height()) + " map");
      else
        bad.add(at + " is " + point_text(g.x_of(c), g.y_of(c)) + ", a blocked cell, not a free one");
    }
  bad.append_to(v, "errands off the free cells");
  return v;
}

Violations check_task_source_appends(const TaskSourceFactory& make, const TaskSourceSetup& setup) {
  Violations v;
  const Played p = play_fresh(make, setup, v);
  if (p.run.dropped_at >= 0)
    v.push_back("release(" + std::to_string(p.run.dropped_at) +
                ") dropped or changed the task already in `out`: release() must append");
  return v;
}

Violations check_task_source_deterministic(const TaskSourceFactory& make, const TaskSourceSetup& setup) {
  Violations v;
  const Played a = play_fresh(make, setup, v);
  const Played b = play_fresh(make, setup, v);
  if (!a.ok || !b.ok) return v;
  const std::string who = "a second instance started with the same context (seed " + std::to_string(setup.seed) +
                          ") and called the same way ";
  const std::size_t n = std::min(a.run.tasks.size(), b.run.tasks.size());
  for (std::size_t k = 0; k < n; ++k) {
    const Released &x = a.run.tasks[k], &y = b.run.tasks[k];
    if (x.step != y.step)
      return {who + "released its task " + std::to_string(k) + " at step " + std::to_string(y.step) +
              ", the first at step " + std::to_string(x.step)};
    if (x.errands != y.errands)
      return {who + "released other errands for " + where(x) + ": " + cells_text(a.grid, y.errands) +
              " instead of " + cells_text(a.grid, x.errands)};
  }
  if (a.run.tasks.size() != b.run.tasks.size())
    v.push_back(who + "released " + std::to_string(b.run.tasks.size()) + " tasks in " + std::to_string(kSteps) +
                " steps, the first " + std::to_string(a.run.tasks.size()));
  return v;
}

bool link_TaskSourceContract() { return true; }

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(TaskSourceContract);

TEST_P(TaskSourceContract, ReleasesTasks) {
  expect_none(check_task_source_releases(GetParam().make, GetParam().setup));
}
TEST_P(TaskSourceContract, EveryTaskHasAnErrand) {
  expect_none(check_task_source_tasks_have_errands(GetParam().make, GetParam().setup));
}
TEST_P(TaskSourceContract, ErrandsAreFreeCells) {
  expect_none(check_task_source_errands_are_free_cells(GetParam().make, GetParam().setup));
}
TEST_P(TaskSourceContract, ReleaseAppends) {
  expect_none(check_task_source_appends(GetParam().make, GetParam().setup));
}
TEST_P(TaskSourceContract, SameSeedSameTasks) {
  expect_none(check_task_source_deterministic(GetParam().make, GetParam().setup));
}

}  // namespace taut::testing

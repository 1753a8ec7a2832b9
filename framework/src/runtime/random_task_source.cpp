// "random": a seeded random task stream. Either `rate` tasks per step
// (fractions accumulate) or, with `pool` > 0, enough tasks to keep `pool`
// unfinished ones. Each task has `errands` errand cells drawn uniformly from
// the map's `E` and `S` cells, or, if it has none, from the free cells of its
// largest connected component. Bounds (LifelongLimits): rate <= 10000, pool
// <= 1000000, errands <= 1000; a run's overrides (taut run --rate, --errands)
// replace the keys and are held to the same bounds.
#include <algorithm>
#include <random>

#include "../io/text_file.hpp"
#include "task_sources.hpp"
#include "taut/io/instance.hpp"
#include "taut/plugin/task_source.hpp"
#include "taut/runtime/lifelong_config.hpp"

namespace taut {

namespace {

// `E` and `S` cells of a MovingAI map file ("" or unreadable: none).
std::vector<CellId> station_cells(const std::string& path, const Grid& grid) {
  std::vector<CellId> out;
  if (path.empty()) return out;
  std::string text;
  try {
    text = io_detail::read_text_file(path);
  } catch (const Error&) {
    return out;
  }
  const auto lines = io_detail::split_lines(text);
  std::size_t k = 0;
  while (k < lines.size() && lines[k] != "map") ++k;
  for (int y = 0; y < grid.height() && k + 1 + std::size_t(y) < lines.size(); ++y) {
    const std::string_view row = lines[k + 1 + std::size_t(y)];
    for (int x = 0; x < grid.width() && x < int(row.size()); ++x)
      if ((row[std::size_t(x)] == 'E' || row[std::size_t(x)] == 'S') && grid.free(x, y))
        out.push_back(grid.id(x, y));
  }
  return out;
}

class RandomTaskSource : public TaskSource {
 public:
  Status configure(const Params& p) override {
    using L = LifelongLimits;
    rate_ = p.get_double("rate", 1.0);
    if (const std::string e = rate_error(rate_); !e.empty()) p.fail("rate", e);
    pool_ = p.get_int("pool", 0);
    if (pool_ < 0 || pool_ > L::kMaxPool)
      p.fail("pool", "must be in [0, " + std::to_string(L::kMaxPool) + "] (open tasks; 0: use rate)");
    errands_ = p.get_int("errands", 2);
    if (const std::string e = errands_error(errands_); !e.empty()) p.fail("errands", e);
    if (rate_ == 0.0 && pool_ == 0) p.fail("rate", "rate and pool are both 0: no task would come");
    return Status::success();
  }
  Status start(const TaskSourceContext& c) override {
    const TaskSourceOverrides& o = c.overrides;
    if (o.rate) {
      if (const std::string e = rate_error(*o.rate); !e.empty())
        return Status::error(Code::UsageError, "rate " + std::to_string(*o.rate) + ": " + e);
      rate_ = *o.rate;
      if (rate_ == 0.0 && pool_ == 0)
        return Status::error(Code::UsageError, "rate 0 without a pool: no task would come");
    }
    if (o.errands) {
      if (const std::string e = errands_error(*o.errands); !e.empty())
        return Status::error(Code::UsageError, "errands " + std::to_string(*o.errands) + ": " + e);
      errands_ = *o.errands;
    }
    owed_ = 0.0;
    rng_.seed(c.seed * 0x9E3779B97F4A7C15ull + 0x7A5C);
    const std::vector<CellId> largest = largest_component(*c.grid);  // ascending
    if (largest.empty()) return Status::error(Code::InputError, "random tasks: the map has no free cell");
    for (CellId s : station_cells(c.map_path, *c.grid))
      if (std::binary_search(largest.begin(), largest.end(), s)) cells_.push_back(s);
    if (cells_.empty()) cells_ = largest;
    return Status::success();
  }
  Status release(std::int64_t, std::size_t, std::size_t open, std::vector<Task>& out) override {
    std::int64_t k = 0;
    if (pool_ > 0) {
      k = std::max<std::int64_t>(0, pool_ - std::int64_t(open));
    } else {
      owed_ += rate_;
      k = std::int64_t(owed_);
      owed_ -= double(k);
    }
    for (std::int64_t i = 0; i < k; ++i) {
      Task t;
      CellId last = kNoCell;
      while (std::int64_t(t.errands.size()) < errands_) {
        const CellId c = cells_[below(cells_.size())];
        if (c == last && cells_.size() > 1) continue;  // no errand twice in a row
        t.errands.push_back(c);
        last = c;
      }
      out.push_back(std::move(t));
    }
    return Status::success();
  }

 private:
  static std::string rate_error(double rate) {
    if (rate >= 0.0 && rate <= LifelongLimits::kMaxRate) return {};  // NaN fails both
    return "must be in [0, " + std::to_string(std::int64_t(LifelongLimits::kMaxRate)) + "] (tasks per step)";
  }
  static std::string errands_error(std::int64_t errands) {
    if (errands >= 1 && errands <= LifelongLimits::kMaxErrands) return {};
    return "must be in [1, " + std::to_string(LifelongLimits::kMaxErrands) + "] (errands per task)";
  }

  // Uniform in [0, n) by rejection, the same with every standard library.
  std::size_t below(std::size_t n) {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t v;
    do v = rng_();
    while (v >= limit);
    return std::size_t(v % n);
  }

  double rate_ = 1.0, owed_ = 0.0;
  std::int64_t pool_ = 0, errands_ = 2;
  std::vector<CellId> cells_;
  std::mt19937_64 rng_;
};

}  // namespace

const PluginDescriptor kRandomTaskSourceDescriptor = {
    kPluginAbiVersion, TAUT_BUILD_FINGERPRINT, static_cast<int>(PluginKind::TaskSource), "random",
    "seeded random tasks: a rate per step or a pool size, errands on E/S cells or free cells (built in)",
    []() -> Plugin* { return new RandomTaskSource(); }};

}  // namespace taut

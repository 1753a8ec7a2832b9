// The graph source contract suite (see graph_source_contract.hpp).
#include "taut/testing/graph_source_contract.hpp"

#include <chrono>
#include <ostream>

#include "taut_testing_util.hpp"

namespace taut::testing {

namespace {

struct Outcome {
  Status status;
  Grid grid;
  double seconds = 0.0;
};

Outcome run(GraphSource& s, const GraphRequest& request, const Deadline& deadline) {
  Outcome o;
  const auto t = std::chrono::steady_clock::now();
  try {
    o.status = s.build(request, o.grid, deadline);
  } catch (const Error& e) {
    o.status = Status::error(e.code(), e.what());
  } catch (const std::exception& e) {
    o.status = Status::error(Code::PluginError, std::string("build() threw: ") + e.what());
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  return o;
}

void check_grid(const std::string& at, const Grid& g, Violations& v) {
  if (g.width() <= 0 || g.height() <= 0) {
    v.push_back(at + "built a " + std::to_string(g.width()) + " x " + std::to_string(g.height()) + " grid");
    return;
  }
  bool any_free = false;
  for (CellId c = 0; c < static_cast<CellId>(g.size()) && !any_free; ++c) any_free = g.free(c);
  if (!any_free) v.push_back(at + "built a grid with no free cell");
  if (!(g.frame.resolution > 0.0))
    v.push_back(at + "built a grid whose world frame has resolution " + std::to_string(g.frame.resolution));
}

std::string grid_difference(const Grid& a, const Grid& b) {
  if (a.width() != b.width() || a.height() != b.height())
    return std::to_string(b.width()) + " x " + std::to_string(b.height()) + " instead of " +
           std::to_string(a.width()) + " x " + std::to_string(a.height());
  for (CellId c = 0; c < static_cast<CellId>(a.size()); ++c)
    if (a.free(c) != b.free(c))
      return "cell " + point_text(a.x_of(c), a.y_of(c)) + " is " + (b.free(c) ? "free" : "blocked") + " instead of " +
             (a.free(c) ? "free" : "blocked");
  return {};
}

}  // namespace

void PrintTo(const GraphSourceParam& p, std::ostream* os) { *os << p.name; }

Violations check_graph_source_builds(const GraphSourceFactory& make, const GraphRequest& request) {
  Violations v;
  auto s = make_or_note(make, v);
  if (!s) return v;
  const Outcome o = run(*s, request, Deadline::in_seconds(60));
  if (!o.status.ok()) v.push_back("build() failed: " + o.status.describe());
  else check_grid("", o.grid, v);
  return v;
}

Violations check_graph_source_deterministic(const GraphSourceFactory& make, const GraphRequest& request) {
  Violations v;
  auto a = make_or_note(make, v), b = make_or_note(make, v);
  if (!a || !b) return v;
  const Outcome first = run(*a, request, Deadline::in_seconds(60));
  const Outcome again = run(*a, request, Deadline::in_seconds(60));
  const Outcome other = run(*b, request, Deadline::in_seconds(60));
  if (std::string d = grid_difference(first.grid, again.grid); !d.empty())
    v.push_back("a second build of one instance differs: " + d);
  if (std::string d = grid_difference(first.grid, other.grid); !d.empty())
    v.push_back("a second instance built another grid: " + d);
  return v;
}

Violations check_graph_source_expired_deadline(const GraphSourceFactory& make, const GraphRequest& request) {
  Violations v;
  auto s = make_or_note(make, v);
  if (!s) return v;
  // No time bound: reading a map is the whole job and takes what the file
  // takes; the source must only end well (ok with a grid, or Timeout).
  const Outcome o = run(*s, request, Deadline(Deadline::Clock::now() - std::chrono::seconds(1)));
  if (!o.status.ok() && o.status.code != Code::Timeout)
    v.push_back("an expired deadline must give ok or Timeout, got " + o.status.describe());
  if (o.status.ok()) check_grid("with an expired deadline: ", o.grid, v);
  return v;
}

Violations check_graph_source_missing_map(const GraphSourceFactory& make, const GraphRequest& request) {
  Violations v;
  auto s = make_or_note(make, v);
  if (!s) return v;
  GraphRequest missing = request;
  missing.map_path = "/nonexistent/taut-contract/missing.map";
  const Outcome o = run(*s, missing, Deadline::in_seconds(60));
  if (!o.status.ok() && o.status.code != Code::InputError)
    v.push_back("a map path that does not exist must be an input error (code 30), got " + o.status.describe());
  return v;
}

bool link_GraphSourceContract() { return true; }

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(GraphSourceContract);

TEST_P(GraphSourceContract, BuildsAGridWithFreeCells) {
  expect_none(check_graph_source_builds(GetParam().make, GetParam().request));
}
TEST_P(GraphSourceContract, SameGridOnTwoBuilds) {
  expect_none(check_graph_source_deterministic(GetParam().make, GetParam().request));
}
TEST_P(GraphSourceContract, ExpiredDeadlineEndsWell) {
  expect_none(check_graph_source_expired_deadline(GetParam().make, GetParam().request));
}
TEST_P(GraphSourceContract, MissingMapIsAnInputError) {
  expect_none(check_graph_source_missing_map(GetParam().make, GetParam().request));
}

}  // namespace taut::testing

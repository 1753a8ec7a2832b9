#include "pibt8.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "lacam.hpp"
#include "move_table.hpp"
#include "priorities.hpp"
#include "refiner.hpp"
#include "taut/io/memory_limit.hpp"
#include "taut/plugin/descriptor.hpp"

namespace taut::pibt8 {

namespace {
std::string cell_text(const Grid& g, CellId c) {
  std::string s = "(";
  s += std::to_string(g.x_of(c));
  s += ", ";
  s += std::to_string(g.y_of(c));
  s += ")";
  return s;
}
// Cells expanded so far in the distinct tables of a query.
double cells_expanded(std::vector<const DistanceTable*> tables) {
  std::sort(tables.begin(), tables.end());
  tables.erase(std::unique(tables.begin(), tables.end()), tables.end());
  double n = 0.0;
  for (const DistanceTable* t : tables) n += double(t->expanded());
  return n;
}
double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
// Runs the refiner on a solved plan and reports it.
void refine_plan(const GridMoves& moves, const MoveTable& collisions,
                 const std::vector<CellId>& goals, const std::vector<const DistanceTable*>& tables,
                 const RefineOptions& options, const Deadline& until,
                 std::vector<Configuration>& configs, Stats& stats) {
  const auto t0 = std::chrono::steady_clock::now();
  const PlanMeasures before = measure_plan(moves, goals, configs);
  const RefineResult r = Refiner(moves, collisions, goals, tables, options).refine(configs, until);
  const PlanMeasures after = measure_plan(moves, goals, configs);
  stats["refine_ms"] = ms_since(t0);
  stats["refine_iterations"] = double(r.iterations);
  stats["refine_accepted"] = double(r.accepted);
  stats["refine_improved"] = double(r.improved);
  stats["refine_expansions"] = double(r.expansions);
  stats["refine_cost_before"] = double(before.cost);
  stats["refine_cost_after"] = double(after.cost);
  stats["first_sum_of_costs"] = double(before.sum_of_costs);
  stats["first_length"] = before.length;
  stats["raw_sum_of_costs"] = double(after.sum_of_costs);
  stats["raw_length"] = after.length;
}
Status deadline_status(const Deadline& d, const std::string& what) {
  return Status::error(d.cancelled() ? Code::Cancelled : Code::Timeout, "deadline passed " + what);
}
}  // namespace

Status Pibt8Generator::configure(const Params& params) {
  const std::int64_t conn = params.get_int("connectivity", options_.connectivity);
  if (conn != 4 && conn != 8)
    params.fail("connectivity", "must be 4 or 8, not " + std::to_string(conn));
  const std::string search =
      params.get_string("search", options_.search == Search::Lacam ? "lacam" : "none");
  if (search != "lacam" && search != "none")
    params.fail("search", "must be \"lacam\" or \"none\", not \"" + search + "\"");
  const std::int64_t cap = params.get_int("max_steps", options_.max_steps);
  if (cap < 0)
    params.fail("max_steps",
                "must be >= 0 (0 picks a cap from the map), not " + std::to_string(cap));
  const std::int64_t nodes = params.get_int("max_nodes", options_.max_nodes);
  if (nodes < 0)
    params.fail("max_nodes",
                "must be >= 0 (0 picks a cap from search_mb), not " + std::to_string(nodes));
  // Budgets in MB: finite and at most kMaxBudgetMb, so that bytes fit 64 bits.
  const std::string mb_range = "must be a number of MB in [0, " + std::to_string(std::int64_t(kMaxBudgetMb)) + "]";
  const double search_mb = params.get_double("search_mb", options_.search_mb, 0.0, kMaxBudgetMb, mb_range);
  if (!(search_mb > 0.0)) params.fail("search_mb", "must be > 0");
  options_.table_threads = static_cast<int>(params.get_int("table_threads", options_.table_threads, 0, 4096,
                                                           "must be in [0, 4096] (0: one per core)"));
  const double cache_mb = params.get_double("table_cache_mb", options_.table_cache_mb, 0.0, kMaxBudgetMb, mb_range);
  options_.connectivity = int(conn);
  options_.search = search == "lacam" ? Search::Lacam : Search::None;
  options_.max_steps = cap;
  options_.max_nodes = nodes;
  options_.search_mb = search_mb;
  options_.seed = params.get_int("seed", options_.seed);
  options_.table_cache_mb = cache_mb;
  options_.eager_tables = params.get_bool("eager_tables", options_.eager_tables);
  options_.anytime = params.get_bool("anytime", options_.anytime);
  options_.anytime_seconds = params.get_double("anytime_seconds", options_.anytime_seconds);
  if (options_.anytime && options_.search != Search::Lacam)
    params.fail("anytime", "needs search = \"lacam\" (LaCAM* improves LaCAM's solution)");
  if (!(options_.anytime_seconds >= 0.0))
    params.fail("anytime_seconds", "must be >= 0 (0: until the time limit or max_nodes)");
  options_.refine = params.get_bool("refine", options_.refine);
  if (options_.refine && options_.search != Search::Lacam)
    params.fail("refine", "needs search = \"lacam\" (the refiner improves LaCAM's solution)");
  const std::int64_t group = params.get_int("refine_group", options_.refine_group);
  if (group < 1 || group > 1000000) params.fail("refine_group", "must be in 1 .. 1000000");
  options_.refine_group = int(group);
  options_.refine_iterations = params.get_int("refine_iterations", options_.refine_iterations);
  if (options_.refine_iterations < 0)
    params.fail("refine_iterations", "must be >= 0 (0: until anytime_seconds or the time limit)");
  options_.refine_expansions = params.get_int("refine_expansions", options_.refine_expansions);
  if (options_.refine_expansions < 1) params.fail("refine_expansions", "must be >= 1");
  options_.clearing = params.get_bool("clearing", options_.clearing);
  options_.waiting = params.get_bool("waiting", options_.waiting);
  options_.swap = params.get_bool("swap", options_.swap);
  const std::string order = params.get_string("candidate_order", options_.straight ? "straight" : "distance");
  if (order != "distance" && order != "straight")
    params.fail("candidate_order", "must be \"distance\" or \"straight\", not \"" + order + "\"");
  options_.straight = order == "straight";
  options_.fallback_steps = params.get_int("fallback_steps", options_.fallback_steps);
  if (options_.fallback_steps < 0) params.fail("fallback_steps", "must be >= 0 (0: no fallback)");
  options_.guidance = params.get_bool("guidance", options_.guidance);
  options_.guide.contraflow = params.get_double("guidance_contraflow", options_.guide.contraflow);
  if (!(options_.guide.contraflow >= 0.0)) params.fail("guidance_contraflow", "must be >= 0");
  options_.guide.vertex = params.get_double("guidance_vertex", options_.guide.vertex);
  if (!(options_.guide.vertex >= 0.0)) params.fail("guidance_vertex", "must be >= 0");
  const std::int64_t refresh = params.get_int("guidance_refresh", options_.guide.refresh);
  if (refresh < 0) params.fail("guidance_refresh", "must be >= 0, not " + std::to_string(refresh));
  options_.guide.refresh = int(std::min<std::int64_t>(refresh, 1 << 30));
  options_.guide.expansions = params.get_int("guidance_expansions", options_.guide.expansions);
  if (options_.guide.expansions < 0) params.fail("guidance_expansions", "must be >= 0 (0: no cap)");
  options_.guide.weight = params.get_double("guidance_weight", options_.guide.weight);
  if (!(options_.guide.weight >= 1.0 && options_.guide.weight <= 10.0))
    params.fail("guidance_weight", "must be in [1, 10]");
  options_.guide.cap = params.get_double("guidance_cap", options_.guide.cap);
  if (!(options_.guide.cap >= 0.0 && options_.guide.cap <= 1e6))
    params.fail("guidance_cap", "must be in [0, 1e6]");
  options_.guide.one_way = params.get_double("guidance_one_way", options_.guide.one_way);
  if (!(options_.guide.one_way >= 0.0 && options_.guide.one_way <= 1000.0))
    params.fail("guidance_one_way", "must be in [0, 1000]");
  // The bands of guidance_one_way's soft lane cost (the hard one-way lanes
  // are the problem's: [pipeline] one_way_corridors, in query.lanes).
  const std::int64_t rows = params.get_int("guidance_lane_rows", options_.guide.lane_rows);
  if (rows < 1 || rows > 1000000) params.fail("guidance_lane_rows", "must be in 1 .. 1000000");
  options_.guide.lane_rows = int(rows);
  const std::int64_t columns = params.get_int("guidance_lane_columns", options_.guide.lane_columns);
  if (columns < 1 || columns > 1000000) params.fail("guidance_lane_columns", "must be in 1 .. 1000000");
  options_.guide.lane_columns = int(columns);
  options_.guide.crowd = params.get_double("guidance_crowd", options_.guide.crowd);
  if (!(options_.guide.crowd >= 0.0 && options_.guide.crowd <= 1000.0))
    params.fail("guidance_crowd", "must be in [0, 1000]");
  options_.guide.crowd_threshold = params.get_double("crowd_threshold", options_.guide.crowd_threshold);
  if (!(options_.guide.crowd_threshold >= 0.0 && options_.guide.crowd_threshold < 1.0))
    params.fail("crowd_threshold", "must be in [0, 1)");
  const std::int64_t radius = params.get_int("crowd_radius", options_.guide.crowd_radius);
  if (radius < 0 || radius > 100) params.fail("crowd_radius", "must be in 0 .. 100");
  options_.guide.crowd_radius = int(radius);
  return Status::success();
}

std::int64_t Pibt8Generator::step_cap(const Grid& grid, double longest_distance) const {
  if (options_.max_steps > 0) return options_.max_steps;
  return 8 * (std::int64_t(grid.width()) + grid.height()) +
         4 * std::int64_t(std::ceil(longest_distance));
}

namespace {
// Stale tables (DistanceCache::refresh_stale) searched again per query: a
// few hundred milliseconds of eager tables on a 500 x 140 map.
constexpr std::size_t kStaleTablesPerQuery = 512;
}  // namespace

Status Pibt8Generator::fetch_tables(const Problem& problem, int connectivity,
                                    const Deadline& deadline,
                                    std::vector<const DistanceTable*>& tables, double& longest,
                                    Stats& stats) {
  const Grid& grid = problem.grid;
  const Query& query = problem.query;
  const auto t0 = std::chrono::steady_clock::now();
  const Lanes& lanes = query.lanes;
  const std::size_t repaired = cache_.map_repaired(), dropped = cache_.map_dropped();
  cache_.attach(grid, connectivity, lanes);
  // Tables the map's changes touched (the runner closes and reopens cells).
  stats["distance_tables_repaired"] = double(cache_.map_repaired() - repaired);
  stats["distance_tables_dropped"] = double(cache_.map_dropped() - dropped);
  if (const CellId cut = cache_.moves().cut_off(); cut != kNoCell)
    return Status::error(Code::InputError,
                         "one_way_corridors with lane_rows = " +
                             std::to_string(std::max(lanes.rows, 0)) +
                             ", lane_columns = " + std::to_string(std::max(lanes.columns, 0)) +
                             " cut the map: cell " + cell_text(grid, cut) +
                             " cannot reach, or be reached from, the rest of its region "
                             "(a one-wide dead end, or lanes out of step with the aisles)");
  cache_.begin_query();
  const std::size_t refreshed = cache_.refresh_stale(query.goals, query.starts, kStaleTablesPerQuery);
  stats["distance_tables_dropped"] += double(refreshed);
  stats["distance_tables_stale"] = double(cache_.stale());
  // Refuse up front only what cannot fit: the tables kept, plus what a new
  // table holds before it searches (eager tables: all they will hold).
  const std::size_t budget = table_budget();
  const unsigned threads =
      options_.table_threads > 0 ? unsigned(options_.table_threads) : available_cpus();
  std::size_t needed = 0;
  if (!cache_.reserve(query.goals, budget, needed, options_.eager_tables ? threads : 0))
    return tables_do_not_fit(problem, needed, "before any search");
  tables.assign(query.size(), nullptr);
  longest = 0.0;
  int built = 0;
  for (std::size_t i = 0; i < query.size(); ++i) {
    bool fresh = false;
    tables[i] = &cache_.get(query.goals[i], fresh);
    built += fresh;
  }
  if (Status st = cache_.prefetch(query.goals, query.starts, threads, deadline, options_.eager_tables);
      !st.ok())
    return st;
  // Searched as far as the starts, the tables hold the least this query
  // needs: refuse it only if that does not fit.
  cache_.evict(budget);
  if (cache_.bytes() > budget)
    return tables_do_not_fit(problem, cache_.bytes(), "searched only as far as the agents' starts");
  for (std::size_t i = 0; i < query.size(); ++i) {
    if (!tables[i]->reachable(query.starts[i]))
      return Status::error(Code::NoSolution,
                           "agent " + std::to_string(query.agents[i].id) + ": goal " +
                               cell_text(grid, query.goals[i]) + " is unreachable from start " +
                               cell_text(grid, query.starts[i]) + " with " +
                               std::to_string(connectivity) + "-connected moves");
    longest = std::max(longest, tables[i]->cells(query.starts[i]));
  }
  stats["distance_tables"] = built;
  stats["distance_tables_reused"] = double(query.size()) - built;
  stats["distance_table_ms"] = ms_since(t0);
  stats["distance_cells_prefetched"] = cells_expanded(tables);
  return Status::success();
}

std::size_t Pibt8Generator::table_budget() const {
  return std::size_t(options_.table_cache_mb * 1048576.0);
}

Status Pibt8Generator::tables_do_not_fit(const Problem& problem, std::size_t bytes,
                                         const std::string& when) const {
  return Status::error(Code::OutOfMemory,
                       "the distance tables of this query (" + std::to_string(problem.query.size()) +
                           " agents on " + std::to_string(problem.grid.width()) + " x " +
                           std::to_string(problem.grid.height()) + " cells) need " +
                           std::to_string(bytes / 1048576 + 1) + " MB " + when +
                           ", more than table_cache_mb = " +
                           std::to_string(std::int64_t(options_.table_cache_mb)));
}

Status Pibt8Generator::generate(const Problem& problem, DiscretePlan& out, const Deadline& deadline,
                                Stats& stats) {
  const bool fallback = options_.connectivity == 8 && options_.search == Search::Lacam &&
                        problem.query.horizon == 0 && options_.fallback_steps > 0;
  const std::int64_t calls =
      fallback ? std::max<std::int64_t>(
                     1, options_.fallback_steps / std::int64_t(std::max<std::size_t>(1, problem.query.size())))
               : 0;
  bool capped = false;
  Status st = plan(problem, options_.connectivity, calls, out, deadline, stats, capped);
  stats["fallback_connectivity"] = 0.0;
  if (!capped) return st;
  log().info("pibt8: no 8-connected solution after {} PIBT calls: searching with 4-connected moves",
             calls);
  const double first_ms = stats["pibt_ms"] + stats["distance_table_ms"];
  st = plan(problem, 4, 0, out, deadline, stats, capped);
  stats["fallback_connectivity"] = 4.0;
  stats["fallback_after_ms"] = first_ms;
  return st;
}

Status Pibt8Generator::plan(const Problem& problem, int connectivity, std::int64_t max_calls,
                            DiscretePlan& out, const Deadline& deadline, Stats& stats,
                            bool& capped) {
  capped = false;
  const Grid& grid = problem.grid;
  const Query& query = problem.query;
  const auto t_begin = std::chrono::steady_clock::now();
  out.configs.clear();
  out.reached_goals = false;
  try {
    check_query(grid, query);
  } catch (const Error& e) {
    return Status::error(e.code(), e.what());
  }
  out.configs.push_back(query.starts);
  std::vector<const DistanceTable*> tables;
  double longest = 0.0;  // cells
  if (Status st = fetch_tables(problem, connectivity, deadline, tables, longest, stats); !st.ok())
    return st;

  // Every pair is checked at twice the largest radius: safe for all pairs.
  const MoveTable collisions(2.0 * query.max_radius());
  const std::uint64_t seed =
      query.seed * 0x9E3779B97F4A7C15ull ^ (std::uint64_t(options_.seed) + 0x632BE59BD9B4E019ull);
  PibtOptions rules;
  rules.disk_rule = options_.disk_rule;
  rules.waiting = options_.waiting;
  rules.clearing = options_.clearing;
  rules.swap = options_.swap;
  rules.straight = options_.straight;
  Pibt pibt(cache_.moves(), collisions, query.goals, tables, seed, rules);
  const Priorities priorities(query.starts, tables, query.goals);

  const auto t0 = std::chrono::steady_clock::now();
  Status status = Status::success();
  const bool lacam = query.horizon == 0 && options_.search == Search::Lacam;
  if (lacam && query.any_held())
    return Status::error(Code::ConfigError,
                         "pibt8: search = \"lacam\" cannot keep held agents in place (Query::held); "
                         "plan windows (horizon > 0) or set search = \"none\"");
  if (lacam) {
    Lacam lacam(pibt, cache_.moves(), priorities, query.goals, seed);
    LacamResult result;
    LacamLimits limits;
    limits.max_depth = options_.max_steps;
    limits.max_nodes = options_.max_nodes;
    limits.max_bytes = std::size_t(options_.search_mb * 1048576.0);
    limits.anytime = options_.anytime;
    limits.max_pibt_calls = max_calls;
    limits.relieve = [&] { return cache_.relieve(table_budget()); };
    Deadline improve_until = Deadline::never();
    if (options_.anytime_seconds > 0.0)
      improve_until = Deadline(t_begin + std::chrono::duration_cast<Deadline::Clock::duration>(
                                             std::chrono::duration<double>(options_.anytime_seconds)),
                               deadline.cancel_flag());
    // With the refiner, LaCAM* stops at its first solution and the refiner
    // has the rest of the budget.
    limits.improve_until =
        options_.refine ? Deadline(Deadline::Clock::time_point::min()) : improve_until;
    status = lacam.search(query.starts, limits, deadline, result);
    capped = max_calls > 0 && result.out_of_budget && !result.solved &&
             result.pibt_calls >= max_calls;
    if (result.out_of_budget)
      log().info("pibt8: LaCAM stopped at its budget ({} configurations, {:.0f} MB)", result.nodes,
                 double(result.bytes) / 1048576.0);
    out.configs = std::move(result.path);
    stats["lacam_nodes"] = double(result.nodes);
    stats["lacam_backtracks"] = double(result.backtracks);
    stats["lacam_revisits"] = double(result.revisits);
    stats["lacam_mb"] = double(result.bytes) / 1048576.0;
    stats["pibt_calls"] = double(result.pibt_calls);
    if (options_.anytime && result.solved) {
      stats["lacam_cost"] = double(result.cost);
      stats["lacam_first_cost"] = double(result.first_cost);
      stats["lacam_cost_bound"] = double(result.cost_bound);
      stats["first_solution_ms"] = result.first_solution_ms;
      stats["first_sum_of_costs"] = double(result.first_sum_of_costs);
      stats["first_length"] = result.first_length;
      stats["raw_sum_of_costs"] = double(result.sum_of_costs);
      stats["raw_length"] = result.length;
      stats["improvements"] = double(result.improvements);
      stats["lacam_rewirings"] = double(result.rewirings);
      stats["lacam_optimal"] = result.exhausted ? 1.0 : 0.0;
    }
    if (options_.refine && result.solved && status.ok()) {
      if (!options_.anytime) stats["first_solution_ms"] = ms_since(t0);
      const Deadline& until =
          improve_until.time_point() < deadline.time_point() ? improve_until : deadline;
      RefineOptions ro{options_.refine_group, options_.refine_iterations,
                       options_.refine_expansions, seed};
      refine_plan(cache_.moves(), collisions, query.goals, tables, ro, until, out.configs, stats);
    }
  } else {
    // Plain PIBT, one configuration per step: exactly `horizon` steps in a
    // window, else until every agent is at its goal or the step cap.
    const std::int64_t limit = query.horizon > 0 ? query.horizon : step_cap(grid, longest);
    PriorityValues values = priorities.initial();
    if (query.waited.size() == query.size())  // priorities carried over between windows
      for (std::size_t i = 0; i < query.size(); ++i)
        if (query.starts[i] != query.goals[i]) values[i] += float(query.waited[i]);
    std::vector<std::int32_t> order;
    Configuration next;
    // Held agents stay in their start cells: fixed before the others plan.
    std::vector<Constraint> stay;
    for (std::size_t i = 0; i < query.size(); ++i)
      if (query.is_held(i)) stay.push_back({std::int32_t(i), query.starts[i]});
    std::int64_t all_waits = 0;
    if (options_.guidance && query.horizon > 0) {
      const auto tg = std::chrono::steady_clock::now();
      guidance_.attach(cache_.moves(), query.size(), options_.guide);
      guidance_.advance(query.starts.data());
      if (options_.guide.crowd > 0.0)
        crowds_.measure(grid, query.starts, options_.guide.crowd_radius);
      const GuidanceStats gs = guidance_.update(query.starts.data(), query.goals, tables,
                                                options_.guide.crowd > 0.0 ? &crowds_ : nullptr);
      pibt.set_guidance(&guidance_);
      stats["guide_paths"] = double(gs.paths);
      stats["guide_expansions"] = double(gs.expansions);
      stats["guide_fallbacks"] = double(gs.fallbacks);
      stats["guide_deferred"] = double(gs.deferred);
      stats["guide_ms"] = ms_since(tg);
    }
    for (std::int64_t step = 0; step < limit; ++step) {
      if (query.horizon == 0 && out.configs.back() == query.goals) break;
      if (deadline.expired()) {
        status = deadline_status(deadline, "after " + std::to_string(step) + " steps");
        break;
      }
      Priorities::order(values, order);
      if (!pibt.next(out.configs.back(), order, stay, next)) {
        if (stay.empty()) return Status::error(Code::InternalError, "pibt8: an unconstrained step failed");
        next = out.configs.back();  // no step around the held agents: everyone waits, always safe
        ++all_waits;
      }
      priorities.advance(values, next);
      if (options_.guidance && query.horizon > 0) guidance_.advance(next.data());
      out.configs.push_back(next);
      if (!cache_.relieve(table_budget()))
        return tables_do_not_fit(problem, cache_.bytes(), "to plan one step after they were searched again");
    }
    stats["pibt_calls"] = double(out.steps());
    stats["held_agents"] = double(stay.size());
    stats["held_all_waits"] = double(all_waits);
  }
  out.reached_goals = out.configs.back() == query.goals;
  std::size_t short_of_goal = 0;
  for (std::size_t i = 0; i < query.size(); ++i)
    short_of_goal += out.configs.back()[i] != query.goals[i];
  stats["agents_short"] = double(short_of_goal);
  stats["pibt_steps"] = double(out.steps());
  stats["pibt_ms"] = ms_since(t0);
  stats["distance_table_mb"] = double(cache_.bytes()) / 1048576.0;
  stats["distance_table_resets"] = double(cache_.resets());
  stats["distance_cells_expanded"] = cells_expanded(tables);
  if (status.ok() && !out.reached_goals && query.horizon == 0)
    log().info("pibt8: stopped after {} steps with agents away from their goals", out.steps());
  return status;
}

}  // namespace taut::pibt8

TAUT_REGISTER_PLUGIN(taut::pibt8::Pibt8Generator, "pibt8",
                     "PIBT on the 8- or 4-connected grid with disk-safe moves, searched by LaCAM")

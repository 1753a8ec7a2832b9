#include "report_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

namespace taut::cli {

namespace {

double stage_ms(const ResultRow& row, const std::string& stage) {
  std::istringstream in(row.get("stage_ms"));
  std::string item;
  while (std::getline(in, item, ';')) {
    const std::size_t eq = item.find('=');
    if (eq != std::string::npos && item.substr(0, eq) == stage) return std::strtod(item.c_str() + eq + 1, nullptr);
  }
  return std::nan("");
}

bool wrote_plan(const ResultRow& row) { return row.get("status") == "solved" || row.get("status") == "invalid"; }

std::string fmt(const char* pattern, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, pattern, v);
  return buf;
}

// Three significant digits, no exponent for the ranges reports show.
std::string sig3(double v) {
  if (v == 0.0) return "0";
  const double a = std::fabs(v);
  if (a >= 100.0) return fmt("%.0f", v);
  if (a >= 10.0) return fmt("%.1f", v);
  if (a >= 1.0) return fmt("%.2f", v);
  if (a >= 0.01) return fmt("%.3f", v);
  return fmt("%.2g", v);
}

struct Column {
  std::string header, config, metric;
  std::string (*format)(double);
};

std::string format_seconds(double v) { return sig3(v) + " s"; }
std::string format_length(double v) { return fmt("%.1f", v); }
std::string format_ratio(double v) { return fmt("%.3f", v); }
std::string format_percent(double v) { return fmt("%.1f", v) + " %"; }
std::string format_count(double v) { return v == std::floor(v) ? fmt("%.0f", v) : fmt("%.1f", v); }
std::string format_mb(double v) { return fmt("%.0f", v) + " MB"; }

// The paper's columns of the configs present, then for every other config in
// the results one column per `others` template (header prefix, metric) that
// has a value for it.
std::string table(const ReportData& data, const std::vector<Column>& wanted, const std::vector<Column>& others) {
  std::vector<Column> cols;
  std::set<std::string> shown;
  for (const Column& c : wanted)
    if (data.has_config(c.config)) cols.push_back(c), shown.insert(c.config);
  for (const std::string& config : data.configs())
    if (!shown.count(config))
      for (const Column& t : others)
        if (data.has_metric(config, t.metric)) cols.push_back({std::string(t.header).append(" ").append(config), config, t.metric, t.format});
  if (cols.empty()) return "_No runs with the numbers this table shows._\n";
  std::string out = "| map | agents |";
  for (const Column& c : cols) out += " " + c.header + " |";
  out += "\n| --- | ---: |";
  for (std::size_t i = 0; i < cols.size(); ++i) out += " ---: |";
  out += "\n";
  for (const std::string& map : data.maps())
    for (int n : data.agents(map)) {
      std::string line = "| " + map + " | " + std::to_string(n) + " |";
      bool any = false;
      for (const Column& c : cols) {
        const Cell cell = data.cell(map, c.config, n, c.metric);
        if (cell.runs == 0) {
          line += " |";
          continue;
        }
        any = true;
        // Appended piece by piece (a chain of + trips GCC 12's -Wrestrict).
        line += ' ';
        line += std::isnan(cell.median) ? std::string("–") : c.format(cell.median);
        line += " (";
        line += std::to_string(cell.solved);
        line += '/';
        line += std::to_string(cell.runs);
        line += ") |";
      }
      if (any) out += line + "\n";
    }
  return out;
}

std::string status_table(const ReportData& data) {
  std::map<std::string, std::map<std::string, int>> counts;  // config -> status -> runs
  std::set<std::string> statuses;
  for (const ResultRow& r : data.rows()) {
    ++counts[r.get("config")][r.get("status")];
    statuses.insert(r.get("status"));
  }
  std::string out = "| config |";
  for (const std::string& s : statuses) out += " " + s + " |";
  out += " runs |\n| --- |";
  for (std::size_t i = 0; i <= statuses.size(); ++i) out += " ---: |";
  out += "\n";
  for (const auto& [config, by_status] : counts) {
    int total = 0;
    out += "| " + config + " |";
    for (const std::string& s : statuses) {
      auto it = by_status.find(s);
      const int n = it == by_status.end() ? 0 : it->second;
      total += n;
      out += ' ';
      out += std::to_string(n);  // piece by piece: a chain of + trips GCC 12's -Wrestrict
      out += " |";
    }
    out += ' ';
    out += std::to_string(total);
    out += " |\n";
  }
  return out;
}

// What each config present plays: the paper's parts first, then the others.
std::string configs_line(const ReportData& data, const ReportRoles& roles, const std::string& smooth) {
  const std::vector<std::pair<std::string, std::string>> parts{
      {roles.full, "PiBT-8 + string pulling + SIPP (the paper's pipeline)"},
      {roles.raw, "PiBT-8 alone"},
      {smooth, "string pulling without repair"},
      {roles.pibt4, "the pipeline on 4-connected PiBT"},
      {roles.naive, "string pulling ignoring critical regions"}};
  std::string line = "Configs:";
  std::set<std::string> described;
  for (const auto& [config, what] : parts)
    if (data.has_config(config) && described.insert(config).second)
      line.append(described.size() > 1 ? "; `" : " `").append(config).append("` ").append(what);
  std::size_t others = 0;
  for (const std::string& c : data.configs())
    if (!described.count(c)) {
      if (others++ == 0) line.append(described.empty() ? " " : "; other configs (columns after the paper's): ");
      else line.append(", ");
      line.append("`").append(c).append("`");
    }
  return line.append(".");
}

}  // namespace

double row_metric(const ResultRow& row, const std::string& metric) {
  if (metric == "solve_s") return row.number("solve_ms") / 1000.0;
  if (metric == "wall_s") return row.number("wall_ms") / 1000.0;
  if (metric == "smoother_s") return stage_ms(row, "smoother") / 1000.0;
  if (metric == "resolver_s") return stage_ms(row, "resolver") / 1000.0;
  if (metric == "reduction_pct") return row.number("reduction") * 100.0;
  if (metric == "intersections") {
    const double i = row.number("intersections_introduced");
    return std::isnan(i) ? row.number("conflicts_found") : i;
  }
  return row.number(metric);
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

ReportData::ReportData(std::vector<ResultRow> rows) : rows_(std::move(rows)) {
  // The lower bound belongs to the instance: lend it to every config's rows.
  std::map<std::tuple<std::string, std::string, int, std::uint64_t>, double> bounds;
  for (const ResultRow& r : rows_)
    if (const double lb = r.number("lower_bound"); lb > 0.0) {
      const RunKey k = r.key();
      bounds[{k.map, k.scenario, k.agents, k.seed}] = lb;
    }
  for (ResultRow& r : rows_) {
    const RunKey k = r.key();
    auto it = bounds.find({k.map, k.scenario, k.agents, k.seed});
    if (it == bounds.end() || r.number("lower_bound") > 0.0) continue;
    r.values["lower_bound"] = fmt("%.10g", it->second);
    if (const double len = r.number("length"); len > 0.0) r.values["length_over_lower_bound"] = fmt("%.10g", len / it->second);
  }
  for (const ResultRow& r : rows_) {
    const RunKey k = r.key();
    groups_[{k.map, k.config, k.agents}].push_back(&r);
  }
}

Cell ReportData::cell(const std::string& map, const std::string& config, int agents, const std::string& metric) const {
  Cell c;
  auto it = groups_.find({map, config, agents});
  if (it == groups_.end()) {
    c.median = std::nan("");
    return c;
  }
  std::vector<double> values;
  for (const ResultRow* r : it->second) {
    ++c.runs;
    c.solved += r->get("status") == "solved";
    const double v = row_metric(*r, metric);
    if (wrote_plan(*r) && !std::isnan(v)) values.push_back(v);
  }
  c.measured = static_cast<int>(values.size());
  c.median = median(values);
  return c;
}

std::vector<std::string> ReportData::maps() const {
  std::vector<std::string> out;
  for (const auto& [key, rows] : groups_)
    if (std::find(out.begin(), out.end(), std::get<0>(key)) == out.end()) out.push_back(std::get<0>(key));
  return out;
}

std::vector<int> ReportData::agents(const std::string& map) const {
  std::set<int> out;
  for (const auto& [key, rows] : groups_)
    if (std::get<0>(key) == map) out.insert(std::get<2>(key));
  return {out.begin(), out.end()};
}

std::vector<std::string> ReportData::configs() const {
  std::set<std::string> out;
  for (const ResultRow& r : rows_) out.insert(r.get("config"));
  return {out.begin(), out.end()};
}

bool ReportData::has_metric(const std::string& config, const std::string& metric) const {
  return std::any_of(rows_.begin(), rows_.end(), [&](const ResultRow& r) {
    return r.get("config") == config && wrote_plan(r) && !std::isnan(row_metric(r, metric));
  });
}

bool ReportData::has_config(const std::string& config) const {
  return std::any_of(rows_.begin(), rows_.end(), [&](const ResultRow& r) { return r.get("config") == config; });
}

std::string report_markdown(const ReportData& data, const ReportRoles& roles, const std::string& source,
                            const std::vector<std::string>& plots) {
  std::string smooth = roles.smooth.empty() ? "" : roles.smooth.front();
  for (const std::string& s : roles.smooth)
    if (data.has_config(s)) {
      smooth = s;
      break;
    }
  const std::string& full = roles.full;
  std::ostringstream md;
  md << "# taut sweep report\n\n"
     << "From `" << source << "`: " << data.rows().size() << " runs. Each cell is the **median over scenarios "
     << "(and seeds)** of the runs that wrote a complete plan (solved, or `invalid` for a pipeline without "
     << "repair whose plan collides), followed by **(solved runs / runs)**. `–`: no run of the group wrote a "
     << "plan. Times are the pipeline's stages without validation (`solve_ms`), in seconds.\n\n"
     << configs_line(data, roles, smooth) << "\n\n";
  md << "## Runs by status\n\n" << status_table(data) << "\n";
  md << "## Table 1: solve time\n\n"
     << table(data, {{"solve time " + full, full, "solve_s", format_seconds},
                     {"wall time per run " + full, full, "wall_s", format_seconds},
                     {"peak memory " + full, full, "peak_rss_mb", format_mb}},
              {{"solve time", "", "solve_s", format_seconds},
               {"wall time per run", "", "wall_s", format_seconds},
               {"peak memory", "", "peak_rss_mb", format_mb}})
     << "\n";
  md << "## Table 2: arclength\n\n"
     << "Σ over agents of the trajectory's Euclidean length; the lower bound is Σ any-angle shortest paths "
        "around obstacles, from any run of the same instance that computed it (such as `" << smooth << "`).\n\n"
     << table(data, {{"lower bound", smooth, "lower_bound", format_length},
                     {"arclength " + full, full, "length", format_length},
                     {"arclength " + roles.raw, roles.raw, "length", format_length},
                     {"length / lower bound " + full, full, "length_over_lower_bound", format_ratio}},
              {{"arclength", "", "length", format_length},
               {"length / lower bound", "", "length_over_lower_bound", format_ratio}})
     << "\n";
  md << "## Table 3: time with and without smoothing\n\n"
     << table(data, {{"8-connected PiBT (" + roles.raw + ")", roles.raw, "solve_s", format_seconds},
                     {"PiBT + smoothing + SIPP (" + full + ")", full, "solve_s", format_seconds},
                     {"of which smoothing", full, "smoother_s", format_seconds},
                     {"of which SIPP", full, "resolver_s", format_seconds}},
              {{"solve time", "", "solve_s", format_seconds},
               {"of which smoothing", "", "smoother_s", format_seconds},
               {"of which SIPP", "", "resolver_s", format_seconds}})
     << "\n";
  md << "## Table 4: intersections introduced by smoothing\n\n"
     << "Colliding pairs after smoothing, before any repair (exact, continuous time).\n\n"
     << table(data, {{"4-connected PiBT+PS (" + roles.pibt4 + ")", roles.pibt4, "intersections", format_count},
                     {"8-connected PiBT+PS (" + smooth + ")", smooth, "intersections", format_count},
                     {"8-connected, before SIPP (" + full + ")", full, "intersections", format_count},
                     {"ignoring critical regions (" + roles.naive + ")", roles.naive, "intersections",
                      format_count}},
              {{"intersections", "", "intersections", format_count}})
     << "\n";
  md << "## Table 5: path length reduction\n\n"
     << "(raw length − final length) / raw length.\n\n"
     << table(data, {{"reduction " + full, full, "reduction_pct", format_percent},
                     {"reduction " + smooth, smooth, "reduction_pct", format_percent},
                     {"reduction " + roles.naive, roles.naive, "reduction_pct", format_percent}},
              {{"reduction", "", "reduction_pct", format_percent}})
     << "\n";
  if (!plots.empty()) {
    md << "## Plots\n\n";
    for (const std::string& p : plots) md << "![" << p << "](" << p << ")\n\n";
  }
  return md.str();
}

std::string medians_csv(const ReportData& data) {
  static const std::vector<std::string> metrics{"solve_s", "reduction_pct", "length_over_lower_bound",
                                                "intersections"};
  std::set<std::string> configs;
  for (const ResultRow& r : data.rows()) configs.insert(r.get("config"));
  std::string out = csv_line(std::vector<std::string>{"map", "config", "agents", "metric", "median", "solved",
                                                      "runs"}) + "\n";
  for (const std::string& map : data.maps())
    for (const std::string& config : configs)
      for (int n : data.agents(map))
        for (const std::string& m : metrics) {
          const Cell c = data.cell(map, config, n, m);
          if (c.runs == 0 || std::isnan(c.median)) continue;
          out += csv_line(std::vector<std::string>{map, config, std::to_string(n), m, fmt("%.6g", c.median),
                                                   std::to_string(c.solved), std::to_string(c.runs)}) + "\n";
        }
  return out;
}

}  // namespace taut::cli

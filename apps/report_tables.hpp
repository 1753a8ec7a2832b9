#pragma once
// The tables of `taut report`: a results CSV aggregated into the shape of the
// paper's Tables 1-5 (Chakravarty et al.): per map and agent count, each cell
// the median over scenarios (and seeds) of one metric of one config, with
// the count of solved runs, "1.23 (5/6)".
#include <map>
#include <string>
#include <vector>

#include "results_csv.hpp"

namespace taut::cli {

// Which config label plays which part in the tables (file stems).
struct ReportRoles {
  std::string full = "default";           // PiBT-8 + string pulling + SIPP
  std::string raw = "raw";                // PiBT-8 alone
  std::vector<std::string> smooth{"smooth_lb", "smooth"};  // string pulling, no repair (first present)
  std::string pibt4 = "pibt4";            // 4-connected PiBT + string pulling + SIPP
  std::string naive = "naive_pull";       // string pulling ignoring critical regions
};

// A metric of one row; NaN when the row has none. Metrics: solve_s, wall_s,
// smoother_s, resolver_s, length, lower_bound, length_over_lower_bound,
// reduction_pct, intersections (intersections_introduced, else the
// resolver's conflicts_found), peak_rss_mb.
double row_metric(const ResultRow& row, const std::string& metric);

// Median of the values (mean of the middle two for an even count); NaN if empty.
double median(std::vector<double> values);

struct Cell {
  double median = 0.0;  // NaN when no run gave the metric
  int solved = 0;       // runs that solved
  int runs = 0;         // runs in the group
  int measured = 0;     // runs the median is over
};

// Groups rows by (map, config, agents). A run counts towards a metric's
// median when it wrote a complete plan (status solved, or invalid: a pipeline
// without repair whose plan collides) and has the metric.
class ReportData {
 public:
  explicit ReportData(std::vector<ResultRow> rows);
  Cell cell(const std::string& map, const std::string& config, int agents, const std::string& metric) const;
  std::vector<std::string> maps() const;
  std::vector<int> agents(const std::string& map) const;
  bool has_config(const std::string& config) const;
  std::vector<std::string> configs() const;  // every config label, sorted
  // Some run of `config` that wrote a plan has `metric`.
  bool has_metric(const std::string& config, const std::string& metric) const;
  const std::vector<ResultRow>& rows() const { return rows_; }

 private:
  std::vector<ResultRow> rows_;
  std::map<std::tuple<std::string, std::string, int>, std::vector<const ResultRow*>> groups_;
};

// The whole Markdown report (tables; `plots` lists image files to embed).
std::string report_markdown(const ReportData& data, const ReportRoles& roles, const std::string& source,
                            const std::vector<std::string>& plots);

// The medians the plots draw: map,config,agents,metric,median,solved,runs.
std::string medians_csv(const ReportData& data);

}  // namespace taut::cli

#pragma once
// The results CSV of `taut bench`: a header, then one row per run. Rows are
// appended one write() each, so a killed sweep leaves at worst one partial
// last line, which the next open cuts off; re-running the sweep skips every
// run whose key (map, scenario, agents, config, seed) already has a row.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "sweep.hpp"

namespace taut::cli {

// The columns, in order.
const std::vector<std::string>& result_columns();

// One row: column name -> value ("" when unknown). Missing columns read as "".
struct ResultRow {
  std::map<std::string, std::string> values;
  const std::string& get(const std::string& column) const;
  double number(const std::string& column) const;  // NaN when empty or not a number
  RunKey key() const;                              // throws Error(InputError) if malformed
};

// RFC 4180: fields with a comma, quote or newline are quoted.
std::string csv_line(const std::vector<std::string>& fields);
std::string csv_line(const ResultRow& row);  // in result_columns() order, with '\n'
// Splits a CSV text into records (quoted fields may hold newlines). A last
// record without its newline is returned in `partial` instead.
std::vector<std::vector<std::string>> parse_csv(const std::string& text, std::string* partial = nullptr);

// Reads a results CSV; throws Error(InputError) naming file and record if the
// header is not taut's or a row is malformed: a key that is not one, or a
// number that is not finite (times, lengths, counts and memory must also be
// >= 0; only `reduction` may be negative). A partial last line is ignored. A
// folder or a device is refused by name.
std::vector<ResultRow> read_results(const std::string& path);

// A results file open for appending.
class ResultsFile {
 public:
  // Creates the file with its header, or opens an existing one: checks its
  // header, cuts off a partial last line, and loads its keys. Holds an
  // exclusive lock (flock) while open: a second writer of the same file gets
  // Error(InputError) "another taut bench is writing it".
  explicit ResultsFile(const std::string& path);
  ~ResultsFile();
  ResultsFile(const ResultsFile&) = delete;
  ResultsFile& operator=(const ResultsFile&) = delete;

  bool has(const RunKey& key) const { return keys_.count(key) > 0; }
  std::size_t existing_rows() const { return existing_; }
  void append(const ResultRow& row);  // one write(); throws Error(InputError) on failure

 private:
  std::string path_;
  int fd_ = -1;
  std::set<RunKey> keys_;
  std::size_t existing_ = 0;
};

// Rows of every file, the first row of each key kept, in order of appearance.
// `duplicates` counts the rows dropped.
std::vector<ResultRow> merge_results(const std::vector<std::string>& paths, std::size_t& duplicates);
// Writes header and rows atomically.
void write_results(const std::string& path, const std::vector<ResultRow>& rows);

}  // namespace taut::cli

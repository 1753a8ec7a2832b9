#include "results_csv.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "taut/core/status.hpp"
#include "taut/io/plan_file.hpp"

namespace taut::cli {

namespace fs = std::filesystem;

namespace {

// Writes all of `text` (a short write is retried, so an error has its errno).
bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = ENOSPC;
      return false;
    }
    done += std::size_t(n);
  }
  return true;
}

// Columns holding a number, and of those the ones that cannot be negative.
bool numeric_column(const std::string& c) {
  return c != "map" && c != "scenario" && c != "config" && c != "status" && c != "stage_ms" && c != "message";
}
bool signed_column(const std::string& c) { return c == "reduction"; }

// "" if every number of the row is finite (and >= 0 where it must be), else what is wrong.
std::string number_problem(const ResultRow& row) {
  const auto bad = [](const std::string& column, const std::string& v, bool may_be_negative) -> std::string {
    if (v.empty()) return {};
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end != '\0' || !std::isfinite(d) || (d < 0.0 && !may_be_negative))
      return column + " '" + v + "' is not a finite number" + (may_be_negative ? "" : " >= 0");
    return {};
  };
  for (const auto& [column, v] : row.values)
    if (numeric_column(column))
      if (std::string why = bad(column, v, signed_column(column)); !why.empty()) return why;
  std::istringstream stages(row.get("stage_ms"));
  for (std::string item; std::getline(stages, item, ';');) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) return "stage_ms '" + row.get("stage_ms") + "' is not stage=ms;...";
    if (std::string why = bad("stage_ms " + item.substr(0, eq), item.substr(eq + 1), false); !why.empty())
      return why;
  }
  return {};
}

[[noreturn]] void io_fail(const std::string& path, const std::string& what) {
  throw Error(Code::InputError, path + ": " + what);
}

std::string read_all(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec) io_fail(path, "cannot open: " + ec.message());
  if (st.type() == fs::file_type::directory) io_fail(path, "is a folder, not a results CSV");
  if (st.type() != fs::file_type::regular) io_fail(path, "not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) io_fail(path, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Lines are counted from 1 at the header; records may span lines when quoted.
std::vector<ResultRow> rows_from(const std::string& path, const std::string& text) {
  const auto records = parse_csv(text);
  std::vector<ResultRow> rows;
  if (records.empty()) return rows;
  if (records.front() != result_columns())
    io_fail(path, "line 1: not a taut bench results file (the header differs)");
  for (std::size_t i = 1; i < records.size(); ++i) {
    const auto& rec = records[i];
    if (rec.size() == 1 && rec[0].empty()) continue;
    if (rec.size() != result_columns().size())
      io_fail(path, "record " + std::to_string(i + 1) + ": " + std::to_string(rec.size()) + " fields, expected " +
                        std::to_string(result_columns().size()));
    ResultRow row;
    for (std::size_t c = 0; c < rec.size(); ++c) row.values[result_columns()[c]] = rec[c];
    try {
      (void)row.key();
    } catch (const Error& e) {
      io_fail(path, "record " + std::to_string(i + 1) + ": " + e.what());
    }
    if (const std::string why = number_problem(row); !why.empty())
      io_fail(path, "record " + std::to_string(i + 1) + ": " + why);
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

const std::vector<std::string>& result_columns() {
  static const std::vector<std::string> columns{
      "map",         "scenario",   "agents",     "config",      "seed",
      "status",      "exit_code",  "solved",     "makespan",    "sum_of_costs",
      "length",      "raw_length", "lower_bound", "length_over_lower_bound",
      "reduction",   "intersections_introduced", "conflicts_found", "conflicts_remaining",
      "solve_ms",    "stage_ms",   "total_ms",   "wall_ms",     "peak_rss_mb",
      "message"};
  return columns;
}

const std::string& ResultRow::get(const std::string& column) const {
  static const std::string empty;
  auto it = values.find(column);
  return it == values.end() ? empty : it->second;
}

double ResultRow::number(const std::string& column) const {
  const std::string& v = get(column);
  if (v.empty()) return std::nan("");
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  return end && *end == '\0' ? d : std::nan("");
}

RunKey ResultRow::key() const {
  RunKey k{get("map"), get("scenario"), 0, get("config"), 0};
  try {
    std::size_t used = 0;
    k.agents = std::stoi(get("agents"), &used);
    if (used != get("agents").size() || k.agents <= 0) throw std::invalid_argument("agents");
    k.seed = std::stoull(get("seed"), &used);
    if (used != get("seed").size()) throw std::invalid_argument("seed");
  } catch (const std::exception&) {
    throw Error(Code::InputError, "agents '" + get("agents") + "' or seed '" + get("seed") + "' is not a number");
  }
  if (k.map.empty() || k.scenario.empty() || k.config.empty())
    throw Error(Code::InputError, "map, scenario and config must not be empty");
  return k;
}

std::string csv_line(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    const std::string& f = fields[i];
    if (f.find_first_of(",\"\n\r") == std::string::npos) {
      out += f;
      continue;
    }
    out += '"';
    for (char c : f) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    out += '"';
  }
  return out;
}

std::string csv_line(const ResultRow& row) {
  std::vector<std::string> fields;
  for (const std::string& c : result_columns()) fields.push_back(row.get(c));
  return csv_line(fields) + '\n';
}

std::vector<std::vector<std::string>> parse_csv(const std::string& text, std::string* partial) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> rec;
  std::string field;
  bool quoted = false, any = false;
  std::size_t record_start = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    any = true;
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
      else if (c == '"') quoted = false;
      else field += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      rec.push_back(std::move(field));
      field.clear();
    } else if (c == '\n') {
      if (!field.empty() && field.back() == '\r') field.pop_back();
      rec.push_back(std::move(field));
      field.clear();
      records.push_back(std::move(rec));
      rec.clear();
      any = false;
      record_start = i + 1;
    } else {
      field += c;
    }
  }
  if (any && partial) *partial = text.substr(record_start);
  return records;
}

std::vector<ResultRow> read_results(const std::string& path) { return rows_from(path, read_all(path)); }

ResultsFile::ResultsFile(const std::string& path) : path_(path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) io_fail(path, "is a folder, not a results CSV");
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) io_fail(path, std::string("cannot open for appending: ") + std::strerror(errno));
  // One writer at a time (a second sweep or a resubmitted array task on the
  // same CSV would interleave rows); a file system without locks goes on.
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK) {
    ::close(fd_);
    fd_ = -1;
    io_fail(path, "another taut bench is writing it; wait for that one to end, or give another --out");
  }
  try {
    // A device or FIFO (/dev/null) is written, never read back.
    const bool existed = fs::is_regular_file(path, ec) && fs::file_size(path, ec) > 0 && !ec;
    if (existed) {
      const std::string text = read_all(path);
      std::string partial;
      parse_csv(text, &partial);
      for (const ResultRow& r : rows_from(path, text.substr(0, text.size() - partial.size()))) {
        keys_.insert(r.key());
        ++existing_;
      }
      if (!partial.empty()) {  // a row cut short by a kill: drop it, the run is redone
        fs::resize_file(path, text.size() - partial.size(), ec);
        if (ec) io_fail(path, "cannot cut off its partial last line: " + ec.message());
      }
    } else {
      const std::string header = csv_line(result_columns()) + '\n';
      if (!write_all(fd_, header)) io_fail(path, std::string("cannot write: ") + std::strerror(errno));
    }
  } catch (...) {  // the lock goes with the descriptor
    ::close(fd_);
    fd_ = -1;
    throw;
  }
}

ResultsFile::~ResultsFile() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsFile::append(const ResultRow& row) {
  const std::string line = csv_line(row);
  if (!write_all(fd_, line)) io_fail(path_, std::string("cannot append: ") + std::strerror(errno));
  keys_.insert(row.key());
}

std::vector<ResultRow> merge_results(const std::vector<std::string>& paths, std::size_t& duplicates) {
  std::vector<ResultRow> out;
  std::set<RunKey> seen;
  duplicates = 0;
  for (const std::string& p : paths)
    for (ResultRow& r : read_results(p)) {
      if (seen.insert(r.key()).second) out.push_back(std::move(r));
      else ++duplicates;
    }
  return out;
}

void write_results(const std::string& path, const std::vector<ResultRow>& rows) {
  std::string text = csv_line(result_columns()) + '\n';
  for (const ResultRow& r : rows) text += csv_line(r);
  write_file_atomically(path, text);
}

}  // namespace taut::cli

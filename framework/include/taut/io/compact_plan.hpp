#pragma once
// The compact plan file, for runs too large for per-waypoint JSON (a
// 10,000-agent x 5,000-step lifelong run). It is written window by window and
// read, validated or converted back to a `taut-plan` JSON file window by
// window, so neither side holds the run in memory.
//
// Layout: one text line `taut-plan-compact 1`, one JSON line
// {"map","width","height","map_hash","agents":[{"id","radius","start":[x,y]}]}
// ("map" and "map_hash" as in a plan file, see plan_file.hpp; files without
// a hash read as before), then
// binary window blocks: 'W', the window's start time (little-endian f64), and
// per agent a varint waypoint count followed by its waypoints. A waypoint is
// a tag byte: 2 = "where the agent ended the previous window, at the window's
// start time"; 0 = integer point at an integer time, as varints dt > 0 and
// zig-zag dx, dy from the previous waypoint; 1 = three f64 (t, x, y). After
// the last window: 'S' and one JSON line of run statistics. In every window
// each agent's first waypoint is at the window's start time, and it sits at
// its last waypoint until the next window starts.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "taut/core/agent.hpp"
#include "taut/core/grid.hpp"
#include "taut/core/trajectory.hpp"
#include "taut/core/validator.hpp"
#include "taut/io/plan_file.hpp"
#include "taut/io/atomic_write.hpp"

namespace taut {

struct CompactPlanHeader {
  std::string map;
  int width = 0;
  int height = 0;
  std::vector<Agent> agents;
  std::vector<Cell> starts;
  std::string map_hash;  // map_hash() of the grid; empty: not recorded
};

// Writes through an AtomicWrite (taut/io/atomic_write.hpp): finish() puts the
// file in place, destroying an unfinished writer leaves the old one.
class TAUT_API CompactPlanWriter {
 public:
  CompactPlanWriter(const std::string& path, const CompactPlanHeader& header);
  ~CompactPlanWriter();
  CompactPlanWriter(const CompactPlanWriter&) = delete;
  CompactPlanWriter& operator=(const CompactPlanWriter&) = delete;

  // One trajectory per agent, each starting at t0.
  void add_window(double t0, const std::vector<Trajectory>& window);
  void finish(const std::string& stats_json);
  std::size_t bytes_written() const { return bytes_; }

 private:
  void put(const void* data, std::size_t n);
  void put_varint(std::uint64_t v);
  std::unique_ptr<AtomicWrite> out_;
  std::vector<Waypoint> last_;  // each agent's last waypoint so far
  std::size_t bytes_ = 0;
};

class TAUT_API CompactPlanReader {
 public:
  // Throws Error(InputError) "file:line:col: ..." if it is not a compact plan
  // or its header is malformed.
  explicit CompactPlanReader(const std::string& path);
  ~CompactPlanReader();
  CompactPlanReader(const CompactPlanReader&) = delete;
  CompactPlanReader& operator=(const CompactPlanReader&) = delete;

  const CompactPlanHeader& header() const { return header_; }
  // The next window's trajectories (each starts at t0); false after the last.
  bool next_window(double& t0, std::vector<Trajectory>& window);
  // The statistics line (JSON), once next_window() returned false.
  const std::string& stats_json() const { return stats_; }

 private:
  int get();
  std::uint64_t get_varint();
  double get_double();
  [[noreturn]] void corrupt(const std::string& what) const;
  std::string path_;
  std::FILE* file_ = nullptr;
  CompactPlanHeader header_;
  std::vector<Waypoint> last_;
  std::string stats_;
  long window_ = 0;
};

// True iff the file starts like a compact plan. Throws Error(InputError) for
// a path that is not a regular file (taut/io/input_file.hpp).
TAUT_API bool is_compact_plan(const std::string& path);

struct CompactValidation {
  ValidationReport report;  // agent indices as in the header; times absolute
  std::size_t windows = 0;
  std::string problem;      // a window that does not join the previous one, else empty
  bool ok() const { return report.ok() && problem.empty(); }
};
// Validates window by window: exact, because every window starts at the time
// the previous one ends and agents hold still outside their window.
TAUT_API CompactValidation validate_compact_plan(const Grid& grid, const std::string& path);

// The whole run as one plan (each agent's windows joined; its goal is where
// it ends, rounded to a cell). Throws Error(InputError) naming `path`.
TAUT_API PlanFile read_compact_plan(const std::string& path);

// Writes the `taut-plan` JSON form (atomically), holding at most about
// `memory_bytes` of waypoints at a time (several passes over the compact file).
TAUT_API void compact_plan_to_json(const std::string& compact_path, const std::string& json_path,
                                   std::size_t memory_bytes = std::size_t(256) << 20);

}  // namespace taut

// The compact plan file: writer and reader (see compact_plan.hpp).
#include "taut/io/compact_plan.hpp"
#include "taut/io/input_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "compact_plan_header.hpp"
#include "taut/core/status.hpp"

namespace taut {

namespace {

constexpr const char* kMagic = "taut-plan-compact 1\n";

bool integral(double v) { return std::abs(v) < 1e15 && v == std::floor(v); }
std::uint64_t zigzag(std::int64_t v) { return (std::uint64_t(v) << 1) ^ std::uint64_t(v >> 63); }
std::int64_t unzigzag(std::uint64_t v) { return std::int64_t(v >> 1) ^ -std::int64_t(v & 1); }

}  // namespace

CompactPlanWriter::CompactPlanWriter(const std::string& path, const CompactPlanHeader& header)
    : out_(std::make_unique<AtomicWrite>(path)) {
  const std::string head = std::string(kMagic) + io_detail::compact_header_json(header) + "\n";
  put(head.data(), head.size());
  last_.resize(header.agents.size());
  for (std::size_t i = 0; i < header.agents.size(); ++i)
    last_[i] = {-1.0, double(header.starts[i].x), double(header.starts[i].y)};
}

CompactPlanWriter::~CompactPlanWriter() = default;

void CompactPlanWriter::put(const void* data, std::size_t n) {
  out_->write(data, n);
  bytes_ += n;
}

void CompactPlanWriter::put_varint(std::uint64_t v) {
  unsigned char b[10];
  int k = 0;
  do {
    b[k] = static_cast<unsigned char>(v & 0x7F);
    v >>= 7;
    if (v) b[k] |= 0x80;
    ++k;
  } while (v);
  put(b, std::size_t(k));
}

void CompactPlanWriter::add_window(double t0, const std::vector<Trajectory>& window) {
  if (window.size() != last_.size()) throw Error(Code::InternalError, "compact plan: wrong agent count");
  put("W", 1);
  put(&t0, sizeof t0);
  for (std::size_t i = 0; i < window.size(); ++i) {
    const auto& w = window[i].waypoints;
    put_varint(w.size());
    for (std::size_t k = 0; k < w.size(); ++k) {
      const Waypoint& p = w[k];
      Waypoint& prev = last_[i];
      const unsigned char same = 2, ints = 0, reals = 1;
      if (k == 0 && p.t == t0 && p.x == prev.x && p.y == prev.y) {
        put(&same, 1);
      } else if (k > 0 && integral(p.t - prev.t) && p.t > prev.t && integral(p.x) && integral(p.y) &&
                 integral(prev.x) && integral(prev.y) && prev.t + std::floor(p.t - prev.t) == p.t) {
        put(&ints, 1);
        put_varint(std::uint64_t(p.t - prev.t));
        put_varint(zigzag(std::int64_t(p.x - prev.x)));
        put_varint(zigzag(std::int64_t(p.y - prev.y)));
      } else {
        put(&reals, 1);
        put(&p.t, 8);
        put(&p.x, 8);
        put(&p.y, 8);
      }
      prev = p;
    }
  }
}

void CompactPlanWriter::finish(const std::string& stats_json) {
  put("S", 1);
  put(stats_json.data(), stats_json.size());
  put("\n", 1);
  out_->commit();
}

// ---- reading ------------------------------------------------------------------

bool is_compact_plan(const std::string& path) {
  check_input_file(path);  // never open a FIFO or a device
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  char buf[20] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf, f);
  std::fclose(f);
  return n == std::strlen(kMagic) && std::memcmp(buf, kMagic, n) == 0;
}

CompactPlanReader::CompactPlanReader(const std::string& path) : path_(path) {
  check_input_file(path);
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) throw Error(Code::InputError, path + ": cannot open: " + std::strerror(errno));
  std::string line;
  auto read_line = [&] {
    line.clear();
    for (int c; (c = std::fgetc(file_)) != EOF && c != '\n';) line += char(c);
  };
  read_line();
  if (line + "\n" != kMagic) throw Error(Code::InputError, path + ":1: not a compact plan file");
  read_line();
  header_ = io_detail::parse_compact_header(line, path);
  for (const Cell& c : header_.starts) last_.push_back({-1.0, double(c.x), double(c.y)});
}

CompactPlanReader::~CompactPlanReader() {
  if (file_) std::fclose(file_);
}

void CompactPlanReader::corrupt(const std::string& what) const {
  throw Error(Code::InputError, path_ + ": window " + std::to_string(window_) + ": " + what);
}

int CompactPlanReader::get() {
  const int c = std::fgetc(file_);
  if (c == EOF) corrupt("file ends inside a window");
  return c;
}

std::uint64_t CompactPlanReader::get_varint() {
  std::uint64_t v = 0;
  for (int shift = 0; shift < 64; shift += 7) {
    const int b = get();
    v |= std::uint64_t(b & 0x7F) << shift;
    if (!(b & 0x80)) return v;
  }
  corrupt("bad number");
}

double CompactPlanReader::get_double() {
  double v;
  if (std::fread(&v, 1, 8, file_) != 8) corrupt("file ends inside a window");
  return v;
}

bool CompactPlanReader::next_window(double& t0, std::vector<Trajectory>& window) {
  const int tag = std::fgetc(file_);
  if (tag == 'S') {
    const long offset = std::ftell(file_);
    stats_.clear();
    int c;
    while ((c = std::fgetc(file_)) != EOF && c != '\n') stats_ += char(c);
    if (c == EOF)
      throw Error(Code::InputError, path_ + ": the file ends inside its statistics line (cut short?)");
    io_detail::check_compact_stats(stats_, path_, offset);
    return false;
  }
  if (tag != 'W') corrupt(tag == EOF ? "file ends without its statistics (cut short?)" : "bad block tag");
  ++window_;
  t0 = get_double();
  window.assign(last_.size(), {});
  for (std::size_t i = 0; i < last_.size(); ++i) {
    const std::uint64_t count = get_varint();
    if (count == 0 || count > (1u << 24)) corrupt("agent " + std::to_string(i) + ": bad waypoint count");
    auto& w = window[i].waypoints;
    w.reserve(count);
    for (std::uint64_t k = 0; k < count; ++k) {
      Waypoint& prev = last_[i];
      Waypoint p;
      const int kind = get();
      if (kind == 2) {
        p = {t0, prev.x, prev.y};
      } else if (kind == 0) {
        p.t = prev.t + double(get_varint());
        p.x = prev.x + double(unzigzag(get_varint()));
        p.y = prev.y + double(unzigzag(get_varint()));
      } else if (kind == 1) {
        p.t = get_double();
        p.x = get_double();
        p.y = get_double();
      } else {
        corrupt("bad waypoint tag");
      }
      w.push_back(p);
      prev = p;
    }
  }
  return true;
}

}  // namespace taut

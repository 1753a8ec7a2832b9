#pragma once
// Helpers the contract checks share: what differs between two trajectories,
// whether endpoints moved, a validator report in one line.
#include <memory>
#include <string>

#include "taut/core/trajectory.hpp"
#include "taut/core/validator.hpp"
#include "taut/testing/contract.hpp"

namespace taut::testing {

// make(), or null with a violation saying why (it threw, or returned null).
template <class Interface>
std::shared_ptr<Interface> make_or_note(const Factory<Interface>& make, Violations& v) {
  try {
    auto p = make();
    if (!p) v.push_back("the factory returned no plugin");
    return p;
  } catch (const std::exception& e) {
    v.push_back(std::string("the factory threw: ") + e.what());
    return nullptr;
  }
}

// "" if equal, else the first difference ("waypoint 3 is (t 4, x 2, y 1), was (t 4, x 2, y 2)").
std::string first_difference(const Trajectory& before, const Trajectory& after);

// Appends a violation if agent i's output moved its start point, its start
// time or its goal point (and, with keep_arrival, its arrival time).
void check_endpoints(const std::string& at, std::size_t i, const Trajectory& in, const Trajectory& out,
                     bool keep_arrival, Violations& v);

// Violations of one kind, the first `shown` spelled out, then "... and N more <what>".
class CappedViolations {
 public:
  explicit CappedViolations(std::size_t shown = 3) : shown_(shown) {}
  void add(std::string what) {
    if (count_++ < shown_) list_.push_back(std::move(what));
  }
  // Appends the list (and the count of the rest) to `v`.
  void append_to(Violations& v, const std::string& what) const {
    v.insert(v.end(), list_.begin(), list_.end());
    if (count_ > shown_) v.push_back("... and " + std::to_string(count_ - shown_) + " more " + what);
  }

 private:
  std::size_t shown_, count_ = 0;
  Violations list_;
};

// "2 colliding pair(s) (agents 0 and 3 overlap by 0.12 at t 4.5), 0 obstacle hit(s), 0 malformed".
std::string describe_report(const ValidationReport& r);

}  // namespace taut::testing

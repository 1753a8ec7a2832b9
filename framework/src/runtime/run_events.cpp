// Floor events during a run: breakdowns (an agent stops, its task goes back
// to the pool, it rejoins when it recovers); map changes posted during the
// run wait for the next window boundary (run_map.cpp applies them).
#include <algorithm>
#include <limits>
#include <string>

#include "run_loop.hpp"

namespace taut {

namespace {

std::string where(const FloorEvent& e) {
  return e.line > 0 ? "floor event on line " + std::to_string(e.line) : "floor event at step " + std::to_string(e.step);
}

}  // namespace

// A breakdown takes the agent out of planning at once: from the next window
// on it is an obstacle on the cell where its committed plan ends. The steps
// it is already committed to (at most a window) it still runs, since the
// others' committed steps are ordered around them; then it stands on a cell
// centre until it recovers.
void RunLoop::fail(std::size_t i, std::int32_t duration, std::int64_t step) {
  ++stats_.breakdowns;
  broken_[i] = 1;
  broken_until_[i] = duration < 0 ? std::numeric_limits<std::int64_t>::max()
                                  : std::max(broken_until_[i], step + std::int64_t(duration));
  Task rest;
  if (board_.drop(std::int32_t(i), rest)) {
    board_.add(std::move(rest));
    need_assign_ = true;
  }
}

Status RunLoop::apply(const FloorEvent& e, std::int64_t step) {
  switch (e.kind) {
    case FloorEvent::Kind::Fail:
      if (e.agent < 0 || std::size_t(e.agent) >= n_)
        return Status::error(Code::InputError, where(e) + ": no agent " + std::to_string(e.agent) + " (the run has " +
                                                   std::to_string(n_) + ")");
      if (e.duration == 0 || e.duration < -1)
        return Status::error(Code::InputError, where(e) + ": a breakdown lasts -1 (for good) or at least 1 step");
      fail(std::size_t(e.agent), e.duration, step);
      return Status::success();
    case FloorEvent::Kind::Block:
    case FloorEvent::Kind::Unblock:
      if (e.w < 1 || e.h < 1 || e.x < 0 || e.y < 0 || e.x + e.w > grid_.width() || e.y + e.h > grid_.height())
        return Status::error(Code::InputError, where(e) + ": cells " + std::to_string(e.x) + ".." +
                                                   std::to_string(e.x + e.w - 1) + " x " + std::to_string(e.y) +
                                                   ".." + std::to_string(e.y + e.h - 1) + " are not all on the " +
                                                   std::to_string(grid_.width()) + " x " +
                                                   std::to_string(grid_.height()) + " map");
      posted_map_.push_back(e);  // at the next window boundary
      return Status::success();
  }
  return Status::error(Code::InternalError, where(e) + ": unknown kind");
}

// The events due at `step`: the file's up to it, and all posted since the
// last step. Agents whose breakdown is over rejoin.
Status RunLoop::apply_events(std::int64_t step) {
  skip_cut_steps();
  for (std::size_t i = 0; i < n_; ++i)
    if (broken_[i] && broken_until_[i] <= step) {
      broken_[i] = 0;
      need_assign_ = true;
    }
  while (next_event_ < plugs_.events.size() && plugs_.events[next_event_].step <= step)
    if (Status st = apply(plugs_.events[next_event_++], step); !st.ok()) return st;
  if (plugs_.posted)
    for (const FloorEvent& e : plugs_.posted())
      if (Status st = apply(e, step); !st.ok()) return st;
  return Status::success();
}

}  // namespace taut

#include "rv/firmware/transport/line_intake.hpp"

#include <utility>

namespace rv::firmware::transport {

LineIntake::LineIntake(std::string source, std::size_t max_line_bytes, MonotonicClock clock,
                       LineHandler on_line, StatusHandler on_status)
    : clock_(clock ? std::move(clock) : MonotonicClock(monotonic_now_ns)),
      on_line_(std::move(on_line)),
      on_status_(std::move(on_status)),
      splitter_(max_line_bytes) {
  stats_.source = std::move(source);
  stats_.status.reason = stats_.source + " is not started";
  stats_.status.since_ns = clock_();
}

std::size_t LineIntake::on_bytes(std::string_view bytes) {
  if (bytes.empty())
    return 0;
  const std::int64_t received_ns = clock_();
  const std::uint64_t overlong_before = splitter_.overlong_lines();
  const std::size_t delivered = splitter_.feed(bytes, [&](std::string_view line) {
    if (on_line_)
      on_line_(line, received_ns);
  });
  std::lock_guard lock(mutex_);
  stats_.bytes += bytes.size();
  stats_.lines += delivered;
  stats_.overlong_lines += splitter_.overlong_lines() - overlong_before;
  if (delivered > 0)
    stats_.last_line_ns = received_ns;
  return delivered;
}

void LineIntake::set_connecting(std::string reason) {
  change_state(LinkState::connecting, std::move(reason));
}

void LineIntake::set_connected(std::string reason) {
  {
    std::lock_guard lock(mutex_);
    ++stats_.connects;
    if (stats_.connects > 1)
      ++stats_.reconnects;
  }
  change_state(LinkState::connected, std::move(reason));
}

void LineIntake::set_disconnected(std::string reason) {
  const bool dropped = splitter_.drop_partial();
  {
    std::lock_guard lock(mutex_);
    if (dropped)
      ++stats_.partial_lines;
    ++stats_.failures;
    stats_.last_error = reason;
  }
  change_state(LinkState::disconnected, std::move(reason));
}

void LineIntake::set_stopped(std::string reason) {
  if (splitter_.drop_partial()) {
    std::lock_guard lock(mutex_);
    ++stats_.partial_lines;
  }
  change_state(LinkState::stopped, std::move(reason));
}

void LineIntake::detach_handlers() noexcept {
  on_line_ = nullptr;
  on_status_ = nullptr;
}

LinkState LineIntake::state() const {
  std::lock_guard lock(mutex_);
  return stats_.status.state;
}

LineSourceStats LineIntake::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

void LineIntake::change_state(LinkState state, std::string reason) {
  LinkStatus status{state, std::move(reason), clock_()};
  {
    std::lock_guard lock(mutex_);
    stats_.status = status;
  }
  if (on_status_)
    on_status_(status);
}

}  // namespace rv::firmware::transport

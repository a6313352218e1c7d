#pragma once
// Skew of one capture from the cameras' sync (flash X-contact) edges: skew = max - min of
// the exposure starts over the cameras that reported one, judged against window_ms.
// Boundary rule: a skew EQUAL to the window is within it ("fired within 35 ms"); one
// nanosecond more is outside. The comparison is in integer nanoseconds (window rounded to
// the nearest ns), so the boundary is exact. Pure functions, no I/O.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace rv::firmware {

// What one camera's sync line said in one capture.
struct SyncObservation {
  bool has_sync_line = false;
  std::optional<std::int64_t> exposure_start_ns;  // first sync edge after its release
};

enum class SkewVerdict {
  within_window,   // at least two cameras reported and max - min <= window
  outside_window,  // at least two cameras reported and max - min > window
  not_measured,    // fewer than two cameras reported (no sync lines, or edges missing)
};
std::string_view to_string(SkewVerdict verdict) noexcept;

struct SkewAssessment {
  SkewVerdict verdict = SkewVerdict::not_measured;
  std::optional<std::int64_t> skew_ns;    // max - min over reporters, when >= 2 reported
  std::optional<std::size_t> earliest;    // camera with the first exposure start
  std::optional<std::size_t> latest;      // camera with the last exposure start
  std::vector<std::size_t> reported;      // cameras with an exposure start
  std::vector<std::size_t> missing;       // cameras with a sync line but no edge
  std::vector<std::size_t> without_sync;  // cameras without a sync line (not measured)
  std::int64_t window_ns = 0;

  // The capture is good as far as timing goes: every camera with a sync line reported and
  // the skew is within the window. A camera without a sync line leaves the skew
  // unmeasured for it; that is recorded (without_sync) but does not fail the capture.
  bool acceptable() const noexcept {
    return verdict == SkewVerdict::within_window && missing.empty();
  }
};

SkewAssessment assess_skew(const std::vector<SyncObservation>& cameras, double window_ms);

}  // namespace rv::firmware

#pragma once
// A staggered release as few bulk writes as possible. Cameras whose delays are within
// `merge_tolerance_ns` of the earliest delay of a group share that group's write (they fire
// up to the tolerance early); each step asserts its cameras' release lines IN ADDITION to
// those already asserted, and every step writes all release lines in one bulk call. With no
// stagger (all delays equal, or compensation off) the schedule is a single write.
#include "rv/firmware/gpio_events.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rv::firmware {

class RigGpio;

inline constexpr std::int64_t kDefaultMergeToleranceNs = 500'000;  // 0.5 ms

struct ReleaseStep {
  std::int64_t offset_ns = 0;        // after the first write
  std::vector<std::size_t> cameras;  // released by this write (ascending)
};

struct ReleaseSchedule {
  std::vector<ReleaseStep> steps;  // ascending offset_ns; steps[0].offset_ns == 0
  std::size_t camera_count = 0;
};

// Groups cameras by delay (see above). Delays must be >= 0; a camera appears in one step.
ReleaseSchedule plan_release_schedule(const std::vector<std::int64_t>& delays_ns,
                                      std::int64_t merge_tolerance_ns = kDefaultMergeToleranceNs);

struct ReleaseResult {
  std::vector<BulkWriteTiming> writes;   // one per step
  std::vector<std::int64_t> release_ns;  // per camera: midpoint of the write that fired it
};

// Runs the schedule on `gpio`: waits (gpio.sleep_until_ns) until each step's offset after
// the first write's start and writes. Leaves the release lines asserted; release them with
// gpio.set_release(all false) after the hold time.
ReleaseResult execute_release_schedule(RigGpio& gpio, const ReleaseSchedule& schedule);

}  // namespace rv::firmware

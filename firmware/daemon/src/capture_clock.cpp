#include "rv/firmware/capture_clock.hpp"

#include <sys/timex.h>
#include <time.h>

#include <cmath>

namespace rv::firmware {

namespace {

std::int64_t clock_ns(clockid_t clock) {
  timespec ts{};
  ::clock_gettime(clock, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

struct Candidate {
  UtcSource source;
  std::int64_t utc_ns;
  std::optional<std::int64_t> uncertainty_ns;
};

bool better(const Candidate& a, const Candidate& b) {
  if (!a.uncertainty_ns)
    return false;
  if (!b.uncertainty_ns)
    return true;
  return *a.uncertainty_ns < *b.uncertainty_ns;
}

}  // namespace

ClockEvidence read_system_clocks() {
  ClockEvidence evidence;
  timex tx{};
  const int state = ::adjtimex(&tx);
  evidence.now_monotonic_ns = clock_ns(CLOCK_MONOTONIC);
  evidence.now_realtime_ns = clock_ns(CLOCK_REALTIME);
  evidence.kernel_synchronised = state != TIME_ERROR && state >= 0;
  if (evidence.kernel_synchronised)
    evidence.kernel_maxerror_ns = static_cast<std::int64_t>(tx.maxerror) * 1000;
  return evidence;
}

StoreTime capture_time(std::int64_t monotonic_ns, const ClockEvidence& evidence) {
  // The system clock at the capture instant: now, less the time since.
  const std::int64_t system_utc_ns =
      evidence.now_realtime_ns - (evidence.now_monotonic_ns - monotonic_ns);
  Candidate best{UtcSource::free_running, system_utc_ns, std::nullopt};

  if (evidence.kernel_synchronised && evidence.kernel_maxerror_ns) {
    const Candidate ntp{UtcSource::ntp, system_utc_ns, *evidence.kernel_maxerror_ns};
    if (better(ntp, best))
      best = ntp;
  }
  if (const auto& fix = evidence.latest_fix; fix && fix->utc_unix_ms) {
    const std::int64_t age_ns = monotonic_ns - fix->monotonic_ns;
    if (std::llabs(age_ns) <= kNmeaTimeMaxAgeNs) {
      const Candidate gnss{UtcSource::gnss, *fix->utc_unix_ms * 1'000'000 + age_ns,
                           kNmeaLatencyUncertaintyNs};
      if (better(gnss, best))
        best = gnss;
    }
  }
  if (const auto& pps = evidence.latest_pps) {
    const std::int64_t age_ns = evidence.now_monotonic_ns - pps->monotonic_ns;
    if (age_ns >= 0 && age_ns <= kPpsMaxAgeNs) {
      // 1 µs for the edge itself, and the offset's stated precision where gpsd gives it.
      double uncertainty_ns = 1000.0;
      if (pps->precision_log2_s)
        uncertainty_ns += std::ldexp(1e9, *pps->precision_log2_s);
      const Candidate timed{UtcSource::gnss_pps, system_utc_ns + pps->offset_ns,
                            static_cast<std::int64_t>(std::llround(uncertainty_ns))};
      if (better(timed, best))
        best = timed;
    }
  }
  return StoreTime{.monotonic_ns = monotonic_ns,
                   .utc_ns = best.utc_ns,
                   .utc_source = best.source,
                   .utc_uncertainty_ns = best.uncertainty_ns};
}

}  // namespace rv::firmware

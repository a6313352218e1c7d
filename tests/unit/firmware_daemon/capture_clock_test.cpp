// A capture's UTC: the best-known clock wins (PPS, a synchronised kernel clock, NMEA time,
// the free-running system clock), with its source and uncertainty recorded.
#include <doctest/doctest.h>

#include "rv/firmware/capture_clock.hpp"

namespace fw = rv::firmware;

namespace {

fw::ClockEvidence clocks() {
  fw::ClockEvidence evidence;
  evidence.now_monotonic_ns = 5'000'000'000'000;
  evidence.now_realtime_ns = 1'781'000'000'000'000'000;  // 2026-06
  return evidence;
}

constexpr std::int64_t kCapture = 5'000'000'000'000 - 2'000'000;  // 2 ms ago

}  // namespace

TEST_CASE("capture clock: nothing known is the free-running system clock, uncertainty unknown") {
  const auto t = fw::capture_time(kCapture, clocks());
  CHECK(t.utc_source == fw::UtcSource::free_running);
  CHECK_FALSE(t.utc_uncertainty_ns.has_value());
  CHECK(t.utc_ns == 1'781'000'000'000'000'000 - 2'000'000);  // now minus the 2 ms since
  CHECK(t.monotonic_ns == kCapture);
}

TEST_CASE("capture clock: a synchronised kernel clock is ntp with its maxerror") {
  auto evidence = clocks();
  evidence.kernel_synchronised = true;
  evidence.kernel_maxerror_ns = 5'000'000;
  const auto t = fw::capture_time(kCapture, evidence);
  CHECK(t.utc_source == fw::UtcSource::ntp);
  CHECK(t.utc_uncertainty_ns == 5'000'000);
}

TEST_CASE("capture clock: NMEA time beats a free clock, loses to a good NTP clock") {
  auto evidence = clocks();
  rv::firmware::sensors::GnssFix fix;
  fix.monotonic_ns = kCapture - 700'000'000;   // its first sentence came 0.7 s before
  fix.utc_unix_ms = 1'781'000'000'000 - 1000;  // and names a time 1 s before "now"
  evidence.latest_fix = fix;
  auto t = fw::capture_time(kCapture, evidence);
  CHECK(t.utc_source == fw::UtcSource::gnss);
  CHECK(t.utc_uncertainty_ns == fw::kNmeaLatencyUncertaintyNs);
  CHECK(t.utc_ns == fix.utc_unix_ms.value() * 1'000'000 + 700'000'000);
  evidence.kernel_synchronised = true;
  evidence.kernel_maxerror_ns = 20'000'000;  // chrony: 20 ms
  t = fw::capture_time(kCapture, evidence);
  CHECK(t.utc_source == fw::UtcSource::ntp);
  // A fix older than 10 s is not used at all.
  evidence.kernel_synchronised = false;
  evidence.latest_fix->monotonic_ns = kCapture - 11'000'000'000;
  CHECK(fw::capture_time(kCapture, evidence).utc_source == fw::UtcSource::free_running);
}

TEST_CASE("capture clock: a fresh PPS offset corrects the system clock, a stale one is ignored") {
  auto evidence = clocks();
  evidence.kernel_synchronised = true;
  evidence.kernel_maxerror_ns = 20'000'000;
  rv::firmware::sensors::PpsSample pps;
  pps.monotonic_ns = evidence.now_monotonic_ns - 300'000'000;
  pps.offset_ns = -1234;
  pps.precision_log2_s = -20;  // ~0.95 µs
  evidence.latest_pps = pps;
  const auto t = fw::capture_time(kCapture, evidence);
  CHECK(t.utc_source == fw::UtcSource::gnss_pps);
  CHECK(t.utc_ns == 1'781'000'000'000'000'000 - 2'000'000 - 1234);
  CHECK(t.utc_uncertainty_ns.value() == doctest::Approx(1000 + 954).epsilon(0.01));
  evidence.latest_pps->monotonic_ns = evidence.now_monotonic_ns - 11'000'000'000;
  CHECK(fw::capture_time(kCapture, evidence).utc_source == fw::UtcSource::ntp);
}

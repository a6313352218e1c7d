#include "rv/firmware/capture_firing.hpp"

#include "rv/firmware/lag_compensation.hpp"
#include "rv/firmware/rig_config.hpp"
#include "rv/firmware/simulated_rig_gpio.hpp"

#include <doctest/doctest.h>

#include <algorithm>

using namespace rv::firmware;

namespace {
const RigConfig& sim_rig() {
  static const RigConfig config = load_rig_config(RV_RIGS_DIR "/sim.toml");
  return config;
}

std::vector<const LineChange*> changes_of(const SimulatedRigGpio& gpio, OutputRole role,
                                          bool value) {
  std::vector<const LineChange*> out;
  for (const LineChange& change : gpio.changes()) {
    if (change.role == role && change.value == value)
      out.push_back(&change);
  }
  return out;
}

// Lags whose raw spread (130 - 60 = 70 ms) is twice the 35 ms window.
SimulatedGpioOptions slow_and_fast_cameras(std::uint64_t seed) {
  SimulatedGpioOptions options;
  options.seed = seed;
  options.cameras = {{.lag_mean_ms = 80.0, .lag_jitter_ms = 3.0, .fires = true},
                     {.lag_mean_ms = 130.0, .lag_jitter_ms = 3.0, .fires = true},
                     {.lag_mean_ms = 60.0, .lag_jitter_ms = 3.0, .fires = true}};
  return options;
}
}  // namespace

TEST_CASE("fire: wake precedes the one bulk release by wake_lead_ms, then both drop") {
  SimulatedRigGpio gpio(sim_rig());
  const FireTiming timing = fire_timing_from_config(sim_rig().timing);
  CHECK(timing.wake_lead_ns == 500'000'000);
  const FireRecord record = fire_capture(gpio, plan_release_schedule({0, 0, 0}), timing);

  const auto wake_on = changes_of(gpio, OutputRole::wake, true);
  const auto release_on = changes_of(gpio, OutputRole::release, true);
  const auto release_off = changes_of(gpio, OutputRole::release, false);
  const auto wake_off = changes_of(gpio, OutputRole::wake, false);
  REQUIRE(wake_on.size() == 3);
  REQUIRE(release_on.size() == 3);
  REQUIRE(release_off.size() == 3);
  REQUIRE(wake_off.size() == 3);
  // All release lines changed in one write, and were the only lines that write touched.
  for (const LineChange* c : release_on)
    CHECK(c->write_index == release_on[0]->write_index);
  CHECK(gpio.writes()[release_on[0]->write_index].lines_written == 3);
  CHECK(std::count_if(gpio.writes().begin(), gpio.writes().end(),
                      [](const WriteRecord& w) { return w.role == OutputRole::release; }) == 2);
  // Wake precedes release by the configured lead (plus at most one write's duration).
  const std::int64_t lead_ns = release_on[0]->time_ns - wake_on[0]->time_ns;
  CHECK(lead_ns >= 500'000'000);
  CHECK(lead_ns <= 500'000'000 + 20'000);
  // The release is held, then dropped in one write; the wake lines drop last.
  CHECK(release_off[0]->time_ns - release_on[0]->time_ns >= timing.release_hold_ns);
  for (const LineChange* c : release_off)
    CHECK(c->write_index == release_off[0]->write_index);
  CHECK(wake_off[0]->time_ns > release_off[0]->time_ns);
  CHECK(record.release.writes.size() == 1);
  // Every camera's exposure start is the simulated truth.
  REQUIRE(record.sync.size() == 3);
  for (const SimulatedResponse& r : gpio.responses())
    CHECK(record.sync[r.camera].exposure_start_ns == r.sync_ns);
  // sim.toml's lags (80, 85, 58 ms, 2 ms jitter) are inside 35 ms without compensation.
  const SkewAssessment skew = assess_skew(record.sync, sim_rig().timing.window_ms);
  CHECK(skew.verdict == SkewVerdict::within_window);
  CHECK(skew.acceptable());
}

TEST_CASE("fire: a camera that never fires is reported missing, the capture still completes") {
  SimulatedGpioOptions options = slow_and_fast_cameras(3);
  options.cameras[1].fires = false;
  SimulatedRigGpio gpio(sim_rig(), options);
  const std::int64_t start_ns = gpio.now_ns();
  const FireRecord record = fire_capture(gpio, plan_release_schedule({0, 0, 0}), FireTiming{});
  const SkewAssessment skew = assess_skew(record.sync, 35.0);
  CHECK(skew.missing == std::vector<std::size_t>{1});
  CHECK(skew.reported == std::vector<std::size_t>{0, 2});
  CHECK_FALSE(skew.acceptable());
  // It waited the sync timeout, in simulated time only.
  CHECK(gpio.now_ns() - start_ns >= FireTiming{}.wake_lead_ns + FireTiming{}.sync_timeout_ns);
  CHECK_FALSE(gpio.wake_level(0));
  CHECK_FALSE(gpio.release_level(1));
}

TEST_CASE("fire: without sync lines the skew is recorded as not measured") {
  RigConfig config = sim_rig();
  for (CameraConfig& camera : config.cameras)
    camera.lines.sync.reset();
  SimulatedRigGpio gpio(config);
  const FireRecord record = fire_capture(gpio, plan_release_schedule({0, 0, 0}), FireTiming{});
  const SkewAssessment skew = assess_skew(record.sync, 35.0);
  CHECK(skew.verdict == SkewVerdict::not_measured);
  CHECK(skew.without_sync.size() == 3);
  CHECK(gpio.pending_edges() == 0);
}

TEST_CASE("fire: a trigger press during the capture is handed back, not lost") {
  SimulatedRigGpio gpio(sim_rig());
  gpio.press_trigger(gpio.now_ns() + 100'000'000);  // during the wake lead
  const FireRecord record = fire_capture(gpio, plan_release_schedule({0, 0, 0}), FireTiming{});
  REQUIRE(record.other_edges.size() == 1);
  CHECK(record.other_edges[0].source == EdgeSource::trigger);
}

TEST_CASE("compensation: raw skew above 35 ms is brought under it within ~10 captures") {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    CAPTURE(seed);
    SimulatedRigGpio gpio(sim_rig(), slow_and_fast_cameras(seed));
    LagEstimator lags = LagEstimator::from_config(sim_rig());  // nominal 80, 85, 58 ms: wrong
    const TimingConfig& timing = sim_rig().timing;             // on, bounded at 80 ms
    REQUIRE(timing.lag_compensation);

    // Uncompensated, the raw skew is far outside the window.
    const FireRecord raw = fire_capture(gpio, plan_release_schedule({0, 0, 0}), FireTiming{});
    const SkewAssessment raw_skew = assess_skew(raw.sync, timing.window_ms);
    CHECK(raw_skew.verdict == SkewVerdict::outside_window);
    CHECK(*raw_skew.skew_ns > 50'000'000);

    std::vector<std::int64_t> skews_ns;
    for (int capture = 0; capture < 10; ++capture) {
      const auto delays = compensation_delays_ns(lags.estimates_ns(), timing.max_compensation_ms,
                                                 timing.lag_compensation);
      const ReleaseSchedule schedule = plan_release_schedule(delays);
      const FireRecord record = fire_capture(gpio, schedule, FireTiming{});
      std::vector<std::optional<std::int64_t>> starts;
      for (const SyncObservation& s : record.sync)
        starts.push_back(s.exposure_start_ns);
      lags.add_capture(record.release.release_ns, starts);
      const SkewAssessment skew = assess_skew(record.sync, timing.window_ms);
      REQUIRE(skew.skew_ns);
      skews_ns.push_back(*skew.skew_ns);
      if (capture == 0)
        CHECK(skew.verdict == SkewVerdict::outside_window);  // nominal lags are wrong
      if (capture >= 1) {
        CHECK(skew.verdict == SkewVerdict::within_window);
        CHECK(record.release.writes.size() == 3);  // one bulk write per stagger step
      }
    }
    // Learnt lags within a few ms of the truth; the last captures well inside the window.
    const auto estimates = lags.estimates_ns();
    CHECK(std::abs(estimates[0] - 80'000'000) < 4'000'000);
    CHECK(std::abs(estimates[1] - 130'000'000) < 4'000'000);
    CHECK(std::abs(estimates[2] - 60'000'000) < 4'000'000);
    CHECK(skews_ns.back() < 20'000'000);
  }
}

TEST_CASE("compensation: bounded by max_compensation_ms, and off means one write") {
  SimulatedGpioOptions options = slow_and_fast_cameras(11);
  options.cameras[1].lag_mean_ms = 250.0;  // 190 ms slower than the fastest
  SimulatedRigGpio gpio(sim_rig(), options);
  LagEstimator lags({80.0, 250.0, 60.0});
  const auto delays = compensation_delays_ns(lags.estimates_ns(), 80.0, true);
  CHECK(delays == std::vector<std::int64_t>{80'000'000, 0, 80'000'000});
  const FireRecord record = fire_capture(gpio, plan_release_schedule(delays), FireTiming{});
  REQUIRE(record.release.writes.size() == 2);  // cameras 0 and 2 share the second write
  CHECK(record.release.release_ns[0] == record.release.release_ns[2]);
  CHECK(record.release.release_ns[0] - record.release.release_ns[1] >= 80'000'000);
  CHECK(record.release.release_ns[0] - record.release.release_ns[1] <= 80'000'000 + 20'000);
  CHECK(assess_skew(record.sync, 35.0).verdict == SkewVerdict::outside_window);  // and says so

  const auto off = compensation_delays_ns(lags.estimates_ns(), 80.0, false);
  const FireRecord plain = fire_capture(gpio, plan_release_schedule(off), FireTiming{});
  CHECK(plain.release.writes.size() == 1);
}

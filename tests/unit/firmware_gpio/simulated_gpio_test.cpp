#include "rv/firmware/make_rig_gpio.hpp"
#include "rv/firmware/simulated_rig_gpio.hpp"

#include "rv/firmware/rig_config.hpp"

#include "rv/core/error.hpp"

#include <doctest/doctest.h>

#include <set>

using namespace rv::firmware;

namespace {
const RigConfig& sim_rig() {
  static const RigConfig config = load_rig_config(RV_RIGS_DIR "/sim.toml");
  return config;
}
}  // namespace

TEST_CASE("sim gpio: set_release is one write changing every release line") {
  SimulatedRigGpio gpio(sim_rig());
  const std::int64_t start_ns = gpio.now_ns();
  const BulkWriteTiming t = gpio.set_release({true, true, true});
  CHECK(t.before_ns == start_ns);
  CHECK(t.after_ns == start_ns + 20'000);
  REQUIRE(gpio.writes().size() == 1);
  CHECK(gpio.writes()[0].role == OutputRole::release);
  CHECK(gpio.writes()[0].lines_written == 3);
  REQUIRE(gpio.changes().size() == 3);
  std::set<unsigned> lines;
  for (const LineChange& change : gpio.changes()) {
    CHECK(change.write_index == 0);
    CHECK(change.value);
    CHECK(change.time_ns == t.midpoint_ns());
    lines.insert(change.line);
  }
  CHECK(lines == std::set<unsigned>{6, 26, 21});  // sim.toml's release lines
  CHECK_THROWS_WITH_AS(gpio.set_release({true}),
                       "simulated GPIO: set_release got 1 values for 3 release lines", rv::Error);
}

TEST_CASE("sim gpio: cameras answer the release edge with a sync edge after their lag") {
  SimulatedGpioOptions options;
  options.cameras = {{.lag_mean_ms = 80.0, .lag_jitter_ms = 0.0, .fires = true},
                     {.lag_mean_ms = 10.0, .lag_jitter_ms = 0.0, .fires = true},
                     {.lag_mean_ms = 50.0, .lag_jitter_ms = 0.0, .fires = false}};
  SimulatedRigGpio gpio(sim_rig(), options);
  const BulkWriteTiming t = gpio.set_release({true, true, true});
  const auto first = gpio.wait_edge(1'000'000'000);
  REQUIRE(first);
  CHECK(first->source == EdgeSource::sync);
  CHECK(first->camera == 1);
  CHECK(first->direction == EdgeDirection::falling);
  CHECK(first->timestamp_ns == t.midpoint_ns() + 10'000'000);
  CHECK(gpio.now_ns() == first->timestamp_ns);  // the clock moved to the edge
  const auto second = gpio.wait_edge(1'000'000'000);
  REQUIRE(second);
  CHECK(second->camera == 0);
  CHECK(second->timestamp_ns == t.midpoint_ns() + 80'000'000);
  CHECK_FALSE(gpio.wait_edge(1'000'000'000));  // camera 2 never fires
  CHECK(gpio.now_ns() == second->timestamp_ns + 1'000'000'000);
  REQUIRE(gpio.responses().size() == 3);
  CHECK_FALSE(gpio.responses()[2].sync_ns);
  // Holding the line does not fire again; only a new rising edge does.
  gpio.set_release({true, true, true});
  CHECK(gpio.responses().size() == 3);
  CHECK(gpio.writes().back().lines_written == 3);
}

TEST_CASE("sim gpio: lags are seeded, jittered and never negative") {
  SimulatedGpioOptions options;
  options.cameras.assign(
      3, SimulatedCameraTiming{.lag_mean_ms = 1.0, .lag_jitter_ms = 5.0, .fires = true});
  const auto run = [&](std::uint64_t seed) {
    options.seed = seed;
    SimulatedRigGpio gpio(sim_rig(), options);
    std::vector<std::int64_t> lags;
    for (int i = 0; i < 50; ++i) {
      gpio.set_release({true, true, true});
      gpio.set_release({false, false, false});
    }
    for (const SimulatedResponse& r : gpio.responses())
      lags.push_back(*r.sync_ns - r.release_ns);
    return lags;
  };
  const auto a = run(7);
  CHECK(a == run(7));
  CHECK(a != run(8));
  std::size_t clipped = 0;
  for (std::int64_t lag : a) {
    CHECK(lag >= 0);
    if (lag == 0)
      ++clipped;
  }
  CHECK(clipped > 0);  // mean 1 ms, jitter 5 ms: many draws fall below zero and are clipped
}

TEST_CASE("sim gpio: trigger presses are debounced, falling edges only unless both requested") {
  SimulatedRigGpio gpio(sim_rig());  // debounce_ms = 20
  const std::int64_t t0 = gpio.now_ns() + 1'000'000'000;
  gpio.press_trigger(t0, 150'000'000, /*bounces=*/5, /*bounce_period_ns=*/1'000'000);
  const auto press = gpio.wait_edge(2'000'000'000);
  REQUIRE(press);
  CHECK(press->source == EdgeSource::trigger);
  CHECK(press->direction == EdgeDirection::falling);
  CHECK(press->timestamp_ns == t0);
  CHECK_FALSE(gpio.wait_edge(2'000'000'000));  // the chatter is ignored, the release not reported

  GpioRequestOptions both;
  both.trigger_edges = TriggerEdges::both;
  SimulatedRigGpio gpio2(plan_gpio_lines(sim_rig(), both), {});
  const std::int64_t t1 = gpio2.now_ns() + 1'000;
  gpio2.press_trigger(t1, 150'000'000, 3, 2'000'000);
  const auto down = gpio2.wait_edge(1'000'000'000);
  const auto up = gpio2.wait_edge(1'000'000'000);
  REQUIRE(down);
  REQUIRE(up);
  CHECK(down->direction == EdgeDirection::falling);
  CHECK(up->direction == EdgeDirection::rising);
  CHECK(up->timestamp_ns == t1 + 150'000'000);
  CHECK_FALSE(gpio2.wait_edge(1'000'000'000));

  // Two real presses 20 ms apart (the debounce time exactly) are both accepted.
  SimulatedRigGpio gpio3(sim_rig());
  const std::int64_t t2 = gpio3.now_ns() + 1'000;
  gpio3.inject_edge({.source = EdgeSource::trigger,
                     .camera = 0,
                     .direction = EdgeDirection::falling,
                     .timestamp_ns = t2});
  gpio3.inject_edge({.source = EdgeSource::trigger,
                     .camera = 0,
                     .direction = EdgeDirection::falling,
                     .timestamp_ns = t2 + 19'999'999});
  gpio3.inject_edge({.source = EdgeSource::trigger,
                     .camera = 0,
                     .direction = EdgeDirection::falling,
                     .timestamp_ns = t2 + 20'000'000});
  CHECK(gpio3.wait_edge(0) == std::nullopt);  // nothing has happened yet at 'now'
  const auto e1 = gpio3.wait_edge(1'000'000'000);
  const auto e2 = gpio3.wait_edge(1'000'000'000);
  REQUIRE(e1);
  REQUIRE(e2);
  CHECK(e2->timestamp_ns - e1->timestamp_ns == 20'000'000);
  CHECK(gpio3.pending_edges() == 0);
}

TEST_CASE("sim gpio: wait_edge(0) polls, status LED and buzzer are recorded") {
  SimulatedRigGpio gpio(sim_rig());
  const std::int64_t now = gpio.now_ns();
  CHECK_FALSE(gpio.wait_edge(0));
  CHECK(gpio.now_ns() == now);
  gpio.set_status_led(true);
  gpio.set_buzzer(true);
  gpio.set_buzzer(false);
  CHECK(gpio.status_led_level());
  CHECK_FALSE(gpio.buzzer_level());
  REQUIRE(gpio.changes().size() == 3);
  CHECK(gpio.changes()[0].role == OutputRole::status_led);
  CHECK(gpio.changes()[0].line == 27);
  CHECK(gpio.changes()[2].line == 22);
  CHECK(to_string(OutputRole::buzzer) == "buzzer");
}

TEST_CASE("make_rig_gpio: sim rigs get the simulated driver on the shared clock") {
  auto clock = std::make_shared<SimulatedClock>(5'000);
  const std::unique_ptr<RigGpio> gpio = make_rig_gpio(sim_rig(), {}, clock);
  REQUIRE(dynamic_cast<SimulatedRigGpio*>(gpio.get()) != nullptr);
  CHECK(gpio->now_ns() == 5'000);
  clock->advance_by(10);
  CHECK(gpio->now_ns() == 5'010);
  clock->advance_to(0);  // never backwards
  CHECK(gpio->now_ns() == 5'010);
  CHECK(gpio->camera_count() == 3);
  CHECK(gpio->plan().any_sync());
  CHECK(describe_line(gpio->plan(), 6) == "release of camera 'sky'");
  CHECK(describe_line(gpio->plan(), 17) == "trigger");
  CHECK(describe_line(gpio->plan(), 63) == "unused");
}

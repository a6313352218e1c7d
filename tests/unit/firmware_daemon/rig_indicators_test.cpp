// The LED and buzzer patterns the technician learns (docs/guides/field-technician.md): the
// tables themselves, and their playing on an event loop with durations scaled down 100×.
#include <doctest/doctest.h>

#include <boost/asio/io_context.hpp>

#include <chrono>
#include <vector>

#include "rv/firmware/rig_indicators.hpp"

namespace fw = rv::firmware;
using namespace std::chrono_literals;

namespace {

struct Output {
  bool led;
  bool buzzer;
};

int beeps(const std::vector<fw::IndicatorStep>& steps) {
  int count = 0;
  for (const auto& step : steps)
    count += step.buzzer ? 1 : 0;
  return count;
}

}  // namespace

TEST_CASE("indicators: each signal has its documented pattern") {
  const auto clean = fw::indicator_pattern(fw::IndicatorSignal::capture_clean);
  CHECK(beeps(clean) == 1);
  CHECK(clean.front().duration == 80ms);
  const auto flagged = fw::indicator_pattern(fw::IndicatorSignal::capture_flagged);
  CHECK(beeps(flagged) == 3);
  const auto refused = fw::indicator_pattern(fw::IndicatorSignal::capture_refused);
  REQUIRE(refused.size() == 1);
  CHECK(refused.front().buzzer);
  CHECK_FALSE(refused.front().led);
  CHECK(refused.front().duration == 1000ms);
  const auto started = fw::indicator_pattern(fw::IndicatorSignal::capture_started);
  CHECK_FALSE(started.front().led);  // LED off while a capture is not yet durable
  const auto blink = fw::not_ready_blink();
  REQUIRE(blink.size() == 2);
  CHECK(blink[0].led != blink[1].led);
  CHECK(blink[0].duration + blink[1].duration == 1000ms);  // 1 Hz
}

TEST_CASE("indicators: a flagged capture beeps three times, then the LED rests steady on") {
  boost::asio::io_context io;
  std::vector<Output> outputs;
  fw::RigIndicators indicators(
      io,
      [&](bool led, bool buzzer) {
        outputs.push_back({led, buzzer});
      },
      0.01);
  indicators.set_ready(true);
  REQUIRE(outputs.size() == 1);
  CHECK(outputs.back().led);
  CHECK_FALSE(outputs.back().buzzer);

  indicators.signal(fw::IndicatorSignal::capture_flagged);
  io.run_for(200ms);  // the pattern lasts 400 ms × 0.01
  int rising_buzzer = 0;
  for (std::size_t i = 1; i < outputs.size(); ++i)
    if (outputs[i].buzzer && !outputs[i - 1].buzzer)
      ++rising_buzzer;
  CHECK(rising_buzzer == 3);
  CHECK(outputs.back().led);
  CHECK_FALSE(outputs.back().buzzer);
}

TEST_CASE("indicators: not ready blinks until ready, a new signal cuts the old one short") {
  boost::asio::io_context io;
  std::vector<Output> outputs;
  fw::RigIndicators indicators(
      io,
      [&](bool led, bool buzzer) {
        outputs.push_back({led, buzzer});
      },
      0.01);
  indicators.set_ready(false);
  io.run_for(60ms);  // six periods of 10 ms
  int led_changes = 0;
  for (std::size_t i = 1; i < outputs.size(); ++i)
    if (outputs[i].led != outputs[i - 1].led)
      ++led_changes;
  CHECK(led_changes >= 6);  // ~11 at exactly 5 ms per half period; timers may run late
  for (const auto& output : outputs)
    CHECK_FALSE(output.buzzer);

  io.restart();
  indicators.signal(fw::IndicatorSignal::capture_refused);  // 10 ms tone
  indicators.signal(fw::IndicatorSignal::capture_clean);    // replaces it at once
  CHECK(outputs.back().buzzer);
  CHECK(outputs.back().led);
  indicators.set_ready(true);
  io.run_for(50ms);
  CHECK(outputs.back().led);  // resting steady on after the beep
  CHECK_FALSE(outputs.back().buzzer);

  indicators.stop();
  CHECK_FALSE(outputs.back().led);
  CHECK_FALSE(outputs.back().buzzer);
}

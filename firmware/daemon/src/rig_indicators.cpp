#include "rv/firmware/rig_indicators.hpp"

#include <cmath>
#include <utility>

namespace rv::firmware {

namespace {

using std::chrono::milliseconds;

// Beeps short enough not to mask a second press, long enough to hear outdoors with wind:
// 80 ms on, 80 ms off (three of them last under half a second).
constexpr milliseconds kBeep{80};
constexpr milliseconds kGap{80};
constexpr milliseconds kLongTone{1000};
constexpr milliseconds kBlinkHalfPeriod{500};

}  // namespace

std::string_view to_string(IndicatorSignal signal) noexcept {
  switch (signal) {
    case IndicatorSignal::capture_started:
      return "capture_started";
    case IndicatorSignal::capture_clean:
      return "capture_clean";
    case IndicatorSignal::capture_flagged:
      return "capture_flagged";
    case IndicatorSignal::capture_refused:
      break;
  }
  return "capture_refused";
}

std::vector<IndicatorStep> indicator_pattern(IndicatorSignal signal) {
  switch (signal) {
    case IndicatorSignal::capture_started:
      return {{false, false, milliseconds{0}}};
    case IndicatorSignal::capture_clean:
      return {{true, true, kBeep}};
    case IndicatorSignal::capture_flagged:
      return {{true, true, kBeep},
              {true, false, kGap},
              {true, true, kBeep},
              {true, false, kGap},
              {true, true, kBeep}};
    case IndicatorSignal::capture_refused:
      break;
  }
  return {{false, true, kLongTone}};
}

std::vector<IndicatorStep> not_ready_blink() {
  return {{true, false, kBlinkHalfPeriod}, {false, false, kBlinkHalfPeriod}};
}

RigIndicators::RigIndicators(boost::asio::io_context& io, Apply apply, double time_scale)
    : timer_(io), apply_(std::move(apply)), time_scale_(time_scale) {}

void RigIndicators::set_ready(bool ready) {
  const bool changed = ready != ready_;
  ready_ = ready;
  if (resting_ && (changed || steps_.empty()))
    play_rest();
}

void RigIndicators::signal(IndicatorSignal signal) {
  resting_ = false;
  play(indicator_pattern(signal), false);
}

void RigIndicators::stop() {
  stopped_ = true;
  timer_.cancel();
  apply_(false, false);
}

void RigIndicators::play_rest() {
  resting_ = true;
  if (ready_) {
    play({{true, false, milliseconds{0}}}, false);
  } else {
    play(not_ready_blink(), true);
  }
}

void RigIndicators::play(std::vector<IndicatorStep> steps, bool repeat) {
  if (stopped_)
    return;
  timer_.cancel();
  ++generation_;  // a wait that already completed must not step the new pattern
  steps_ = std::move(steps);
  repeat_ = repeat;
  next_ = 0;
  step();
}

void RigIndicators::step() {
  if (stopped_)
    return;
  if (next_ >= steps_.size()) {
    if (repeat_) {
      next_ = 0;
    } else {
      if (!resting_)
        play_rest();
      return;
    }
  }
  const IndicatorStep current = steps_[next_++];
  apply_(current.led, current.buzzer);
  if (current.duration.count() == 0)
    return;  // held until the next signal
  const auto scaled = std::chrono::microseconds(
      std::llround(static_cast<double>(current.duration.count()) * 1000.0 * time_scale_));
  timer_.expires_after(scaled);
  timer_.async_wait([this, generation = generation_](const boost::system::error_code& error) {
    if (!error && generation == generation_)
      step();
  });
}

}  // namespace rv::firmware

#include "rv/firmware/libgpiod_rig_gpio.hpp"

#include "rv/core/error.hpp"
#include "rv/core/logging.hpp"

#include <gpiod.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <deque>

namespace rv::firmware {
namespace {

std::int64_t monotonic_ns() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

std::string errno_text(int errno_value) {
  return std::strerror(errno_value);
}

struct ChipCloser {
  void operator()(gpiod_chip* chip) const noexcept {
    if (chip)
      ::gpiod_chip_close(chip);
  }
};
using ChipHandle = std::unique_ptr<gpiod_chip, ChipCloser>;

// Path, name or label, as documented in the header; one sentence on failure.
ChipHandle open_chip(const std::string& chip) {
  if (chip.empty())
    throw Error("cannot open GPIO chip: the rig file's [gpio] chip is empty");
  gpiod_chip* handle = nullptr;
  std::string how;
  if (chip.front() == '/') {
    handle = ::gpiod_chip_open(chip.c_str());
    how = "'" + chip + "'";
  } else if (chip.rfind("gpiochip", 0) == 0) {
    handle = ::gpiod_chip_open_by_name(chip.c_str());
    how = "'" + chip + "' (/dev/" + chip + ")";
  } else {
    handle = ::gpiod_chip_open_by_label(chip.c_str());
    how = "labelled '" + chip + "' (searched /dev/gpiochip*)";
  }
  if (!handle) {
    const int error = errno;
    throw Error("cannot open GPIO chip " + how + ": " + errno_text(error) +
                (error == ENOENT
                     ? " (no such chip on this board; check [gpio] chip in the rig file)"
                 : error == EACCES ? " (rigd needs read-write access to the chip device)"
                                   : ""));
  }
  return ChipHandle(handle);
}

std::string chip_name(gpiod_chip* chip) {
  const char* name = ::gpiod_chip_name(chip);
  return name ? name : "?";
}

std::string join_offsets(const std::vector<unsigned>& offsets) {
  std::string out;
  for (unsigned offset : offsets)
    out += (out.empty() ? "" : ", ") + std::to_string(offset);
  return out;
}

}  // namespace

struct LibgpiodRigGpio::Lines {
  ChipHandle chip;
  std::string name;  // the chip's kernel name, for messages
  gpiod_line* trigger = nullptr;
  gpiod_line_bulk wake{};
  gpiod_line_bulk release{};
  std::vector<gpiod_line*> sync;  // per camera; null without a sync line
  gpiod_line* status_led = nullptr;
  gpiod_line* buzzer = nullptr;
  std::deque<EdgeEvent> pending;  // read from the kernel, not yet returned
  bool clock_checked = false;

  gpiod_line* get(const GpioLinePlan& plan, unsigned offset) {
    gpiod_line* line = ::gpiod_chip_get_line(chip.get(), offset);
    if (!line) {
      const int error = errno;
      throw Error("GPIO chip '" + name + "' has no line " + std::to_string(offset) + " (" +
                  describe_line(plan, offset) + "; the chip has " +
                  std::to_string(::gpiod_chip_num_lines(chip.get())) +
                  " lines): " + errno_text(error));
    }
    return line;
  }

  // Requests `bulk` with one ioctl; on failure names every line, its role and, when busy,
  // the consumer that holds it.
  void request(const GpioLinePlan& plan, gpiod_line_bulk& bulk, int type, const char* as) {
    gpiod_line_request_config config{};
    config.consumer = plan.options.consumer.c_str();
    config.request_type = type;
    config.flags = 0;
    const std::vector<int> zeros(GPIOD_LINE_BULK_MAX_LINES, 0);
    const bool output = type == GPIOD_LINE_REQUEST_DIRECTION_OUTPUT;
    if (::gpiod_line_request_bulk(&bulk, &config, output ? zeros.data() : nullptr) == 0)
      return;
    const int error = errno;
    std::vector<unsigned> offsets;
    std::string roles;
    std::string holders;
    for (unsigned i = 0; i < bulk.num_lines; ++i) {
      gpiod_line* line = bulk.lines[i];
      const unsigned offset = ::gpiod_line_offset(line);
      offsets.push_back(offset);
      roles += (roles.empty() ? "" : ", ") + describe_line(plan, offset);
      if (::gpiod_line_update(line) == 0 && ::gpiod_line_is_used(line)) {
        const char* consumer = ::gpiod_line_consumer(line);
        holders += (holders.empty() ? "" : ", ") + std::string("line ") + std::to_string(offset) +
                   " is held by '" + (consumer ? consumer : "?") + "'";
      }
    }
    throw Error("cannot request GPIO line" + std::string(offsets.size() > 1 ? "s " : " ") +
                join_offsets(offsets) + " (" + roles + ") on '" + name + "' as " + as + " for " +
                plan.options.consumer + ": " + errno_text(error) +
                (holders.empty() ? "" : " (" + holders + ")"));
  }

  void request_one(const GpioLinePlan& plan, gpiod_line* line, int type, const char* as) {
    gpiod_line_bulk bulk{};
    ::gpiod_line_bulk_init(&bulk);
    ::gpiod_line_bulk_add(&bulk, line);
    request(plan, bulk, type, as);
  }

  BulkWriteTiming write(gpiod_line_bulk& bulk, const std::vector<int>& values, const char* what) {
    BulkWriteTiming timing;
    timing.before_ns = monotonic_ns();
    const int rc = ::gpiod_line_set_value_bulk(&bulk, values.data());
    timing.after_ns = monotonic_ns();
    if (rc != 0) {
      const int error = errno;
      std::vector<unsigned> offsets;
      for (unsigned i = 0; i < bulk.num_lines; ++i)
        offsets.push_back(::gpiod_line_offset(bulk.lines[i]));
      throw Error("cannot set GPIO " + std::string(what) + " lines " + join_offsets(offsets) +
                  " on '" + name + "': " + errno_text(error));
    }
    return timing;
  }

  void set_single(gpiod_line* line, bool on, const char* what) {
    if (!line)
      return;
    if (::gpiod_line_set_value(line, on ? 1 : 0) != 0) {
      const int error = errno;
      throw Error("cannot set GPIO " + std::string(what) + " line " +
                  std::to_string(::gpiod_line_offset(line)) + " on '" + name +
                  "': " + errno_text(error));
    }
  }
};

LibgpiodRigGpio::LibgpiodRigGpio(const RigConfig& config, const GpioRequestOptions& options)
    : LibgpiodRigGpio(plan_gpio_lines(config, options)) {}

LibgpiodRigGpio::LibgpiodRigGpio(GpioLinePlan plan)
    : plan_(std::move(plan)),
      debouncer_(TriggerDebouncer::from_milliseconds(plan_.debounce_ms)),
      lines_(std::make_unique<Lines>()) {
  Lines& l = *lines_;
  if (plan_.camera_count() > GPIOD_LINE_BULK_MAX_LINES) {
    throw Error("cannot drive " + std::to_string(plan_.camera_count()) +
                " cameras' release lines in one libgpiod bulk write (at most " +
                std::to_string(GPIOD_LINE_BULK_MAX_LINES) + ")");
  }
  l.chip = open_chip(plan_.chip);
  l.name = chip_name(l.chip.get());

  l.trigger = l.get(plan_, plan_.trigger);
  l.request_one(plan_, l.trigger,
                plan_.options.trigger_edges == TriggerEdges::both
                    ? GPIOD_LINE_REQUEST_EVENT_BOTH_EDGES
                    : GPIOD_LINE_REQUEST_EVENT_FALLING_EDGE,
                "an edge-event input");

  ::gpiod_line_bulk_init(&l.wake);
  ::gpiod_line_bulk_init(&l.release);
  for (const CameraLinePlan& camera : plan_.cameras) {
    ::gpiod_line_bulk_add(&l.wake, l.get(plan_, camera.wake));
    ::gpiod_line_bulk_add(&l.release, l.get(plan_, camera.release));
  }
  if (!plan_.cameras.empty()) {
    l.request(plan_, l.wake, GPIOD_LINE_REQUEST_DIRECTION_OUTPUT, "outputs");
    l.request(plan_, l.release, GPIOD_LINE_REQUEST_DIRECTION_OUTPUT, "one bulk output");
  }
  l.sync.assign(plan_.camera_count(), nullptr);
  for (std::size_t i = 0; i < plan_.camera_count(); ++i) {
    if (!plan_.cameras[i].sync)
      continue;
    l.sync[i] = l.get(plan_, *plan_.cameras[i].sync);
    l.request_one(plan_, l.sync[i], GPIOD_LINE_REQUEST_EVENT_FALLING_EDGE, "an edge-event input");
  }
  if (plan_.status_led) {
    l.status_led = l.get(plan_, *plan_.status_led);
    l.request_one(plan_, l.status_led, GPIOD_LINE_REQUEST_DIRECTION_OUTPUT, "an output");
  }
  if (plan_.buzzer) {
    l.buzzer = l.get(plan_, *plan_.buzzer);
    l.request_one(plan_, l.buzzer, GPIOD_LINE_REQUEST_DIRECTION_OUTPUT, "an output");
  }
}

LibgpiodRigGpio::~LibgpiodRigGpio() = default;  // closing the chip releases every line

BulkWriteTiming LibgpiodRigGpio::set_wake(bool asserted) {
  if (plan_.cameras.empty())
    return BulkWriteTiming{monotonic_ns(), monotonic_ns()};
  return lines_->write(lines_->wake, std::vector<int>(plan_.camera_count(), asserted ? 1 : 0),
                       "wake");
}

BulkWriteTiming LibgpiodRigGpio::set_release(const std::vector<bool>& asserted) {
  if (asserted.size() != plan_.camera_count()) {
    throw Error("set_release got " + std::to_string(asserted.size()) + " values for " +
                std::to_string(plan_.camera_count()) + " release lines on '" + lines_->name + "'");
  }
  if (plan_.cameras.empty())
    return BulkWriteTiming{monotonic_ns(), monotonic_ns()};
  std::vector<int> values(asserted.size());
  std::transform(asserted.begin(), asserted.end(), values.begin(),
                 [](bool v) { return v ? 1 : 0; });
  return lines_->write(lines_->release, values, "release");
}

void LibgpiodRigGpio::set_status_led(bool on) {
  lines_->set_single(lines_->status_led, on, "status LED");
}
void LibgpiodRigGpio::set_buzzer(bool on) {
  lines_->set_single(lines_->buzzer, on, "buzzer");
}

std::int64_t LibgpiodRigGpio::now_ns() {
  return monotonic_ns();
}

void LibgpiodRigGpio::sleep_until_ns(std::int64_t deadline_ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline_ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(deadline_ns % 1'000'000'000);
  while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

std::optional<EdgeEvent> LibgpiodRigGpio::wait_edge(std::int64_t timeout_ns) {
  Lines& l = *lines_;
  const std::int64_t deadline_ns = monotonic_ns() + std::max<std::int64_t>(0, timeout_ns);
  for (;;) {
    while (!l.pending.empty()) {
      const EdgeEvent event = l.pending.front();
      l.pending.pop_front();
      if (event.source == EdgeSource::trigger && !debouncer_.accept(event.timestamp_ns))
        continue;
      return event;
    }
    gpiod_line_bulk watched{};
    ::gpiod_line_bulk_init(&watched);
    ::gpiod_line_bulk_add(&watched, l.trigger);
    for (gpiod_line* line : l.sync) {
      if (line)
        ::gpiod_line_bulk_add(&watched, line);
    }
    const std::int64_t left_ns = std::max<std::int64_t>(0, deadline_ns - monotonic_ns());
    timespec timeout{};
    timeout.tv_sec = static_cast<time_t>(left_ns / 1'000'000'000);
    timeout.tv_nsec = static_cast<long>(left_ns % 1'000'000'000);
    gpiod_line_bulk ready{};
    ::gpiod_line_bulk_init(&ready);
    const int rc = ::gpiod_line_event_wait_bulk(&watched, &timeout, &ready);
    if (rc == 0)
      return std::nullopt;
    if (rc < 0) {
      const int error = errno;
      if (error == EINTR)
        return std::nullopt;  // the caller's loop comes back
      throw Error("cannot wait for GPIO edges on '" + l.name + "': " + errno_text(error));
    }
    for (unsigned i = 0; i < ready.num_lines; ++i) {
      gpiod_line* line = ready.lines[i];
      gpiod_line_event events[16];
      const int count = ::gpiod_line_event_read_multiple(line, events, 16);
      if (count < 0) {
        const int error = errno;
        throw Error("cannot read GPIO edge events of line " +
                    std::to_string(::gpiod_line_offset(line)) + " (" +
                    describe_line(plan_, ::gpiod_line_offset(line)) + ") on '" + l.name +
                    "': " + errno_text(error));
      }
      EdgeEvent base;
      if (line != l.trigger) {
        base.source = EdgeSource::sync;
        base.camera = static_cast<std::size_t>(std::find(l.sync.begin(), l.sync.end(), line) -
                                               l.sync.begin());
      }
      for (int e = 0; e < count; ++e) {
        EdgeEvent event = base;
        event.direction = events[e].event_type == GPIOD_LINE_EVENT_RISING_EDGE
                              ? EdgeDirection::rising
                              : EdgeDirection::falling;
        event.timestamp_ns =
            static_cast<std::int64_t>(events[e].ts.tv_sec) * 1'000'000'000 + events[e].ts.tv_nsec;
        l.pending.push_back(event);
      }
    }
    std::stable_sort(
        l.pending.begin(), l.pending.end(),
        [](const EdgeEvent& a, const EdgeEvent& b) { return a.timestamp_ns < b.timestamp_ns; });
    if (!l.clock_checked && !l.pending.empty()) {
      l.clock_checked = true;
      // CLOCK_REALTIME stamps (kernels before 5.7) are decades ahead of the uptime clock.
      if (l.pending.back().timestamp_ns > monotonic_ns() + 60'000'000'000) {
        spdlog::warn(
            "GPIO chip '{}' stamps edges on CLOCK_REALTIME, not CLOCK_MONOTONIC "
            "(Linux older than 5.7?): sync skew stays valid, lag estimates do not",
            l.name);
      }
    }
  }
}

std::string probe_gpio_chip(const std::string& chip) {
  const ChipHandle handle = open_chip(chip);
  const char* label = ::gpiod_chip_label(handle.get());
  return chip_name(handle.get()) + " [" + (label ? label : "") + "] (" +
         std::to_string(::gpiod_chip_num_lines(handle.get())) + " lines)";
}

}  // namespace rv::firmware

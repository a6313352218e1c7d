#include "rv/firmware/rig_worker.hpp"

#include <chrono>
#include <exception>
#include <utility>

#include "rv/firmware/rig_gpio.hpp"

#include <spdlog/spdlog.h>

namespace rv::firmware {

RigWorker::RigWorker(RigGpio& gpio, bool simulated_time, TriggerHandler on_trigger,
                     std::int64_t poll_ns)
    : gpio_(gpio),
      simulated_time_(simulated_time),
      on_trigger_(std::move(on_trigger)),
      poll_ns_(poll_ns) {}

RigWorker::~RigWorker() {
  stop();
}

void RigWorker::start() {
  if (!thread_.joinable())
    thread_ = std::thread([this] { loop(); });
}

void RigWorker::post(Job job) {
  {
    const std::lock_guard lock(mutex_);
    if (stopping_)
      return;
    jobs_.push_back(std::move(job));
  }
  wake_.notify_one();
}

void RigWorker::stop() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    jobs_.clear();
  }
  wake_.notify_one();
  if (thread_.joinable())
    thread_.join();
}

bool RigWorker::run_one_job() {
  Job job;
  {
    const std::lock_guard lock(mutex_);
    if (stopping_ || jobs_.empty())
      return false;
    job = std::move(jobs_.front());
    jobs_.pop_front();
  }
  job();
  return true;
}

void RigWorker::loop() {
  for (;;) {
    while (run_one_job()) {
    }
    {
      const std::lock_guard lock(mutex_);
      if (stopping_)
        return;
    }
    bool failed = false;
    try {
      const auto edge = gpio_.wait_edge(simulated_time_ ? 0 : poll_ns_);
      if (edge && edge->source == EdgeSource::trigger &&
          edge->direction == EdgeDirection::falling && on_trigger_) {
        on_trigger_(*edge);
        continue;
      }
      if (edge)
        continue;  // a stray sync edge between captures: nothing to do
    } catch (const std::exception& error) {
      // At run time a bad read is logged and the loop carries on (chrony's rule).
      spdlog::error("rigd: trigger watch: {}", error.what());
      failed = true;  // wait before the next try instead of spinning on a dead chip
    }
    if (simulated_time_ || failed) {
      std::unique_lock lock(mutex_);
      wake_.wait_for(lock, std::chrono::nanoseconds(poll_ns_),
                     [this] { return stopping_ || !jobs_.empty(); });
    }
  }
}

}  // namespace rv::firmware

// The rig thread: a queued trigger press reaches the handler once (debounced), jobs run in
// order on the rig thread, stop() joins. Waits are bounded (2 s) and normally take
// microseconds.
#include <doctest/doctest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "rv/firmware/rig_config.hpp"
#include "rv/firmware/rig_worker.hpp"
#include "rv/firmware/simulated_rig_gpio.hpp"

namespace fw = rv::firmware;

TEST_CASE("rig worker: a bouncing press fires once, jobs run in order on the rig thread") {
  const auto config = fw::load_rig_config(RV_RIGS_DIR "/sim.toml");
  fw::SimulatedRigGpio gpio(config);
  // Scripted before the thread starts: the rig thread owns the driver afterwards.
  gpio.press_trigger(gpio.now_ns(), 150'000'000, /*bounces=*/3);

  std::mutex mutex;
  std::condition_variable changed;
  std::vector<std::int64_t> presses;
  std::vector<int> jobs;
  std::thread::id job_thread;
  fw::RigWorker worker(gpio, /*simulated_time=*/true, [&](const fw::EdgeEvent& edge) {
    const std::lock_guard lock(mutex);
    presses.push_back(edge.timestamp_ns);
    changed.notify_all();
  });
  worker.start();
  for (int i = 0; i < 5; ++i)
    worker.post([&, i] {
      const std::lock_guard lock(mutex);
      jobs.push_back(i);
      job_thread = std::this_thread::get_id();
      changed.notify_all();
    });
  {
    std::unique_lock lock(mutex);
    changed.wait_for(lock, std::chrono::seconds(2),
                     [&] { return jobs.size() == 5 && !presses.empty(); });
  }
  // Let the loop drain whatever is left of the press (bounces inside the debounce window).
  worker.post([] {});
  worker.stop();
  CHECK(presses.size() == 1);
  CHECK(jobs == std::vector<int>{0, 1, 2, 3, 4});
  CHECK(job_thread != std::this_thread::get_id());
  worker.post([&] { jobs.push_back(99); });  // after stop: dropped
  CHECK(jobs.size() == 5);
}

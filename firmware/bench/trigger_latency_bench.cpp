// rigd's trigger path, timed in software: from the moment the rig thread has a debounced
// trigger edge in hand (RigGpio::wait_edge returned it) to the moment the one bulk release
// write is called, over many presses, with the simulated GPIO driver and simulated cameras,
// through the same CaptureCoordinator and session store rigd uses.
//
// The simulated clock makes the deliberate wait (the wake lead, [timing] wake_lead_ms) take
// no real time, so the real time measured is the software's own. The coordinator commits the
// capture's journal row during the wake lead (fire_capture's during_wake_lead), so on a rig
// that work overlaps the wait; the latency a rig would add beyond the configured wait is
//   critical = (wake call − edge) + max(0, overlapped work − wake lead) + (release − wait end)
// and that is the number the target (p99 < 1 ms) is checked against. The raw real time from
// the edge to the release call (which here includes the overlapped commit) is reported too.
// Also timed, on a real disk: the journal commits per capture (the pending row, and
// finish_capture), since they bound how short wake_lead_ms may be.
//
//   rigd_trigger_bench --rig rigs/sim.toml --session-root DIR --journal-root DIR
//                      [--presses 10000] [--wake-lead-ms MS] [--out DIR]
// writes DIR/trigger_latency.json and DIR/trigger_latency.csv (one row per press).
#include <CLI/CLI.hpp>

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/core/atomic_file.hpp"
#include "rv/core/build_info.hpp"
#include "rv/core/error.hpp"
#include "rv/core/logging.hpp"
#include "rv/firmware/capture_coordinator.hpp"
#include "rv/firmware/raw_source.hpp"
#include "rv/firmware/rig_config.hpp"
#include "rv/firmware/session.hpp"
#include "rv/firmware/sim_camera.hpp"
#include "rv/firmware/simulated_rig_gpio.hpp"

namespace fw = rv::firmware;
using SteadyClock = std::chrono::steady_clock;

namespace {

// The simulated driver, with the real time of the first release write of each capture.
class TimedGpio final : public fw::RigGpio {
 public:
  explicit TimedGpio(fw::SimulatedRigGpio& inner) : inner_(inner) {}
  const fw::GpioLinePlan& plan() const noexcept override { return inner_.plan(); }
  fw::BulkWriteTiming set_wake(bool asserted) override {
    if (asserted && !release_seen_) {
      wake_call_ = SteadyClock::now();
      waiting_for_sleep_ = true;
    }
    return inner_.set_wake(asserted);
  }
  fw::BulkWriteTiming set_release(const std::vector<bool>& asserted) override {
    if (!release_seen_) {
      first_release_ = SteadyClock::now();
      release_seen_ = true;
    }
    return inner_.set_release(asserted);
  }
  void set_status_led(bool on) override { inner_.set_status_led(on); }
  void set_buzzer(bool on) override { inner_.set_buzzer(on); }
  std::optional<fw::EdgeEvent> wait_edge(std::int64_t timeout_ns) override {
    return inner_.wait_edge(timeout_ns);
  }
  std::int64_t now_ns() override { return inner_.now_ns(); }
  void sleep_until_ns(std::int64_t deadline_ns) override {
    if (waiting_for_sleep_) {
      wait_start_ = SteadyClock::now();
      waiting_for_sleep_ = false;
    }
    inner_.sleep_until_ns(deadline_ns);
  }

  void arm() {
    release_seen_ = false;
    waiting_for_sleep_ = false;
  }
  SteadyClock::time_point wake_call() const { return wake_call_; }
  SteadyClock::time_point wait_start() const { return wait_start_; }
  bool released() const { return release_seen_; }
  SteadyClock::time_point first_release() const { return first_release_; }

 private:
  fw::SimulatedRigGpio& inner_;
  bool release_seen_ = false;
  bool waiting_for_sleep_ = false;
  SteadyClock::time_point first_release_{};
  SteadyClock::time_point wake_call_{};
  SteadyClock::time_point wait_start_{};
};

double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const double rank = p / 100.0 * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const auto hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (values[hi] - values[lo]) * (rank - static_cast<double>(lo));
}

nlohmann::json summary(const std::vector<double>& values_us) {
  double sum = 0.0;
  for (const double v : values_us)
    sum += v;
  return {{"count", values_us.size()},
          {"mean_us", sum / static_cast<double>(values_us.size())},
          {"p50_us", percentile(values_us, 50)},
          {"p90_us", percentile(values_us, 90)},
          {"p99_us", percentile(values_us, 99)},
          {"p999_us", percentile(values_us, 99.9)},
          {"max_us", *std::max_element(values_us.begin(), values_us.end())}};
}

double microseconds(SteadyClock::duration d) {
  return std::chrono::duration<double, std::micro>(d).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::string rig_path = "rigs/sim.toml";
  std::string session_root;
  std::string journal_root;
  std::string out_dir = ".";
  int presses = 10000;
  double wake_lead_ms = -1.0;
  CLI::App app{"rigd_trigger_bench: trigger edge to bulk release latency, and journal commits"};
  app.add_option("--rig", rig_path, "Rig file")->capture_default_str();
  app.add_option("--session-root", session_root,
                 "Where the presses' session goes (tmpfs keeps 10,000 captures quick)")
      ->required();
  app.add_option("--journal-root", journal_root,
                 "Where the journal commits are timed (a real disk)")
      ->required();
  app.add_option("--wake-lead-ms", wake_lead_ms, "Override [timing] wake_lead_ms (0: no overlap)");
  app.add_option("--presses", presses, "Number of trigger presses")
      ->capture_default_str()
      ->check(CLI::Range(10, 1000000));
  app.add_option("--out", out_dir, "Directory for trigger_latency.json and .csv")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    rv::init_logging("error");
    fw::RigConfig config = fw::load_rig_config(rig_path);
    if (wake_lead_ms >= 0.0)
      config.timing.wake_lead_ms = wake_lead_ms;
    const double lead_us = config.timing.wake_lead_ms * 1000.0;
    fw::SimulatedGpioOptions sim;
    fw::SimulatedRigGpio simulated(config, sim);
    TimedGpio gpio(simulated);
    auto raws = std::make_shared<fw::SyntheticRawSource>();
    std::vector<std::unique_ptr<fw::CameraDevice>> cameras;
    std::vector<fw::SimCamera*> sim_cameras;
    for (const auto& camera : config.cameras) {
      auto device = std::make_unique<fw::SimCamera>(camera, raws, fw::SimCameraOptions{});
      sim_cameras.push_back(device.get());
      cameras.push_back(std::move(device));
    }
    std::filesystem::create_directories(session_root);
    const std::string name = "bench-" + std::to_string(::getpid());
    fw::Session session = fw::Session::create(session_root, config.source_file, name);

    fw::CoordinatorOptions options;
    options.simulated_time = true;
    options.on_released = [&](std::size_t camera, std::int64_t release_ns) {
      sim_cameras.at(camera)->release(release_ns);
    };
    fw::CaptureCoordinator coordinator(config, gpio, cameras, session, options);

    std::vector<double> edge_to_release_us;
    std::vector<double> critical_us;
    std::vector<double> overlapped_us;
    std::vector<double> capture_us;
    edge_to_release_us.reserve(static_cast<std::size_t>(presses));
    for (int press = 0; press < presses; ++press) {
      simulated.press_trigger(simulated.now_ns() + 1'000'000);
      std::optional<fw::EdgeEvent> edge;
      while (!edge || edge->source != fw::EdgeSource::trigger ||
             edge->direction != fw::EdgeDirection::falling)
        edge = simulated.wait_edge(1'000'000'000);
      gpio.arm();
      const auto t_edge = SteadyClock::now();
      const fw::CaptureSummary result = coordinator.fire(edge->timestamp_ns);
      const auto t_done = SteadyClock::now();
      if (!gpio.released() || result.state != fw::CaptureState::complete)
        throw rv::Error("press " + std::to_string(press) + ": the capture did not complete");
      edge_to_release_us.push_back(microseconds(gpio.first_release() - t_edge));
      const double overlapped = microseconds(gpio.wait_start() - gpio.wake_call());
      overlapped_us.push_back(overlapped);
      critical_us.push_back(microseconds(gpio.wake_call() - t_edge) +
                            std::max(0.0, overlapped - lead_us) +
                            microseconds(gpio.first_release() - gpio.wait_start()));
      capture_us.push_back(microseconds(t_done - t_edge));
      // Let the button go and the debouncer settle before the next press.
      simulated.sleep_until_ns(simulated.now_ns() + 400'000'000);
      while (simulated.wait_edge(0)) {
      }
    }

    // The journal alone: a pending row committed, then finished, no files (per capture).
    std::vector<double> begin_commit_us;
    std::vector<double> finish_commit_us;
    std::filesystem::create_directories(journal_root);
    fw::Session journal = fw::Session::create(journal_root, config.source_file, name + "-journal");
    for (int i = 0; i < std::min(presses, 2000); ++i) {
      const auto t0 = SteadyClock::now();
      const fw::CaptureId id = journal.begin_capture(fw::CaptureRequest{});
      const auto t1 = SteadyClock::now();
      for (const auto& camera : config.cameras)
        journal.set_download_state(id, camera.id, fw::DownloadState::on_card);
      const auto t2 = SteadyClock::now();
      journal.finish_capture(id, fw::CaptureOutcome{});
      const auto t3 = SteadyClock::now();
      begin_commit_us.push_back(microseconds(t1 - t0));
      finish_commit_us.push_back(microseconds(t3 - t2));
    }

    nlohmann::json report{{"benchmark", "rigd_trigger_latency"},
                          {"software", std::string("rigd ") + rv::build_info::version + " (" +
                                           rv::build_info::git_describe + ")"},
                          {"rig", config.id},
                          {"session_root", session_root},
                          {"journal_root", journal_root},
                          {"presses", presses},
                          {"wake_lead_ms", config.timing.wake_lead_ms},
                          {"edge_to_release_critical", summary(critical_us)},
                          {"edge_to_release_raw", summary(edge_to_release_us)},
                          {"overlapped_with_wake_lead", summary(overlapped_us)},
                          {"capture_total", summary(capture_us)},
                          {"journal_pending_row_commit", summary(begin_commit_us)},
                          {"journal_finish_commit", summary(finish_commit_us)},
                          {"target_p99_us", 1000.0},
                          {"meets_target", percentile(critical_us, 99) < 1000.0}};
    std::filesystem::create_directories(out_dir);
    rv::write_file_atomically(std::filesystem::path(out_dir) / "trigger_latency.json",
                              report.dump(2) + "\n");
    std::ostringstream csv;
    csv << "press,critical_us,edge_to_release_raw_us,overlapped_us,capture_total_us\n";
    for (std::size_t i = 0; i < edge_to_release_us.size(); ++i)
      csv << i << ',' << critical_us[i] << ',' << edge_to_release_us[i] << ',' << overlapped_us[i]
          << ',' << capture_us[i] << '\n';
    rv::write_file_atomically(std::filesystem::path(out_dir) / "trigger_latency.csv", csv.str());
    std::cout << report.dump(2) << "\n";
    return report["meets_target"].get<bool>() ? 0 : 3;
  } catch (const std::exception& error) {
    std::cerr << "rigd_trigger_bench: " << error.what() << "\n";
    return 1;
  }
}

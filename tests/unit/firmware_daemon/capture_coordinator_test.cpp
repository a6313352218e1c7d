// The capture coordinator without the socket: the simulated GPIO and cameras of rigs/sim.toml
// and a real session store in a temp directory. The simulated clock moves only through the
// coordinator (fire sequence waits, then the collect deadline).
#include <doctest/doctest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/firmware/capture_coordinator.hpp"
#include "rv/firmware/card_camera.hpp"
#include "rv/firmware/raw_source.hpp"
#include "rv/firmware/rig_config.hpp"
#include "rv/firmware/session.hpp"
#include "rv/firmware/sim_camera.hpp"
#include "rv/firmware/simulated_rig_gpio.hpp"
#include "scratch_dir.hpp"

namespace fw = rv::firmware;

namespace {

struct SimRig {
  explicit SimRig(const rv::test::TempDir& dir, fw::CoordinatorOptions options = {})
      : config(fw::load_rig_config(RV_RIGS_DIR "/sim.toml")),
        gpio(config),
        session(fw::Session::create(dir.path(), config.source_file, "coordinator")) {
    auto raws = std::make_shared<fw::SyntheticRawSource>(1024);
    for (const auto& camera : config.cameras) {
      auto device = std::make_unique<fw::SimCamera>(camera, raws);
      sims.push_back(device.get());
      cameras.push_back(std::move(device));
    }
    options.simulated_time = true;
    options.on_released = [this](std::size_t camera, std::int64_t release_ns) {
      sims.at(camera)->release(release_ns);
    };
    coordinator = std::make_unique<fw::CaptureCoordinator>(config, gpio, cameras, session, options);
  }

  fw::RigConfig config;
  fw::SimulatedRigGpio gpio;
  fw::Session session;
  std::vector<std::unique_ptr<fw::CameraDevice>> cameras;
  std::vector<fw::SimCamera*> sims;
  std::unique_ptr<fw::CaptureCoordinator> coordinator;
};

bool has_flag(const fw::CaptureSummary& summary, const std::string& flag) {
  return std::find(summary.flags.begin(), summary.flags.end(), flag) != summary.flags.end();
}

}  // namespace

TEST_CASE("coordinator: a capture is complete with a file per camera and a measured skew") {
  rv::test::TempDir dir("coord-ok");
  SimRig rig(dir);
  for (int i = 0; i < 3; ++i) {
    const auto summary = rig.coordinator->fire(rig.gpio.now_ns());
    CHECK(summary.state == fw::CaptureState::complete);
    CHECK(summary.verdict == fw::StoredSkewVerdict::in_window);
    REQUIRE(summary.skew_ms.has_value());
    CHECK(*summary.skew_ms <= rig.config.timing.window_ms);
    CHECK(summary.flags.empty());
    CHECK(summary.stored_files.size() == 3);
    CHECK(rig.session.check_capture(summary.id).empty());
  }
  CHECK(rig.coordinator->captures_fired() == 3);
  // The release lines were written in bulk: one write asserting all three (no stagger
  // beyond the merge tolerance) or a few steps, never one write per line.
  CHECK(rig.gpio.writes().size() >= 4);
}

TEST_CASE("coordinator: a camera that vanishes flags the capture, the others are kept") {
  rv::test::TempDir dir("coord-vanish");
  SimRig rig(dir);
  rig.sims[1]->set_fault(fw::SimCameraFault::vanishes_mid_capture);
  const auto summary = rig.coordinator->fire(rig.gpio.now_ns());
  CHECK(summary.state == fw::CaptureState::incomplete);
  CHECK(has_flag(summary, "camera-failed:" + rig.config.cameras[1].id));
  CHECK(summary.stored_files.size() == 2);
  const auto record = rig.session.capture(summary.id);
  CHECK(record.state == fw::CaptureState::incomplete);
  // The store keeps what went wrong: the flags and the skew of the capture, and the vanished
  // camera's row as failed (not pending), named in the reason.
  CHECK(std::find(record.flags.begin(), record.flags.end(),
                  "camera-failed:" + rig.config.cameras[1].id) != record.flags.end());
  CHECK(record.skew_ms.has_value());
  REQUIRE(record.incomplete_reason.has_value());
  CHECK(record.incomplete_reason->find(rig.config.cameras[1].id + " (failed)") !=
        std::string::npos);
  for (const auto& c : record.cameras)
    if (c.camera_id == rig.config.cameras[1].id)
      CHECK(c.download_state == fw::DownloadState::failed);
}

TEST_CASE("coordinator: a camera that never fires is reported missing") {
  rv::test::TempDir dir("coord-missing");
  SimRig rig(dir);
  rig.sims[2]->set_fault(fw::SimCameraFault::never_fires);
  const auto summary = rig.coordinator->fire(rig.gpio.now_ns());
  CHECK(has_flag(summary, "camera-missing:" + rig.config.cameras[2].id));
  CHECK(summary.stored_files.size() == 2);
  CHECK(summary.state != fw::CaptureState::pending);
}

namespace {

// rigs/sim.toml with its range camera a card camera (the Nikon D1x of a field rig), on a
// simulated GPIO whose range camera answers its release or stays silent.
struct CardRig {
  CardRig(const rv::test::TempDir& dir, bool card_answers)
      : config(card_config()),
        gpio(config, gpio_options(config, card_answers)),
        session(fw::Session::create(dir.path(), config.source_file, "coordinator")) {
    auto raws = std::make_shared<fw::SyntheticRawSource>(1024);
    for (const auto& camera : config.cameras) {
      if (camera.driver == fw::CameraDriver::card) {
        sims.push_back(nullptr);
        cameras.push_back(std::make_unique<fw::CardCamera>(camera));
        continue;
      }
      auto device = std::make_unique<fw::SimCamera>(camera, raws);
      sims.push_back(device.get());
      cameras.push_back(std::move(device));
    }
    fw::CoordinatorOptions options;
    options.simulated_time = true;
    options.on_released = [this](std::size_t camera, std::int64_t release_ns) {
      if (sims.at(camera))
        sims[camera]->release(release_ns);
    };
    coordinator = std::make_unique<fw::CaptureCoordinator>(config, gpio, cameras, session, options);
  }
  static fw::RigConfig card_config() {
    fw::RigConfig c = fw::load_rig_config(RV_RIGS_DIR "/sim.toml");
    for (auto& camera : c.cameras) {
      if (camera.role != fw::CameraRole::range)
        continue;
      camera.driver = fw::CameraDriver::card;
      camera.serial = "5009213";
    }
    return c;
  }
  static fw::SimulatedGpioOptions gpio_options(const fw::RigConfig& c, bool card_answers) {
    fw::SimulatedGpioOptions o;
    o.cameras = fw::simulated_camera_timings(c, 2.0);
    for (std::size_t i = 0; i < c.cameras.size(); ++i)
      if (c.cameras[i].driver == fw::CameraDriver::card)
        o.cameras[i].fires = card_answers;
    return o;
  }
  std::size_t card_index() const {
    for (std::size_t i = 0; i < config.cameras.size(); ++i)
      if (config.cameras[i].driver == fw::CameraDriver::card)
        return i;
    return config.cameras.size();
  }

  fw::RigConfig config;
  fw::SimulatedRigGpio gpio;
  fw::Session session;
  std::vector<std::unique_ptr<fw::CameraDevice>> cameras;
  std::vector<fw::SimCamera*> sims;
  std::unique_ptr<fw::CaptureCoordinator> coordinator;
};

fw::DownloadState state_of(const fw::CaptureRecord& record, const std::string& camera_id) {
  for (const auto& c : record.cameras)
    if (c.camera_id == camera_id)
      return c.download_state;
  FAIL("no row for camera " << camera_id);
  return fw::DownloadState::pending;
}

}  // namespace

TEST_CASE("coordinator: a card camera that answered is recorded on_card, the capture complete") {
  rv::test::TempDir dir("coord-card");
  CardRig rig(dir, true);
  const std::size_t card = rig.card_index();
  REQUIRE(card < rig.config.cameras.size());
  const std::string& card_id = rig.config.cameras[card].id;
  const auto summary = rig.coordinator->fire(rig.gpio.now_ns());
  CHECK(summary.state == fw::CaptureState::complete);
  CHECK(summary.flags.empty());
  CHECK(summary.stored_files.size() == 2);  // nothing downloaded from the card camera
  const auto record = rig.session.capture(summary.id);
  CHECK(state_of(record, card_id) == fw::DownloadState::on_card);
  CHECK(rig.coordinator->camera_health()[card].answered);
  CHECK(rig.session.check_capture(summary.id).empty());
}

TEST_CASE("coordinator: a silent card camera is recorded absent and flagged missing") {
  // Its sync line stayed quiet: no sign it fired, so rigd does not claim the card holds an
  // image (ingest still looks for absent images on the cards).
  rv::test::TempDir dir("coord-card-silent");
  CardRig rig(dir, false);
  const std::size_t card = rig.card_index();
  const std::string& card_id = rig.config.cameras[card].id;
  const auto summary = rig.coordinator->fire(rig.gpio.now_ns());
  CHECK(has_flag(summary, "camera-missing:" + card_id));
  CHECK(has_flag(summary, "sync-missing:" + card_id));
  CHECK(summary.stored_files.size() == 2);
  const auto record = rig.session.capture(summary.id);
  CHECK(state_of(record, card_id) == fw::DownloadState::absent);
  CHECK_FALSE(rig.coordinator->camera_health()[card].answered);
  CHECK(rig.coordinator->camera_health()[card].problem.find("no sync edge") != std::string::npos);
}

TEST_CASE("coordinator: no space, no capture begun, and the refusal says why") {
  rv::test::TempDir dir("coord-space");
  fw::CoordinatorOptions options;
  options.expected_file_bytes = 1ULL << 60;
  SimRig rig(dir, options);
  CHECK_THROWS_WITH_AS(rig.coordinator->fire(rig.gpio.now_ns()),
                       doctest::Contains("capture refused"), rv::Error);
  CHECK(rig.session.captures().empty());
}

namespace {

// The simulated GPIO, checking at each write what the journal holds at that moment.
class JournalCheckingGpio final : public fw::RigGpio {
 public:
  JournalCheckingGpio(fw::SimulatedRigGpio& inner, fw::Session& session)
      : inner_(inner), session_(session) {}
  const fw::GpioLinePlan& plan() const noexcept override { return inner_.plan(); }
  fw::BulkWriteTiming set_wake(bool asserted) override {
    if (asserted)
      rows_at_wake.push_back(session_.captures().size());
    return inner_.set_wake(asserted);
  }
  fw::BulkWriteTiming set_release(const std::vector<bool>& asserted) override {
    if (std::find(asserted.begin(), asserted.end(), true) != asserted.end()) {
      const auto rows = session_.captures();
      pending_at_release.push_back(!rows.empty() && rows.back().state == fw::CaptureState::pending);
    }
    return inner_.set_release(asserted);
  }
  void set_status_led(bool on) override { inner_.set_status_led(on); }
  void set_buzzer(bool on) override { inner_.set_buzzer(on); }
  std::optional<fw::EdgeEvent> wait_edge(std::int64_t timeout_ns) override {
    return inner_.wait_edge(timeout_ns);
  }
  std::int64_t now_ns() override { return inner_.now_ns(); }
  void sleep_until_ns(std::int64_t deadline_ns) override { inner_.sleep_until_ns(deadline_ns); }

  std::vector<std::size_t> rows_at_wake;
  std::vector<bool> pending_at_release;

 private:
  fw::SimulatedRigGpio& inner_;
  fw::Session& session_;
};

}  // namespace

TEST_CASE("coordinator: the journal row is committed after the wake and before any release") {
  rv::test::TempDir dir("coord-journal-order");
  const fw::RigConfig config = fw::load_rig_config(RV_RIGS_DIR "/sim.toml");
  fw::SimulatedRigGpio simulated(config);
  fw::Session session = fw::Session::create(dir.path(), config.source_file, "order");
  JournalCheckingGpio gpio(simulated, session);
  auto raws = std::make_shared<fw::SyntheticRawSource>(1024);
  std::vector<std::unique_ptr<fw::CameraDevice>> cameras;
  std::vector<fw::SimCamera*> sims;
  for (const auto& camera : config.cameras) {
    auto device = std::make_unique<fw::SimCamera>(camera, raws);
    sims.push_back(device.get());
    cameras.push_back(std::move(device));
  }
  fw::CoordinatorOptions options;
  options.simulated_time = true;
  options.on_released = [&](std::size_t camera, std::int64_t release_ns) {
    sims.at(camera)->release(release_ns);
  };
  fw::CaptureCoordinator coordinator(config, gpio, cameras, session, options);
  for (int i = 0; i < 3; ++i)
    CHECK(coordinator.fire(gpio.now_ns()).state == fw::CaptureState::complete);
  // At each wake the previous captures only (the new row is begun during the wake lead)...
  CHECK(gpio.rows_at_wake == std::vector<std::size_t>{0, 1, 2});
  // ...and at every release write asserting a line, the new row is there, pending.
  REQUIRE_FALSE(gpio.pending_at_release.empty());
  for (const bool pending : gpio.pending_at_release)
    CHECK(pending);
}

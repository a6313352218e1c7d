#pragma once
// One capture, end to end, in the order the session store demands: check free space, begin
// the capture (a pending row), fire through RigGpio (wake lead, staggered release, sync
// edges), record each camera's release and sync stamps, collect each camera's files and
// keep them durably, finish the capture. Only the returned summary, made after
// finish_capture, may be acknowledged to the technician. A camera that fails (no file, an
// error while downloading or storing) does not stop the others; it flags the capture.
//
// Threading: everything here runs on the rig thread that owns the RigGpio, the cameras and
// the Session (see RigWorker).
#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rv/firmware/camera_device.hpp"
#include "rv/firmware/capture_record.hpp"
#include "rv/firmware/rig_config.hpp"
#include "rv/firmware/rig_firing.hpp"
#include "rv/firmware/rig_gpio.hpp"
#include "rv/firmware/session.hpp"

namespace rv::firmware {

struct CoordinatorOptions {
  // Space asked of can_store() per camera before a capture (a D100 NEF is about 10 MB).
  std::uint64_t expected_file_bytes = 32ULL << 20;
  // After the fire sequence, how long each camera may take to deliver its files.
  std::int64_t collect_timeout_ns = 5'000'000'000;
  // Simulated time (the sim rig): the clock moves only when driven, so after the cameras
  // were asked for their files the coordinator advances the GPIO clock to the collect
  // deadline (gpio.sleep_until_ns) — the simulated cameras never wait by themselves.
  bool simulated_time = false;
  // Called with (camera index, release time) after the fire sequence, for cameras that
  // must be told of their release in software (SimCamera::release); null on a real rig.
  std::function<void(std::size_t, std::int64_t)> on_released{};
  // Called after the fire sequence (off the release path), before the files are collected:
  // rigd records the sensors at the capture there; the returned flags are the capture's.
  std::function<std::vector<std::string>(CaptureId)> after_firing{};
};

// What the technician is told about a capture (rigctl fire) once it is durable.
struct CaptureSummary {
  CaptureId id = 0;
  CaptureState state = CaptureState::pending;
  StoredSkewVerdict verdict = StoredSkewVerdict::not_measured;
  std::optional<double> skew_ms{};
  std::vector<std::string> flags{};
  std::vector<std::string> stored_files{};  // file names under captures/<id>/
};
nlohmann::json to_json(const CaptureSummary& summary);
nlohmann::json to_json(const CaptureRecord& record);

// Whether a camera delivered its file at the last capture (readiness for the next one).
struct CameraHealth {
  bool answered = true;   // true until a capture shows otherwise
  std::string problem{};  // one sentence when not answered
};

class CaptureCoordinator {
 public:
  // The cameras are in the rig file's order (index i is RigConfig::cameras[i]). All
  // references must outlive the coordinator.
  CaptureCoordinator(const RigConfig& config, RigGpio& gpio,
                     std::vector<std::unique_ptr<CameraDevice>>& cameras, Session& session,
                     CoordinatorOptions options = {});

  // Runs one capture. `requested_ns` is the trigger edge (or the fire command's arrival) on
  // the GPIO clock. Throws rv::Error when the capture cannot be begun (no space: the
  // message says how much is free); once begun, every failure ends in a flagged or
  // incomplete capture, never a pending one left behind.
  CaptureSummary fire(std::int64_t requested_ns);
  // The same with the request's UTC stamp (monotonic_ns on the GPIO clock).
  CaptureSummary fire(const StoreTime& requested);

  std::size_t captures_fired() const noexcept { return fired_; }
  // Captures whose record the store refused to finish (a full disk) are settled here once it
  // takes writes again — complete if every file reached the disk, else incomplete, as
  // recovery would (issue 22: they had stayed pending until the next start, which called a
  // clean stop a crash). Called before each capture, by rigd every second and as it stops.
  // Returns how many are still unsettled.
  std::size_t settle_refused_captures();
  std::size_t unsettled_captures() const noexcept { return unsettled_.size(); }
  const LagEstimator& lag_estimator() const noexcept { return firing_.lag_estimator(); }
  std::optional<CaptureSummary> last_capture() const { return last_; }
  const std::vector<CameraHealth>& camera_health() const noexcept { return health_; }

 private:
  CaptureSummary run_capture(CaptureId id, const FiringResult& firing);
  // A card camera's row: on_card once it fired, absent (and flagged) if its sync line
  // stayed silent.
  void record_card_camera(CaptureId id, std::size_t camera, const FiringResult& firing,
                          CaptureSummary& summary);

  const RigConfig& config_;
  RigGpio& gpio_;
  std::vector<std::unique_ptr<CameraDevice>>& cameras_;
  Session& session_;
  CoordinatorOptions options_;
  RigFiring firing_;
  std::size_t fired_ = 0;
  struct Unsettled {
    CaptureId id;
    std::string error;
  };
  std::vector<Unsettled> unsettled_;
  std::optional<CaptureSummary> last_;
  std::vector<CameraHealth> health_;
};

}  // namespace rv::firmware

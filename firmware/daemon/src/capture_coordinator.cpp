#include "rv/firmware/capture_coordinator.hpp"

#include <algorithm>
#include <exception>
#include <string>
#include <string_view>
#include <utility>

#include "rv/core/error.hpp"

namespace rv::firmware {

namespace {

StoredSkewVerdict store_verdict(FiringVerdict verdict) noexcept {
  switch (verdict) {
    case FiringVerdict::in_window:
      return StoredSkewVerdict::in_window;
    case FiringVerdict::out_of_window:
      return StoredSkewVerdict::out_of_window;
    case FiringVerdict::not_measured:
      break;
  }
  return StoredSkewVerdict::not_measured;
}

// The store's names for its verdicts, as the control protocol reports them.
std::string verdict_name(StoredSkewVerdict verdict) {
  switch (verdict) {
    case StoredSkewVerdict::in_window:
      return "in_window";
    case StoredSkewVerdict::out_of_window:
      return "out_of_window";
    case StoredSkewVerdict::not_measured:
      break;
  }
  return "not_measured";
}

std::string_view as_bytes(const std::vector<std::uint8_t>& bytes) noexcept {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

// "DSC_0001.NEF" from a camera-side name; anything with a path separator is reduced to its
// last component so a misbehaving camera cannot write outside captures/<id>/.
std::string safe_file_name(const std::string& name, std::size_t capture_index) {
  const auto slash = name.find_last_of('/');
  std::string base = slash == std::string::npos ? name : name.substr(slash + 1);
  if (base.empty() || base == "." || base == "..")
    base = "image-" + std::to_string(capture_index);
  return base;
}

}  // namespace

nlohmann::json to_json(const CaptureSummary& summary) {
  nlohmann::json json{{"capture", summary.id},
                      {"state", std::string(to_string(summary.state))},
                      {"verdict", verdict_name(summary.verdict)},
                      {"flags", summary.flags},
                      {"files", summary.stored_files}};
  json["skew_ms"] = summary.skew_ms ? nlohmann::json(*summary.skew_ms) : nlohmann::json();
  return json;
}

nlohmann::json to_json(const CaptureRecord& record) {
  nlohmann::json cameras = nlohmann::json::array();
  for (const auto& camera : record.cameras) {
    cameras.push_back(
        {{"camera", camera.camera_id},
         {"download", std::string(to_string(camera.download_state))},
         {"file", camera.file_name ? nlohmann::json(*camera.file_name) : nlohmann::json()},
         {"sha256", camera.sha256 ? nlohmann::json(*camera.sha256) : nlohmann::json()}});
  }
  nlohmann::json json{{"capture", record.id},
                      {"state", std::string(to_string(record.state))},
                      {"flags", record.flags},
                      {"cameras", std::move(cameras)}};
  json["skew_ms"] = record.skew_ms ? nlohmann::json(*record.skew_ms) : nlohmann::json();
  json["verdict"] =
      record.verdict ? nlohmann::json(verdict_name(*record.verdict)) : nlohmann::json();
  json["requested_monotonic_ns"] = record.requested.monotonic_ns;
  json["incomplete_reason"] =
      record.incomplete_reason ? nlohmann::json(*record.incomplete_reason) : nlohmann::json();
  return json;
}

CaptureCoordinator::CaptureCoordinator(const RigConfig& config, RigGpio& gpio,
                                       std::vector<std::unique_ptr<CameraDevice>>& cameras,
                                       Session& session, CoordinatorOptions options)
    : config_(config),
      gpio_(gpio),
      cameras_(cameras),
      session_(session),
      options_(std::move(options)),
      firing_(config, gpio),
      health_(config.cameras.size()) {
  if (cameras_.size() != config_.cameras.size())
    throw Error("rigd: " + std::to_string(cameras_.size()) + " camera devices for the " +
                std::to_string(config_.cameras.size()) + " cameras of rig '" + config_.id + "'");
}

CaptureSummary CaptureCoordinator::fire(std::int64_t requested_ns) {
  StoreTime requested;
  requested.monotonic_ns = requested_ns;
  return fire(requested);
}

std::size_t CaptureCoordinator::settle_refused_captures() {
  while (!unsettled_.empty()) {
    const Unsettled& u = unsettled_.front();
    try {
      const CaptureState state = session_.settle_pending_capture(
          u.id, "its record was refused by the store at the time (" + u.error + ")");
      session_.log_event("capture_settled",
                         {{"state", std::string(to_string(state))}, {"after", u.error}}, u.id);
    } catch (const std::exception&) {
      break;  // still refused: try again later
    }
    unsettled_.erase(unsettled_.begin());
  }
  return unsettled_.size();
}

CaptureSummary CaptureCoordinator::fire(const StoreTime& requested) {
  settle_refused_captures();
  const std::uint64_t needed = options_.expected_file_bytes * cameras_.size();
  const SpaceCheck space = session_.check_space(needed);
  if (!space.fits) {
    try {
      session_.log_event("capture_refused", {{"reason", space.message}});
    } catch (const std::exception&) {
      // The store is full too: the answer says why, and nothing was begun to lose.
    }
    throw Error("capture refused: " + space.message);
  }
  CaptureRequest request;
  request.requested = requested;
  // The pending row is committed while the cameras wake (fire_capture's wake lead): it is
  // durable before any release line moves, and its fsync stays off the release latency.
  std::optional<CaptureId> id;
  try {
    const FiringResult firing = firing_.fire([&] { id = session_.begin_capture(request); });
    CaptureSummary summary = run_capture(*id, firing);
    ++fired_;
    last_ = summary;
    return summary;
  } catch (const std::exception& error) {
    // Never leave a pending capture behind a failure we can see. (No id: the row was never
    // begun and nothing was released.) A store that refuses even that (a full disk) gets the
    // capture settled later (settle_refused_captures), and the answer names it.
    bool marked = false;
    if (const auto* begin = dynamic_cast<const CaptureBeginFailure*>(&error)) {
      id = begin->id();
      marked = !begin->left_pending();
    }
    if (!id)
      throw Error(std::string("capture refused: the session store did not record it: ") +
                  error.what());
    if (!marked) {
      try {
        session_.mark_incomplete(*id, error.what());
      } catch (const std::exception&) {
        unsettled_.push_back({*id, error.what()});
        throw Error("capture " + std::to_string(*id) +
                    ": the session store refused to record its outcome (" + error.what() +
                    "); it is settled (complete if every file was kept, else incomplete) when the "
                    "store takes writes again: see rigctl captures");
      }
    }
    throw Error("capture " + std::to_string(*id) + " incomplete: " + error.what());
  }
}

void CaptureCoordinator::record_card_camera(CaptureId id, std::size_t camera,
                                            const FiringResult& firing, CaptureSummary& summary) {
  const std::string& camera_id = config_.cameras[camera].id;
  // Its sync edge is the only sign a card camera gives that it fired. Without a sync line
  // rigd cannot tell, and the image is expected on the card; with one that stayed silent,
  // it is recorded absent (ingest looks for absent images on the cards too).
  const bool silent = std::find(firing.missing_sync.begin(), firing.missing_sync.end(), camera) !=
                      firing.missing_sync.end();
  if (silent) {
    health_[camera] = {false, "camera '" + camera_id + "' (card) gave no sync edge at capture " +
                                  std::to_string(id)};
    session_.set_download_state(id, camera_id, DownloadState::absent);
    summary.flags.push_back("camera-missing:" + camera_id);
    session_.log_event("camera_no_file", {{"camera", camera_id}, {"card", true}}, id);
    return;
  }
  health_[camera] = {};
  session_.set_download_state(id, camera_id, DownloadState::on_card);
  session_.log_event("camera_on_card", {{"camera", camera_id}}, id);
}

CaptureSummary CaptureCoordinator::run_capture(CaptureId id, const FiringResult& firing) {
  CaptureSummary summary;
  summary.id = id;
  summary.skew_ms = firing.skew_ms;
  summary.verdict = store_verdict(firing.verdict);
  if (firing.verdict == FiringVerdict::out_of_window)
    summary.flags.push_back("skew-exceeded");

  for (std::size_t i = 0; i < cameras_.size(); ++i) {
    CameraFire fire;
    fire.camera_id = config_.cameras[i].id;
    if (i < firing.release_ns.size())
      fire.release_ns = firing.release_ns[i];
    if (i < firing.sync_ns.size())
      fire.sync_ns = firing.sync_ns[i];
    session_.record_camera(id, fire);
    if (options_.on_released && fire.release_ns)
      options_.on_released(i, *fire.release_ns);
  }
  for (const std::size_t camera : firing.missing_sync)
    summary.flags.push_back("sync-missing:" + config_.cameras.at(camera).id);
  if (options_.after_firing)
    for (auto& flag : options_.after_firing(id))
      summary.flags.push_back(std::move(flag));

  const std::int64_t deadline_ns = gpio_.now_ns() + options_.collect_timeout_ns;
  if (options_.simulated_time)
    gpio_.sleep_until_ns(deadline_ns);
  for (std::size_t i = 0; i < cameras_.size(); ++i) {
    CameraDevice& camera = *cameras_[i];
    const std::string& camera_id = config_.cameras[i].id;
    if (camera.leaves_images_on_card()) {
      record_card_camera(id, i, firing, summary);
      continue;
    }
    try {
      std::vector<DownloadedFile> files = camera.collect_new_files(deadline_ns);
      if (files.empty()) {
        health_[i] = {
            false, "camera '" + camera_id + "' delivered no file at capture " + std::to_string(id)};
        session_.set_download_state(id, camera_id, DownloadState::absent);
        summary.flags.push_back("camera-missing:" + camera_id);
        session_.log_event("camera_no_file", {{"camera", camera_id}}, id);
        continue;
      }
      // The store keeps one file per camera and capture: the first; extras are logged.
      const DownloadedFile& file = files.front();
      const StoredFile stored =
          session_.add_file(id, camera_id, safe_file_name(file.name, fired_), as_bytes(file.bytes));
      summary.stored_files.push_back(stored.file_name);
      health_[i] = {};
      for (std::size_t extra = 1; extra < files.size(); ++extra)
        session_.log_event("camera_extra_file",
                           {{"camera", camera_id}, {"name", files[extra].name}}, id);
    } catch (const Error& error) {
      // add_file marks its row failed itself; a camera that vanished before any file was
      // written leaves its row pending, so it is marked failed here (the capture becomes
      // incomplete, naming it).
      try {
        session_.set_download_state(id, camera_id, DownloadState::failed);
      } catch (const Error&) {
        // Already stored or no longer pending: nothing to correct.
      }
      health_[i] = {false, error.what()};
      summary.flags.push_back("camera-failed:" + camera_id);
      session_.log_event("camera_failed", {{"camera", camera_id}, {"error", error.what()}}, id);
    }
  }

  CaptureOutcome outcome;
  outcome.skew_ms = summary.skew_ms;
  outcome.verdict = summary.verdict;
  outcome.flags = summary.flags;
  summary.state = session_.finish_capture(id, outcome);
  return summary;
}

}  // namespace rv::firmware

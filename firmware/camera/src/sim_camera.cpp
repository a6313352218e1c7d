#include "rv/firmware/sim_camera.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>

#include "rv/core/error.hpp"

namespace rv::firmware {

namespace {

std::string sim_label(const CameraConfig& config) {
  return "camera '" + config.id + "' (" + config.model + ", simulated)";
}

ShutterLagModel make_lag(const CameraConfig& config, const SimCameraOptions& options) {
  try {
    // Each role gets its own stream from one seed, so three cameras do not share lags.
    return ShutterLagModel(
        options.mean_lag_ms.value_or(config.shutter_lag_ms), options.lag_jitter_ms,
        options.seed * std::uint64_t{0x9E3779B97F4A7C15} + static_cast<std::uint64_t>(config.role));
  } catch (const Error& error) {
    throw Error(error.context(), sim_label(config) + ": " + error.description());
  }
}

// Nikon-style names on the card: DSC_0001 with the source file's extension, upper case.
std::string card_name(std::size_t capture_index, const std::string& source_name) {
  std::string extension;
  if (const std::size_t dot = source_name.rfind('.'); dot != std::string::npos) {
    extension = source_name.substr(dot);
    for (char& c : extension)
      c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  char stem[16];
  std::snprintf(stem, sizeof stem, "DSC_%04zu", (capture_index % 9999) + 1);
  return stem + extension;
}

}  // namespace

SimCamera::SimCamera(const CameraConfig& config, std::shared_ptr<RawSource> source,
                     SimCameraOptions options)
    : id_(config.id),
      role_(config.role),
      identity_{.model = config.model,
                .serial = config.serial.value_or("SIM-" + config.id),
                .port = "sim:" + config.id},
      source_(std::move(source)),
      lag_(make_lag(config, options)),
      write_ns_(std::llround(options.write_ms * 1e6)),
      fault_(options.fault) {
  if (!source_)
    throw Error(sim_label(config) + ": no raw source given");
  if (!std::isfinite(options.write_ms) || options.write_ms < 0.0) {
    throw Error(ErrorContext{.field = "write_ms",
                             .expected = "a finite time >= 0 ms",
                             .got = std::to_string(options.write_ms)},
                sim_label(config) + ": invalid card write time");
  }
}

void SimCamera::configure(const CameraSettings& settings) {
  settings_ = settings;
}

std::optional<std::int64_t> SimCamera::release(std::int64_t release_ns) {
  if (vanished_ || fault_ == SimCameraFault::never_fires)
    return std::nullopt;
  const std::int64_t exposure_start_ns = release_ns + lag_.draw_ns();
  pending_.push_back({.capture_index = next_capture_++, .ready_ns = exposure_start_ns + write_ns_});
  if (fault_ == SimCameraFault::vanishes_mid_capture)
    vanished_ = true;
  return exposure_start_ns;
}

std::vector<DownloadedFile> SimCamera::collect_new_files(std::int64_t deadline_ns) {
  if (fault_ != SimCameraFault::vanishes_mid_capture)
    vanished_ = false;  // re-plugged
  if (vanished_) {
    throw Error("camera '" + id_ + "' (" + identity_.model + " #" + identity_.serial + " on " +
                identity_.port + ") vanished mid-capture: it fired but no longer answers, " +
                std::to_string(pending_.size()) + " file(s) not downloaded");
  }
  std::vector<DownloadedFile> files;
  std::size_t kept = 0;
  for (const Pending& pending : pending_) {
    if (pending.ready_ns > deadline_ns) {
      pending_[kept++] = pending;
      continue;
    }
    RawFile raw = source_->raw_file(pending.capture_index, role_);
    const std::uint64_t size = raw.bytes.size();
    files.push_back({.folder = kFolder,
                     .name = card_name(pending.capture_index, raw.name),
                     .bytes = std::move(raw.bytes),
                     .size_bytes = size});
  }
  pending_.resize(kept);
  return files;
}

}  // namespace rv::firmware

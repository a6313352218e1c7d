#include "rv/firmware/card_camera.hpp"

namespace rv::firmware {

CardCamera::CardCamera(const CameraConfig& config)
    : id_(config.id),
      identity_{.model = config.model,
                .serial = config.serial.value_or(""),
                .port = "card:" + config.id} {}

void CardCamera::configure(const CameraSettings& /*settings*/) {}

std::vector<DownloadedFile> CardCamera::collect_new_files(std::int64_t /*deadline_ns*/) {
  return {};
}

}  // namespace rv::firmware

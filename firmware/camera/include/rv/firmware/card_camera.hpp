#pragma once
// A camera whose images stay on its memory card: a body that libgphoto2 does not support
// (the Nikon D1x) or that the rig is not tethered to. rigd fires it through its wake and
// release lines like any other camera and watches its sync line; it cannot configure it or
// download from it. The capture records the image as `on_card` when the camera answered the
// release (its sync edge came, or it has no sync line to tell), and `rview ingest --card`
// later finds the file on the card by serial number, EXIF time and frame counter.
#include <cstdint>
#include <string>
#include <vector>

#include "rv/firmware/camera_device.hpp"
#include "rv/firmware/rig_config.hpp"

namespace rv::firmware {

class CardCamera final : public CameraDevice {
 public:
  // The identity is the rig file's: model, serial, port "card:ID".
  explicit CardCamera(const CameraConfig& config);

  const std::string& id() const noexcept override { return id_; }
  const CameraIdentity& identity() const noexcept override { return identity_; }
  // Nothing to apply: the technician sets the body (RAW, manual exposure) by hand.
  void configure(const CameraSettings& settings) override;
  // Always empty, at once: nothing is downloaded from a card camera.
  std::vector<DownloadedFile> collect_new_files(std::int64_t deadline_ns) override;
  bool leaves_images_on_card() const noexcept override { return true; }

 private:
  std::string id_;
  CameraIdentity identity_;
};

}  // namespace rv::firmware

#pragma once
// The real camera driver, on libgphoto2's C API. It opens one body on a given port with a
// given camlib (by model name, as libgphoto2 lists it), reads its serial number, applies the
// image format and exposure program, and after a release downloads the files the capture
// left on the camera:
//   - tethered, with events: gp_camera_wait_for_event until the deadline, downloading each
//     GP_EVENT_FILE_ADDED;
//   - for camlibs that report no events (wait_for_event not supported, e.g. libgphoto2's
//     "Directory Browse" on a disk: port): the difference between listings of the whole
//     camera filesystem taken before and after, with the filesystem cache reset between.
// Files stay on the camera's card (it is the second copy until the session store has them).
// Every libgphoto2 failure becomes one rv::Error naming the camera, its port, what was being
// done and gp_result_as_string (plus the message libgphoto2 gave its context, if any).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rv/firmware/camera_device.hpp"
#include "rv/firmware/rig_config.hpp"

namespace rv::firmware {

enum class NewFileDetection {
  automatic,  // events where the camlib supports them, else listings
  events,     // gp_camera_wait_for_event only (an error if unsupported)
  listing,    // listing differences only (for camlibs whose events omit FILE_ADDED)
};

struct GphotoOptions {
  NewFileDetection detection = NewFileDetection::automatic;
  // After a new file, keep waiting this long for more (RAW + JPEG come as two files), but
  // never past the caller's deadline. 0: return as soon as a look found something.
  double settle_ms = 500.0;
  double poll_interval_ms = 200.0;  // listing mode: time between two listings
};

// A camera libgphoto2's autodetection found (USB bodies; disk: ports are not autodetected).
struct DetectedCamera {
  std::string model{};
  std::string port{};
};
std::vector<DetectedCamera> detect_gphoto2_cameras();

class GphotoCamera final : public CameraDevice {
 public:
  // Opens the body of `model` (a libgphoto2 camlib model name, e.g. "Nikon DSC D100" or
  // "Directory Browse") on `port` (e.g. "usb:001,004", "disk:/media/card"). `id` names the
  // camera in messages. Takes the baseline listing that later collections compare against.
  static std::unique_ptr<GphotoCamera> open(const std::string& id, const std::string& model,
                                            const std::string& port, GphotoOptions options = {});
  // Opens the rig file's camera: on its port if the file gives one (then checks the serial
  // if the file gives one), else the one autodetected body of its model whose serial matches.
  static std::unique_ptr<GphotoCamera> open(const CameraConfig& config, GphotoOptions options = {});

  ~GphotoCamera() override;

  const std::string& id() const noexcept override;
  const CameraIdentity& identity() const noexcept override;
  void configure(const CameraSettings& settings) override;
  std::vector<DownloadedFile> collect_new_files(std::int64_t deadline_ns) override;

  // How new files are found now (automatic resolves to events or listing on first use).
  NewFileDetection detection() const noexcept;

  struct Impl;

 private:
  explicit GphotoCamera(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// CLOCK_MONOTONIC now, in ns: the clock of GphotoCamera's deadlines.
std::int64_t monotonic_now_ns() noexcept;

}  // namespace rv::firmware

#pragma once
// The camera layer's one interface: what rigd needs from a camera, whatever talks to it
// (libgphoto2 for a real body, nothing for a card-only body, the simulated camera for the
// sim rig). The shutter release is electrical (the GPIO layer): a camera device only
// identifies and configures the body and, after a release, watches for and downloads the
// files the capture produced.
//
// (The brief called this interface CameraDriver; that name is the rig config's enum
// rv::firmware::CameraDriver {gphoto2, card, sim}, which says which implementation a camera
// uses.)
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rv::firmware {

// Who the camera says it is.
struct CameraIdentity {
  std::string model{};   // as libgphoto2 names it, e.g. "Nikon DSC D100 (PTP mode)"
  std::string serial{};  // empty where the camera does not report one
  std::string port{};    // libgphoto2 port, e.g. "usb:001,004"; "sim:ID" for a sim camera
};

// What the body records. `raw` selects RAW only (NEF on a Nikon); `unchanged` leaves the
// body's own setting (needed for drivers that have no image-format setting at all).
enum class ImageFormat { raw, unchanged };

// The exposure program. The rig file has no exposure keys yet, so rigd uses `unchanged`:
// the technician sets the program (usually manual) on the body, and the layer leaves it.
enum class ExposureMode { unchanged, manual, aperture_priority, shutter_priority, program };

std::string_view to_string(ImageFormat format) noexcept;
std::string_view to_string(ExposureMode mode) noexcept;

struct CameraSettings {
  ImageFormat image_format = ImageFormat::raw;
  ExposureMode exposure_mode = ExposureMode::unchanged;
};

// One file a capture produced, downloaded from the camera.
struct DownloadedFile {
  std::string folder{};               // on the camera, e.g. "/store_00010001/DCIM/100NIKON"
  std::string name{};                 // on the camera, e.g. "DSC_0001.NEF"
  std::vector<std::uint8_t> bytes{};  // the whole file, in memory
  std::uint64_t size_bytes = 0;       // == bytes.size()
};

class CameraDevice {
 public:
  virtual ~CameraDevice() = default;
  CameraDevice() = default;
  CameraDevice(const CameraDevice&) = delete;
  CameraDevice& operator=(const CameraDevice&) = delete;

  // The rig file's camera id ("sky"), used in every message about this camera.
  virtual const std::string& id() const noexcept = 0;
  virtual const CameraIdentity& identity() const noexcept = 0;

  // Applies the settings; throws rv::Error naming the camera when one cannot be applied.
  virtual void configure(const CameraSettings& settings) = 0;

  // The files that appeared on the camera since it was opened or last collected, each one
  // returned exactly once, in the order they appeared. Looks at least once, then waits for
  // files until `deadline_ns` (on the device's monotonic clock: CLOCK_MONOTONIC for a real
  // camera, the caller's simulated clock for a sim camera); returns early once files have
  // arrived and no more follow within the device's settle time. An empty result means
  // nothing arrived in time. Throws rv::Error naming the camera if it fails or vanishes.
  virtual std::vector<DownloadedFile> collect_new_files(std::int64_t deadline_ns) = 0;

  // True for a camera rigd fires but never downloads from (card_camera.hpp): its image is
  // recorded as left on its card.
  virtual bool leaves_images_on_card() const noexcept { return false; }
};

}  // namespace rv::firmware

#pragma once
// Who took a raw file and when, read from its header without decoding the image: what
// `rview ingest` needs to match files from a camera card to the captures of a session.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace rv::raw {

struct RawIdentity {
  std::string make{};  // LibRaw's normalised make
  std::string model{};
  std::string serial{};  // body serial number; empty when the file has none
  // EXIF DateTimeOriginal on the camera clock, "YYYY-MM-DDTHH:MM:SS" (no UTC offset).
  std::optional<std::string> timestamp_camera_clock{};
  // EXIF ImageNumber (0x9211, TIFF/EP): the camera's frame counter where it records one.
  std::optional<std::uint32_t> image_number{};
  double exposure_s = 0;  // nominal, 0 when not recorded
};

// LibRaw open_file only (no unpack: a few milliseconds for any size). rv::Error naming the
// file when it is missing, not a raw file LibRaw knows, or a JPEG.
RawIdentity read_raw_identity(const std::filesystem::path& path);

}  // namespace rv::raw

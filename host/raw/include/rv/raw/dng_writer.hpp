#pragma once
// Writes a raw mosaic as a DNG file (DNG 1.4, readable by DNG 1.1 readers) that LibRaw and
// other raw decoders read like a camera's own: one uncompressed 16-bit CFA image in IFD0 and
// an EXIF IFD with the exposure settings. The file holds only what a real camera records;
// the simulator's ground truth goes in a separate JSON. Tags and values: docs/formats/dng.md.
#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "rv/raw/raw_mosaic.hpp"

namespace rv::raw {

// XYZ (D65, Y = 1 for the white) to linear sRGB, IEC 61966-2-1: the default ColorMatrix1,
// i.e. a camera whose native primaries are sRGB's. A camera model should supply its own.
inline constexpr std::array<double, 9> kXyzToLinearSrgb = {3.2404542,  -1.5371385, -0.4985314,  //
                                                           -0.9692660, 1.8760108,  0.0415560,   //
                                                           0.0556434,  -0.2040259, 1.0572252};

struct DngMetadata {
  std::string make{};                 // IFD0 Make, e.g. "NIKON CORPORATION"; required
  std::string model{};                // IFD0 Model, e.g. "NIKON D100"; required
  std::string unique_camera_model{};  // DNG UniqueCameraModel; empty: "make model"
  std::string serial{};               // CameraSerialNumber + EXIF BodySerialNumber; empty: left out
  double exposure_time_s = 0.01;      // nominal shutter time, EXIF ExposureTime
  double iso = 100;                   // EXIF ISOSpeedRatings, 1..65535 (rounded)
  double f_number = 8;                // EXIF FNumber
  double focal_length_mm = 50;        // EXIF FocalLength
  std::string datetime_original{};    // "YYYY:MM:DD HH:MM:SS" (EXIF form); required
  std::string software{};             // IFD0 Software; empty: left out
  std::optional<std::uint32_t> image_number{};  // EXIF ImageNumber (frame counter); none: left out
  // XYZ -> camera native (DNG ColorMatrix1, row-major 3x3) under CalibrationIlluminant1
  // (D65), scaled so that the D65 white maps to a largest channel of 1.
  std::array<double, 9> color_matrix1 = kXyzToLinearSrgb;
  // Camera-native RGB of a neutral under the capture's light (DNG AsShotNeutral), each in
  // (0, 1].
  std::array<double, 3> as_shot_neutral = {1.0, 1.0, 1.0};

  // rv::Error naming the field unless: make and model are non-empty, every string is
  // printable ASCII, datetime_original has the EXIF form with a valid date and time, the
  // exposure time, f-number and focal length are finite and positive, the ISO rounds into
  // 1..65535, the matrix is finite and the neutral within (0, 1].
  void validate() const;
};

// LibRaw (0.20, 0.21) takes no raw image narrower or shorter than this, so write_dng refuses
// smaller mosaics rather than write a file that cannot be decoded.
inline constexpr std::size_t kMinDngSidePx = 22;

// Writes `mosaic` and `metadata` to `path` through rv::AtomicFile: on any error no file (and
// no temporary) is left and an earlier file at `path` is untouched. Throws rv::Error naming
// the file for an invalid mosaic or metadata (see their validate()), a missing directory, or
// anything libtiff reports (its messages are quoted, never printed).
void write_dng(const std::filesystem::path& path, const RawMosaic& mosaic,
               const DngMetadata& metadata);

}  // namespace rv::raw

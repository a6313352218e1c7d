#pragma once
// Report files of `rview calib checker` and `rview validate colorchecker`:
//   checker-overlay.png   the tone-mapped chart (the detector's view) with each sampled region
//                         outlined and labelled with its ΔE00 under the recommended model
//                         (green < 1, yellow < 2, red ≥ 2; grey with × when left out)
//   checker-patches.csv   one row per patch: sample statistics, flags, reference Lab, ΔE*ab
//                         and ΔE00 (training and leave-one-out) of every model and the peer
//   side-by-side PNG      per patch, left half rendered, right half photographed, both
//                         through the colour model, shown in sRGB (von Kries scaling of XYZ
//                         from the chart's white to D65, IEC 61966-2-1 encoding, clipped)
// PNGs are 8-bit (display only, never measurement); all files are written atomically.
#include <filesystem>
#include <vector>

#include "rv/calib/checker_calibration.hpp"
#include "rv/calib/checker_validation.hpp"
#include "rv/image/radiance_image.hpp"

namespace rv::calib {

std::vector<std::filesystem::path> write_checker_report(const CheckerCalibration& calibration,
                                                        const image::RadianceImage& image,
                                                        const std::filesystem::path& dir);

void write_side_by_side(const std::filesystem::path& path, const ValidationResult& result,
                        const color::XYZ& white, std::size_t cell_px = 64);

}  // namespace rv::calib

#pragma once
// Geometry of the 24-patch ColorChecker (X-Rite ColorChecker Classic, 6 × 4 patches) in an
// image. The chart is described by the four outer corners of its patch grid (the outer
// corners of the corner patches), in image pixels with pixel centres on integers (OpenCV's
// convention), in this order as the chart is normally held (grey row at the bottom):
//   0 top-left (dark skin), 1 top-right (bluish green), 2 bottom-right (black),
//   3 bottom-left (white).
// Chart coordinates (u, v) are in patch pitches: u ∈ [0, 6 − g], v ∈ [0, 4 − g], with g the
// gap between patches as a fraction of the pitch (about 0.15 on the physical chart); patch
// (column c, row r), index 6 r + c, covers [c, c + 1 − g] × [r, r + 1 − g]. A homography
// (Hartley & Zisserman, Multiple View Geometry, 2nd ed., §4.1, four-point DLT) maps chart
// coordinates to pixels, so perspective views are handled exactly.
//
// Corner sidecar (--corners FILE, docs/formats/colour-calibration.md): JSON
//   {"schema": "rv.chart.corners/1", "corners_px": [[x, y], [x, y], [x, y], [x, y]]}
// in the order above; unknown keys are errors.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace rv::calib {

inline constexpr std::size_t kCheckerColumns = 6;
inline constexpr std::size_t kCheckerRows = 4;
inline constexpr std::size_t kCheckerPatches = kCheckerColumns * kCheckerRows;
inline constexpr double kCheckerGapFraction = 0.15;
inline constexpr const char* kCornersSchema = "rv.chart.corners/1";

using PixelPoint = std::array<double, 2>;

struct ChartCorners {
  std::array<PixelPoint, 4> corners_px{};  // top-left, top-right, bottom-right, bottom-left
  std::string source{};                    // "mcc detector", a sidecar file, …
};

// The part of one patch that is sampled: a quad in pixels (the patch's central fraction).
struct PatchRegion {
  std::size_t index = 0;
  std::array<PixelPoint, 4> quad_px{};
  PixelPoint centre_px{};
};

// Regions of all 24 patches; inner_fraction in (0, 1] of the patch side (0.5: the central
// half, away from the edges and the blur across them). rv::Error for a degenerate quad
// (collinear corners, a bow tie) or a bad fraction.
std::vector<PatchRegion> patch_regions(const ChartCorners& corners, double inner_fraction);

// The chart's outline (its patch grid) mapped to pixels at chart coordinates (u, v).
PixelPoint chart_to_pixel(const ChartCorners& corners, double u, double v);

// Reads a corner sidecar (see above); rv::Error naming the file and the field.
ChartCorners read_corners_file(const std::filesystem::path& path);

}  // namespace rv::calib

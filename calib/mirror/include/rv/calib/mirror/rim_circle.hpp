#pragma once
// The mirror rim in the image: the outer edge of the bright mirror disc, close to a circle
// (an ellipse for a tilted mirror; the fitted circle is then only a start). Its centre starts
// the principal point of the calibration, so the fit does not assume the principal point at
// the image centre (the calibration then searches around it).
//
// Method: Canny edges (Canny, PAMI 1986) of the blurred image; RANSAC (Fischler & Bolles 1981)
// over three-point circles with a radius between min_radius_fraction and max_radius_fraction
// of the image's shorter side, scored by the number of edge points within inlier_px of the
// circle and by how much of the circumference they cover; then the algebraic least-squares
// circle (Kåsa, IEEE Trans. Instrum. Meas. 1976: x² + y² + D x + E y + F = 0, linear in
// D, E, F) through the inliers.
#include <filesystem>
#include <optional>
#include <string>

namespace rv::calib::mirror {

struct RimCircleOptions {
  double min_radius_fraction = 0.30;
  double max_radius_fraction = 0.75;
  double inlier_px = 2.0;
  double min_coverage = 0.5;  // fraction of 5° sectors of the circle that hold an inlier
  int ransac_iterations = 4000;
  unsigned seed = 1;
};

struct RimCircle {
  double centre_u_px = 0, centre_v_px = 0;  // OpenCV pixel convention
  double radius_px = 0;
  double rms_residual_px = 0;  // of the inliers about the fitted circle
  double coverage = 0;         // as in RimCircleOptions::min_coverage
  int inliers = 0;
};

struct RimSearch {
  std::optional<RimCircle> circle;
  std::string reason;  // why no circle was accepted, or "found"
};

// rv::Error only when the image cannot be read; a missing rim is a RimSearch with a reason.
RimSearch find_rim_circle(const std::filesystem::path& image, const RimCircleOptions& options = {});

}  // namespace rv::calib::mirror

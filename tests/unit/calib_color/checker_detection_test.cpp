// Chart location with OpenCV's mcc detector on simulated captures: straight, rotated, at an
// angle (perspective), small in the frame, partly shadowed; and the failure message.
#include <doctest/doctest.h>

#include <cmath>

#include <filesystem>

#include "chart_fixture.hpp"
#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"

namespace rv {
namespace {

// Largest distance between detected and true patch centres, pixels.
double centre_error_px(const calib::ChartCorners& found, const calib::ChartCorners& truth) {
  const auto a = calib::patch_regions(found, 0.5);
  const auto b = calib::patch_regions(truth, 0.5);
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, std::hypot(a[i].centre_px[0] - b[i].centre_px[0],
                                       a[i].centre_px[1] - b[i].centre_px[1]));
  }
  return worst;
}

std::vector<double> reference_y() {
  const auto ref = calib::predict_checker(test::ohta(), test::at_range_illuminant(), test::d70());
  std::vector<double> y;
  for (const auto& xyz : ref.xyz)
    y.push_back(xyz.Y);
  return y;
}

// Detect and check every patch centre lands within max_fraction of a patch pitch of the
// truth. The mcc box itself is good to 2–3 px (measured here); at 0.15 pitch the sampled
// central half (±0.21 pitch) stays inside the patch; the small chart (10 px pitch) and the
// steep perspective are held to what the detector gives (see the validation page).
void check_detects(const sim::ChartCapture& cap, double pitch_px, double max_fraction = 0.15,
                   double min_correlation = 0.9) {
  const auto planes = calib::colour_planes(cap.image);
  const auto found = calib::detect_checker(cap.image, planes, reference_y());
  REQUIRE(found.has_value());
  const double err = centre_error_px(found->corners, test::true_corners(cap));
  MESSAGE("centre error ", err, " px (pitch ", pitch_px,
          " px), r = ", found->orientation_correlation);
  CHECK(err < max_fraction * pitch_px);
  CHECK(found->orientation_correlation > min_correlation);
}

std::array<std::array<double, 2>, 4> rotated(double cx, double cy, double half_w, double half_h,
                                             double deg) {
  const double a = deg * 3.14159265358979 / 180.0, c = std::cos(a), s = std::sin(a);
  const std::array<std::array<double, 2>, 4> local{
      {{-half_w, -half_h}, {half_w, -half_h}, {half_w, half_h}, {-half_w, half_h}}};
  std::array<std::array<double, 2>, 4> out{};
  for (std::size_t i = 0; i < 4; ++i)
    out[i] = {cx + c * local[i][0] - s * local[i][1], cy + s * local[i][0] + c * local[i][1]};
  return out;
}

TEST_CASE("detection: straight chart") {
  check_detects(test::capture(true), 200.0 / 5.85);
}

TEST_CASE("detection: rotated by 25 degrees") {
  check_detects(test::capture(true, nullptr, rotated(160, 120, 95, 62, 25)), 190.0 / 5.85);
}

TEST_CASE("detection: upside down (orientation from the grey ramp)") {
  check_detects(test::capture(true, nullptr, rotated(160, 120, 95, 62, 180)), 190.0 / 5.85);
}

TEST_CASE("detection: at an angle (perspective)") {
  check_detects(test::capture(true, nullptr, {{{70, 40}, {250, 70}, {240, 170}, {80, 200}}}),
                170.0 / 5.85, 0.2);
}

TEST_CASE("detection: small in the frame") {
  check_detects(test::capture(true, nullptr, {{{140, 100}, {200, 100}, {200, 140}, {140, 140}}}),
                60.0 / 5.85, 0.3);
}

TEST_CASE("detection: partly shadowed") {
  sim::ChartCaptureSettings s;
  s.reflectances = test::ohta();
  s.irradiance = test::at_range_illuminant();
  s.shadow_from_u = 3.5;  // the right part of the chart in shadow (a cast edge through column 4)
  s.shadow_factor = 0.4;
  const auto cap = sim::simulate_chart_capture(s);
  // The shadowed half lowers the luminance correlation the orientation test uses.
  check_detects(cap, 200.0 / 5.85, 0.15, 0.8);
  const auto ref = calib::predict_checker(test::ohta(), test::at_range_illuminant(), test::d70());
  const auto cal = calib::calibrate_checker(
      cap.image, ref, {.corners = test::true_corners(cap), .peer = false, .delta_e_fits = false});
  // Column 4 (patches 4, 10, 16, 22) is cut by the shadow edge: flagged, left out.
  for (std::size_t p : {3u, 9u, 15u, 21u}) {
    CHECK(cal.samples[p].glare);
    CHECK_FALSE(cal.used[p]);
  }
}

TEST_CASE("detection: no chart gives a message asking for corners") {
  sim::ChartCaptureSettings s;
  s.reflectances = test::ohta();
  s.irradiance = test::at_range_illuminant();
  s.corners_px = {{{-900, -900}, {-800, -900}, {-800, -850}, {-900, -850}}};  // outside the frame
  const auto cap = sim::simulate_chart_capture(s);
  const auto ref = calib::predict_checker(test::ohta(), test::at_range_illuminant(), test::d70());
  CHECK_THROWS_WITH_AS(calib::calibrate_checker(cap.image, ref),
                       doctest::Contains("the corners option"), Error);
}

TEST_CASE("corner sidecar: read, and bad files named") {
  const auto dir = std::filesystem::temp_directory_path() / "rv_calib_color_corners";
  std::filesystem::create_directories(dir);
  write_file_atomically(
      dir / "good.json",
      R"({"schema": "rv.chart.corners/1", "corners_px": [[60,50],[260,50],[260,180],[60,180]]})");
  const auto c = calib::read_corners_file(dir / "good.json");
  CHECK(c.corners_px[2][0] == 260.0);
  write_file_atomically(dir / "bowtie.json",
                        R"({"corners_px": [[60,50],[260,180],[260,50],[60,180]]})");
  CHECK_THROWS_WITH_AS(calib::read_corners_file(dir / "bowtie.json"),
                       doctest::Contains("bowtie.json"), Error);
  write_file_atomically(dir / "extra.json",
                        R"({"corners_px": [[60,50],[260,50],[260,180],[60,180]], "colour": 1})");
  CHECK_THROWS_WITH_AS(calib::read_corners_file(dir / "extra.json"), doctest::Contains("colour"),
                       Error);
}

}  // namespace
}  // namespace rv

// Degenerate colour-calibration input (issue 22, item 14): corners on an image without a
// chart, patches clipped in a file that carries no saturation mask, a white patch left out.
// Each ends in a refusal that says what to check, or patches flagged and left out, never a
// fit reported as a calibration.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "chart_fixture.hpp"
#include "rv/core/error.hpp"

namespace rv {
namespace {

calib::CheckerReference reference() {
  return calib::predict_checker(test::ohta(), test::at_range_illuminant(), test::d70());
}

// The capture's image with every band replaced by `value(x, y)` (the same in R, G, B, plus
// noise): what the corners see when the chart is not there.
image::RadianceImage without_chart(const sim::ChartCapture& cap, double (*value)(double, double)) {
  image::RadianceImage img = cap.image;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (std::size_t b = 0; b < img.bands().size(); ++b) {
    auto& plane = img.plane(b);
    for (std::size_t y = 0; y < img.height(); ++y)
      for (std::size_t x = 0; x < img.width(); ++x)
        plane[img.index(x, y)] =
            static_cast<float>(value(static_cast<double>(x) / static_cast<double>(img.width()),
                                     static_cast<double>(y) / static_cast<double>(img.height())) *
                               (1.0 + noise(rng)));
  }
  std::fill(img.saturated_mask().begin(), img.saturated_mask().end(), std::uint8_t{0});
  return img;
}

TEST_CASE("corners on an image without a chart are refused, whatever the image") {
  const auto cap = test::capture(true);
  const auto ref = reference();
  const calib::CheckerOptions options{
      .corners = test::true_corners(cap), .peer = false, .delta_e_fits = false};
  // A flat grey wall, a left-to-right and a right-to-left ramp, a vertical ramp, a texture:
  // each fails the luminance correlation, the grey row or the fit, and says so.
  const std::vector<double (*)(double, double)> scenes = {
      [](double, double) { return 0.2; }, [](double x, double) { return 0.05 + 0.5 * x; },
      [](double x, double) { return 0.55 - 0.5 * x; },
      [](double, double y) { return 0.05 + 0.5 * y; },
      [](double x, double y) { return 0.3 + 0.2 * std::sin(40.0 * x) * std::cos(31.0 * y); }};
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    CAPTURE(k);
    const auto img = without_chart(cap, scenes[k]);
    CHECK_THROWS_WITH_AS(calib::calibrate_checker(img, ref, options),
                         doctest::Contains("ColorChecker"), Error);
  }
  // The chart itself at the same corners still calibrates.
  const auto cal = calib::calibrate_checker(cap.image, ref, options);
  CHECK(cal.fits[0].train_00.mean < 2.0);
}

TEST_CASE("patches clipped in a file without a saturation mask are found and left out") {
  sim::ChartCaptureSettings s;
  s.reflectances = test::ohta();
  s.irradiance = test::at_range_illuminant();
  s.brightest_fraction_of_saturation = 3.0;  // the white and several bright patches clip
  auto cap = sim::simulate_chart_capture(s);
  const auto ref = reference();
  const calib::CheckerOptions options{
      .corners = test::true_corners(cap), .peer = false, .delta_e_fits = false};
  const auto masked = calib::calibrate_checker(cap.image, ref, options);
  const auto saturated = std::count_if(masked.samples.begin(), masked.samples.end(),
                                       [](const calib::PatchSample& p) { return p.saturated; });
  REQUIRE(saturated >= 4);
  // The same image written without its mask (e.g. an EXR from another tool).
  std::fill(cap.image.saturated_mask().begin(), cap.image.saturated_mask().end(), std::uint8_t{0});
  const auto cal = calib::calibrate_checker(cap.image, ref, options);
  std::size_t flagged = 0;
  for (std::size_t p = 0; p < cal.samples.size(); ++p) {
    CAPTURE(p);
    if (masked.samples[p].saturated) {
      CHECK(cal.samples[p].clipped);
      CHECK_FALSE(cal.used[p]);
      CHECK(cal.samples[p].flags().find("clipped") != std::string::npos);
      ++flagged;
    } else {
      CHECK_FALSE(cal.samples[p].clipped);
    }
  }
  CHECK(flagged == static_cast<std::size_t>(saturated));
  // The fit on the unclipped patches is as good as with the mask.
  CHECK(cal.fits[0].train_00.mean == doctest::Approx(masked.fits[0].train_00.mean).epsilon(0.05));
  CHECK(cal.fits[0].train_00.mean < 2.0);
}

TEST_CASE("a noise-free chart's brightest patch is not taken for a clip") {
  const auto cap = test::capture(false);
  const auto cal = calib::calibrate_checker(
      cap.image, reference(),
      {.corners = test::true_corners(cap), .peer = false, .delta_e_fits = false});
  for (const auto& p : cal.samples)
    CHECK_FALSE(p.clipped);
}

TEST_CASE("a left-out white patch gives no white estimate (null), not zeros") {
  sim::ChartCaptureSettings s;
  s.reflectances = test::ohta();
  s.irradiance = test::at_range_illuminant();
  s.brightest_fraction_of_saturation = 1.25;  // only the white clips
  const auto cap = sim::simulate_chart_capture(s);
  const auto cal = calib::calibrate_checker(
      cap.image, reference(),
      {.corners = test::true_corners(cap), .peer = false, .delta_e_fits = false});
  REQUIRE_FALSE(cal.used[18]);
  REQUIRE(cal.illuminant.has_value());
  CHECK_FALSE(cal.illuminant->from_white.has_value());
  CHECK_FALSE(cal.illuminant->white_vs_ramp_rel.has_value());
  const auto json = calib::to_json(cal);
  CHECK(json["illuminant_estimate"]["from_white"].is_null());
  CHECK(json["illuminant_estimate"]["white_vs_ramp_rel"].is_null());
  // With the white usable, both are numbers.
  const auto full = test::capture(true);
  const auto good = calib::calibrate_checker(
      full.image, reference(),
      {.corners = test::true_corners(full), .peer = false, .delta_e_fits = false});
  REQUIRE(good.illuminant.has_value());
  REQUIRE(good.illuminant->from_white.has_value());
  CHECK((*good.illuminant->from_white)[1] > 0.0);
}

}  // namespace
}  // namespace rv

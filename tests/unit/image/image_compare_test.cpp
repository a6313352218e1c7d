// Relative RMS error of an image against a reference, over the reference's mask.
#include <doctest/doctest.h>

#include <cmath>

#include "rv/core/error.hpp"
#include "rv/image/image_compare.hpp"

TEST_CASE("relative RMS error over the reference's mask, per band") {
  rv::image::RadianceImage reference(2, 2, {{.name = "R"}, {.name = "A", .unit = "1"}});
  rv::image::RadianceImage test(2, 2, {{.name = "R"}});
  reference.plane("R") = {1.0f, 2.0f, 3.0f, 100.0f};
  reference.plane("A") = {1.0f, 1.0f, 0.5f, 0.0f};  // the last pixel is background
  test.plane("R") = {1.1f, 2.0f, 2.7f, -50.0f};
  const auto r = rv::image::compare_images(test, reference, {"R"}, "A");
  CHECK(r.pixels == 3);
  // sqrt(0.1² + 0 + 0.3²) / sqrt(1 + 4 + 9)
  CHECK(r.bands[0].relative_rms_error ==
        doctest::Approx(std::sqrt(0.01 + 0.09) / std::sqrt(14.0)).epsilon(1e-6));
  CHECK(r.worst_relative_rms_error == doctest::Approx(r.bands[0].relative_rms_error));
  const auto all = rv::image::compare_images(test, reference, {"R"}, "");
  CHECK(all.pixels == 4);
  CHECK_THROWS_AS(rv::image::compare_images(test, reference, {"G"}, "A"), rv::Error);
  CHECK_THROWS_AS(
      rv::image::compare_images(test, rv::image::RadianceImage(3, 2, {{.name = "R"}}), {"R"}, ""),
      rv::Error);
  test.plane("R")[0] = NAN;
  CHECK_THROWS_AS(rv::image::compare_images(test, reference, {"R"}, "A"), rv::Error);
}

// fill_sky's stages one at a time (issue 23: the pipeline cut into named stages, each tested
// on its own where it has a number to assert), on the virtual rig's truth sphere with the
// sun's region saturated and the zenith and nadir blanked as the unwarp delivers them.
#include <doctest/doctest.h>

#include <cmath>
#include <set>

#include "fill_pass.hpp"
#include "fill_support.hpp"
#include "rv/sphere/sphere_map.hpp"

namespace rv::skyfill::test {
namespace {

using detail::FillPass;

struct Blanked {
  Truth truth;
  image::RadianceImage map;
  std::vector<std::size_t> saturated, zenith, nadir;
};

Blanked blanked(double sun_elevation_deg, sim::SkyScale sky = sim::SkyScale::ies_daylight) {
  TruthScene scene;
  scene.sky_scale = sky;
  scene.sun_elevation_deg = sun_elevation_deg;
  scene.earth_sun_distance_au = distance_au_of_day(unit_distance_day());
  Blanked s{make_truth(scene), {}, {}, {}, {}};
  s.map = s.truth.map;
  s.saturated = saturate_around_sun(s.map, s.truth, 2.0, 4095.0F);
  s.zenith = blank_cap(s.map, 84.0);
  s.nadir = blank_cap(s.map, -70.0);
  return s;
}

double worst_relative(const image::RadianceImage& map, const image::RadianceImage& truth,
                      const std::vector<std::size_t>& pixels) {
  double worst = 0;
  for (const std::size_t p : pixels)
    for (std::size_t b = 0; b < map.band_count(); ++b)
      worst = std::max(worst, std::abs(static_cast<double>(map.plane(b)[p]) /
                                           static_cast<double>(truth.plane(b)[p]) -
                                       1.0));
  return worst;
}

}  // namespace

TEST_CASE(
    "stage 1, classify_pixels: every saturated or blanked pixel is fillable, the rest known") {
  Blanked s = blanked(45.0);
  const FillInputs in = fill_inputs(s.truth);
  FillPass pass(s.map, in);
  pass.classify_pixels();
  const auto& st = pass.state();
  std::set<std::size_t> expected(s.saturated.begin(), s.saturated.end());
  expected.insert(s.zenith.begin(), s.zenith.end());
  expected.insert(s.nadir.begin(), s.nadir.end());
  std::size_t fillable = 0;
  for (std::size_t p = 0; p < st.fillable.size(); ++p) {
    fillable += st.fillable[p];
    REQUIRE(static_cast<bool>(st.fillable[p]) == expected.contains(p));
    REQUIRE(st.known[p] == 1 - st.fillable[p]);
  }
  CHECK(fillable == expected.size());
  CHECK(pass.report().json["pixels"]["fillable"] == expected.size());
  // The 2° saturated cap is the sun's region: all of it, and none of the caps.
  CHECK(st.sun_up);
  CHECK(st.sun_fill);
  for (const std::size_t p : s.saturated)
    CHECK(st.in_sun_region[p] == 1);
  for (const std::size_t p : s.zenith)
    CHECK(st.in_sun_region[p] == 0);
  // The disk's radius: 0.2666° / distance (Astronomical Almanac), at 1 AU.
  CHECK(st.radius * 180.0 / 3.14159265358979323846 == doctest::Approx(0.2666).epsilon(0.01));
}

TEST_CASE("stage 1 with the sun below the horizon: no sun fill, and the reason says why") {
  Blanked s = blanked(45.0);
  FillInputs in = fill_inputs(s.truth);
  in.sun.apparent_zenith_deg = 95.0;
  FillPass pass(s.map, in);
  pass.classify_pixels();
  CHECK_FALSE(pass.state().sun_fill);
  CHECK(pass.state().no_sun_reason.find("below the horizon") != std::string::npos);
}

TEST_CASE("stages 2 and 3: the aureole law on the ring, the blind spots filled from their rims") {
  Blanked s = blanked(45.0);
  const FillInputs in = fill_inputs(s.truth);
  FillPass pass(s.map, in);
  pass.classify_pixels();
  pass.fit_aureole_ring();
  REQUIRE(pass.state().aureole.has_value());
  const AureoleFit& fit = *pass.state().aureole;
  CHECK(fit.sample_count() >= 8);
  for (const auto& band : fit.bands()) {
    // The sky brightens toward the sun: a falling power law, L ∝ χ^−n with n > 0.
    CHECK(band.exponent > 0.0);
    CHECK(std::isfinite(band.amplitude));
  }
  pass.fill_blind_spots();
  // Only the caps (the sun's region waits for stage 4): the same bounds as the whole fill.
  CHECK(pass.report().filled_pixels == s.zenith.size() + s.nadir.size());
  CHECK(worst_relative(s.map, s.truth.map, s.zenith) < 0.02);
  CHECK(worst_relative(s.map, s.truth.map, s.nadir) < 1e-4);
  for (const std::size_t p : s.saturated)
    CHECK(s.map.is_saturated(p));  // untouched by stage 3
}

TEST_CASE("stages 4 to 7: the aureole into the sun's region, the beam, the disk, the closure") {
  Blanked s = blanked(45.0);
  const FillInputs in = fill_inputs(s.truth);
  FillPass pass(s.map, in);
  pass.classify_pixels();
  pass.fit_aureole_ring();
  pass.fill_blind_spots();
  pass.fill_sun_region_sky();
  CHECK(pass.state().disk_s >= in.options.disk_min_supersampling);
  CHECK(pass.report().stage("aureole").ran);
  for (const std::size_t p : s.saturated)
    CHECK_FALSE(s.map.is_saturated(p));
  pass.ground_albedo_and_turbidity();
  // The met data gave the turbidity: used as given, with the stated σ.
  CHECK(pass.state().tau == *in.met.aerosol_turbidity_500nm);
  CHECK(pass.state().tau_sigma == in.options.met_turbidity_sigma);
  CHECK_FALSE(pass.report().stage("turbidity").ran);
  pass.render_sun_disk();
  const auto& st = pass.state();
  REQUIRE(st.model_dni.size() == 3);
  for (std::size_t b = 0; b < 3; ++b) {
    // The disk against the world's beam (its own radiative transfer): issue 9's 3 %.
    CHECK(pass.report().disk_direct_normal_rendered[b] ==
          doctest::Approx(s.truth.direct_normal[b]).epsilon(0.03));
    // The rendering conserves the model's beam (the disk lies wholly in filled pixels).
    CHECK(pass.report().disk_direct_normal_rendered[b] ==
          doctest::Approx(st.model_dni[b]).epsilon(2e-3));
  }
  pass.check_closure();
  const FillReport r = pass.take_report();
  for (std::size_t b = 0; b < 3; ++b)
    CHECK(r.ghi_filled[b] == doctest::Approx(s.truth.ghi[b]).epsilon(0.02));
  CHECK(r.left_invalid_pixels == 0);
  sphere::check_sphere_map(s.map, "filled");  // no NaN, no Inf
}

}  // namespace rv::skyfill::test

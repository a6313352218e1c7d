// The sky fill on the virtual rig (issue 9, "Tests"): truth sphere maps from the simulated
// world (which shares no model with the fill), the sun's region saturated and the zenith and
// nadir blanked as the unwarp delivers them, then filled and compared with the truth.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "fill_support.hpp"
#include "rv/core/error.hpp"
#include "rv/sphere/sphere_map.hpp"

namespace rv::skyfill::test {
namespace {

using sphere::Provenance;

struct Scenario {
  Truth truth;
  image::RadianceImage map;
  std::vector<std::size_t> saturated, zenith, nadir;
};

Scenario scenario(double sun_elevation_deg, bool saturate, double sun_azimuth_deg = 180,
                  sim::SkyScale sky_scale = sim::SkyScale::ies_daylight) {
  TruthScene scene;
  scene.sky_scale = sky_scale;
  scene.sun_elevation_deg = sun_elevation_deg;
  scene.sun_azimuth_deg = sun_azimuth_deg;
  scene.earth_sun_distance_au = distance_au_of_day(unit_distance_day());
  Scenario s{make_truth(scene), {}, {}, {}, {}};
  s.map = s.truth.map;
  // 12-bit camera at a sky exposure: the disk and the sky within 2° clip.
  if (saturate)
    s.saturated = saturate_around_sun(s.map, s.truth, 2.0, 4095.0F);
  s.zenith = blank_cap(s.map, 84.0);  // the camera's reflection in the upper mirror
  s.nadir = blank_cap(s.map, -70.0);  // the mount under the lower mirror
  return s;
}

void check_finite_and_coded(const image::RadianceImage& map) {
  const sphere::LatLongGrid grid = sphere::check_sphere_map(map, "filled");  // throws on NaN/Inf
  std::size_t invalid = 0;
  for (std::size_t p = 0; p < grid.pixel_count(); ++p)
    invalid += map.is_invalid(p) ? 1U : 0U;
  CHECK(invalid == 0);
  CHECK(map.saturated_count() == 0);
}

double relative(double a, double b) {
  return a / b - 1.0;
}

TEST_CASE("virtual rig, sun at 45 deg: disk radiance within 3 %, GHI within 2 %, provenance") {
  Scenario s = scenario(45.0, true);
  const image::RadianceImage before = s.map;
  const auto start = std::chrono::steady_clock::now();
  const FillReport r = fill_sky(s.map, fill_inputs(s.truth));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  MESSAGE("fill_sky 512x256, sun at 45 deg: " << seconds << " s");
  check_finite_and_coded(s.map);
  CHECK(r.stage("sun_disk").ran);
  CHECK(r.stage("aureole").ran);
  CHECK(r.stage("blind_spots").ran);
  CHECK_FALSE(r.stage("turbidity").ran);  // the met data gave it
  // Only fillable pixels changed; the sun's pixels are sun_model, the caps filled.
  for (std::size_t p = 0; p < s.map.pixel_count(); ++p) {
    if (before.invalid_mask()[p] || before.saturated_mask()[p])
      continue;
    REQUIRE(sphere::provenance_at(s.map, p) == Provenance::measured);
    for (std::size_t b = 0; b < 3; ++b)
      REQUIRE(s.map.plane(b)[p] == before.plane(b)[p]);
  }
  for (const std::size_t p : s.saturated)
    CHECK(sphere::provenance_at(s.map, p) == Provenance::sun_model);
  for (const std::size_t p : s.zenith)
    CHECK(sphere::provenance_at(s.map, p) == Provenance::filled);
  for (const std::size_t p : s.nadir)
    CHECK(sphere::provenance_at(s.map, p) == Provenance::filled);

  const auto filled_flux = [&] {
    std::vector<double> out(3, 0.0);
    const sphere::LatLongGrid g(s.map.width(), s.map.height());
    for (const std::size_t p : s.saturated)
      for (std::size_t b = 0; b < 3; ++b)
        out[b] += static_cast<double>(s.map.plane(b)[p]) * g.solid_angle_sr(p / s.map.width());
    return out;
  }();
  const auto truth_flux = s.truth.sun_region_flux(s.saturated);
  const double omega = s.truth.world.sun_disk_solid_angle_sr();
  for (std::size_t b = 0; b < 3; ++b) {
    const std::string name = s.truth.bands.bands[b].name;
    // The disk's band radiance: its rendered integral over the disk / Ω, against the world's.
    const double disk_error =
        relative(r.disk_direct_normal_rendered[b] / omega, s.truth.direct_normal[b] / omega);
    // Everything in the saturated 2° cap (disk + aureole), pixel by pixel integrated.
    const double cap_error = relative(filled_flux[b], truth_flux[b]);
    const double ghi_error = relative(r.ghi_filled[b], s.truth.ghi[b]);
    MESSAGE(name << ": disk radiance error " << 100 * disk_error << " %, saturated-cap flux error "
                 << 100 * cap_error << " %, GHI error " << 100 * ghi_error << " %");
    CHECK(std::abs(disk_error) < 0.03);  // issue 9: within 3 %
    CHECK(std::abs(cap_error) < 0.03);
    CHECK(std::abs(ghi_error) < 0.02);  // issue 9: within 2 %
    // The rendering conserves the model's beam: the disk lies wholly in filled pixels.
    CHECK(r.disk_direct_normal_rendered[b] ==
          doctest::Approx(r.disk_direct_normal_model[b]).epsilon(2e-3));
  }
  // The blind spots: the CIE sky near the zenith is smooth (quadratic fit), the grey ground
  // uniform (harmonic fill of a constant is that constant).
  double worst_sky = 0, worst_ground = 0;
  for (const std::size_t p : s.zenith)
    for (std::size_t b = 0; b < 3; ++b)
      worst_sky =
          std::max(worst_sky, std::abs(relative(s.map.plane(b)[p], s.truth.map.plane(b)[p])));
  for (const std::size_t p : s.nadir)
    for (std::size_t b = 0; b < 3; ++b)
      worst_ground =
          std::max(worst_ground, std::abs(relative(s.map.plane(b)[p], s.truth.map.plane(b)[p])));
  MESSAGE("zenith blind spot worst error " << 100 * worst_sky << " %, nadir " << 100 * worst_ground
                                           << " %");
  CHECK(worst_sky < 0.02);
  CHECK(worst_ground < 1e-4);
  CHECK(r.json.at("schema") == kFillReportSchema);
}

TEST_CASE("virtual rig, sun at 75 deg zenith: disk radiance within 3 %, GHI within 2 %") {
  Scenario s = scenario(15.0, true, 100.0);
  const FillReport r = fill_sky(s.map, fill_inputs(s.truth));
  check_finite_and_coded(s.map);
  for (std::size_t b = 0; b < 3; ++b) {
    const double disk_error = relative(r.disk_direct_normal_rendered[b], s.truth.direct_normal[b]);
    const double ghi_error = relative(r.ghi_filled[b], s.truth.ghi[b]);
    MESSAGE(s.truth.bands.bands[b].name << " at 75 deg: disk radiance error " << 100 * disk_error
                                        << " %, GHI error " << 100 * ghi_error << " %");
    CHECK(std::abs(disk_error) < 0.03);
    CHECK(std::abs(ghi_error) < 0.02);
  }
}

TEST_CASE("virtual rig, sun at 89 deg zenith: the cap below the horizon goes to the ground fill") {
  Scenario s = scenario(1.0, true, 250.0);
  const FillReport r = fill_sky(s.map, fill_inputs(s.truth));
  check_finite_and_coded(s.map);
  CHECK(r.stage("sun_disk").ran);
  CHECK(r.stage("aureole").ran);
  const sphere::LatLongGrid g(s.map.width(), s.map.height());
  std::size_t ground = 0;
  for (const std::size_t p : s.saturated) {
    const bool sky = g.elevation_rad(p / s.map.width()) > 0;
    CHECK(sphere::provenance_at(s.map, p) == (sky ? Provenance::sun_model : Provenance::filled));
    ground += sky ? 0U : 1U;
  }
  CHECK(ground > 0);
  for (std::size_t b = 0; b < 3; ++b) {
    const double disk_error = relative(r.disk_direct_normal_rendered[b], s.truth.direct_normal[b]);
    const double ghi_error = relative(r.ghi_filled[b], s.truth.ghi[b]);
    MESSAGE(s.truth.bands.bands[b].name << " at 89 deg: disk radiance error " << 100 * disk_error
                                        << " %, GHI error " << 100 * ghi_error << " %");
    // The beam is a tenth of a percent of the GHI here: the sky carries the closure.
    CHECK(std::abs(ghi_error) < 0.02);
    // The whole disk is rendered and conserves the model's beam, even 1 deg above the horizon.
    CHECK(r.disk_direct_normal_rendered[b] ==
          doctest::Approx(r.disk_direct_normal_model[b]).epsilon(2e-3));
    // Against the world the beam differs by design: the world applies the Kasten-Young air
    // mass (27 here) to ozone as well, SPECTRL2 its own ozone air mass (about 12, Bird &
    // Riordan eq. 2-10); with the Chappuis band's τ_O3 ≈ 0.03 (300 DU) that is a factor up
    // to exp(15 × 0.03) ≈ 1.6 in the red and green. Bounded here, stated in the doc's limits.
    CHECK(disk_error > 0.0);
    CHECK(disk_error < 0.6);
  }
}

TEST_CASE("virtual rig, sun below the horizon: no disk, a clear report, blind spots still filled") {
  Scenario s = scenario(-5.0, false);
  const FillReport r = fill_sky(s.map, fill_inputs(s.truth, false));
  check_finite_and_coded(s.map);
  CHECK_FALSE(r.stage("sun_disk").ran);
  CHECK(r.stage("sun_disk").reason.find("below the horizon") != std::string::npos);
  CHECK_FALSE(r.stage("aureole").ran);
  CHECK_FALSE(r.stage("turbidity").ran);
  CHECK(r.stage("blind_spots").ran);
  CHECK(r.sun_model_pixels == 0);
  CHECK_FALSE(r.turbidity_500nm.has_value());
  for (std::size_t b = 0; b < 3; ++b) {
    const double ghi_error = relative(r.ghi_filled[b], s.truth.ghi[b]);
    MESSAGE(s.truth.bands.bands[b].name << ", sun 5 deg below the horizon: GHI error "
                                        << 100 * ghi_error << " %");
    CHECK(std::abs(ghi_error) < 0.02);
  }
}

TEST_CASE("no saturation and nothing invalid: nothing is filled and the report says so") {
  TruthScene scene;
  scene.height = 64;
  const Truth t = make_truth(scene);
  image::RadianceImage map = t.map;
  const FillReport r = fill_sky(map, fill_inputs(t));
  CHECK_FALSE(r.stage("sun_disk").ran);
  CHECK(r.stage("sun_disk").reason.find("measured") != std::string::npos);
  CHECK_FALSE(r.stage("aureole").ran);
  CHECK_FALSE(r.stage("blind_spots").ran);
  CHECK(r.sun_model_pixels == 0);
  CHECK(r.filled_pixels == 0);
  for (std::size_t b = 0; b < 3; ++b)
    CHECK(map.plane(b) == t.map.plane(b));
  CHECK(map.extra_plane("provenance") == t.map.extra_plane("provenance"));
}

TEST_CASE("turbidity from the sky when the met data lack it: reported, finite, used for the disk") {
  Scenario s = scenario(45.0, true);
  const FillReport r = fill_sky(s.map, fill_inputs(s.truth, false));
  check_finite_and_coded(s.map);
  CHECK(r.stage("turbidity").ran);
  REQUIRE(r.turbidity_500nm.has_value());
  CHECK(r.turbidity_source == "estimated from the sky");
  CHECK(*r.turbidity_500nm >= 0.0);
  CHECK(*r.turbidity_500nm <= 1.5);
  const double truth_tau = 0.05 * std::pow(0.5, -1.3);
  MESSAGE("turbidity from the CIE sky: "
          << *r.turbidity_500nm << " (world's aerosol: " << truth_tau << "); disk error (g) "
          << 100 * relative(r.disk_direct_normal_rendered[1], s.truth.direct_normal[1]) << " %");
}

TEST_CASE("turbidity from a sky that encodes it (two-stream): disk within 3 %, GHI within 2 %") {
  // The world's sky from its own aerosol (delta-Eddington), the fill's estimate from
  // SPECTRL2's empirical diffuse: two different models of the same atmosphere. No sun
  // photometer, no albedo given (measured from the sphere's ground).
  const double truth_tau = 0.05 * std::pow(0.5, -1.3);
  struct Row {
    double elevation_deg, ghi_bound;
  };
  // Above 45° the issue's bounds hold; lower suns are the estimate's documented limit
  // (the two models' multiple scattering part ways as the air mass grows), guarded here.
  for (const Row row :
       {Row{75, 0.02}, Row{60, 0.02}, Row{45, 0.02}, Row{30, 0.03}, Row{15, 0.10}}) {
    CAPTURE(row.elevation_deg);
    Scenario s = scenario(row.elevation_deg, true, 180, sim::SkyScale::two_stream);
    const FillReport r = fill_sky(s.map, fill_inputs(s.truth, false));
    check_finite_and_coded(s.map);
    REQUIRE(r.turbidity_500nm.has_value());
    CHECK(r.turbidity_source == "estimated from the sky");
    CHECK(r.json["atmosphere"]["inputs"]["ground_albedo"]["source"].get<std::string>().find(
              "measured") == 0);
    std::string line;
    for (std::size_t b = 0; b < 3; ++b) {
      const double ghi = relative(r.ghi_filled[b], s.truth.ghi[b]);
      const double disk = relative(r.disk_direct_normal_rendered[b], s.truth.direct_normal[b]);
      CHECK(std::abs(ghi) < row.ghi_bound);
      if (row.elevation_deg >= 45)
        CHECK(std::abs(disk) < 0.03);
      line += " " + std::to_string(100 * ghi) + " (disk " + std::to_string(100 * disk) + ")";
    }
    if (row.elevation_deg >= 45)
      CHECK(*r.turbidity_500nm == doctest::Approx(truth_tau).epsilon(0.10));
    MESSAGE("two-stream sky, sun " << row.elevation_deg << " deg: tau " << *r.turbidity_500nm
                                   << " vs " << truth_tau << "; GHI error % (r g b)" << line);
  }
}

TEST_CASE("ground albedo: measured from the sphere's ground unless the met data give it") {
  Scenario s = scenario(45.0, true, 180, sim::SkyScale::two_stream);  // grey ground 0.2
  image::RadianceImage map = s.map;
  const FillReport measured = fill_sky(map, fill_inputs(s.truth, false));
  const auto& albedo = measured.json["atmosphere"]["inputs"]["ground_albedo"];
  CHECK(albedo["source"].get<std::string>().find("measured") == 0);
  for (const double a : albedo["per_band"].get<std::vector<double>>())
    CHECK(a == doctest::Approx(0.2).epsilon(0.02));  // the beam at the estimated τ: ~1 %
  FillInputs given = fill_inputs(s.truth, false);
  given.met.ground_albedo = 0.35;
  map = s.map;
  const FillReport met = fill_sky(map, given);
  CHECK(met.json["atmosphere"]["inputs"]["ground_albedo"]["source"] == "met");
  CHECK(met.json["atmosphere"]["inputs"]["ground_albedo"]["value"] == 0.35);
  // A ground too poorly seen: assumed, and the report says why.
  map = s.map;
  blank_cap(map, -30.0);  // 25 % of the ground's projected solid angle left
  const FillReport assumed = fill_sky(map, fill_inputs(s.truth, false));
  const auto& a = assumed.json["atmosphere"]["inputs"]["ground_albedo"];
  CHECK(a["value"] == 0.2);
  CHECK(a["source"].get<std::string>().find("assumed: the sphere's ground is 25 % seen") == 0);
}

TEST_CASE(
    "aureole fit impossible (a black ring): the sun region filled as a blind spot, disk on top") {
  Scenario s = scenario(45.0, true);
  const sphere::LatLongGrid g(s.map.width(), s.map.height());
  const Vec3 sun = normalized(s.truth.world.sun_direction_enu());
  for (std::size_t p = 0; p < g.pixel_count(); ++p) {
    const auto d = g.direction(p % g.width(), p / g.width());
    const double chi = std::acos(std::clamp(d[0] * sun.x + d[1] * sun.y + d[2] * sun.z, -1.0, 1.0));
    if (chi < 15.0 * 3.14159265358979 / 180 && !s.map.is_invalid(p))
      for (std::size_t b = 0; b < 3; ++b)
        s.map.plane(b)[p] = 0.0F;  // measured, but black
  }
  const FillReport r = fill_sky(s.map, fill_inputs(s.truth));
  check_finite_and_coded(s.map);
  CHECK_FALSE(r.stage("aureole").ran);
  CHECK(r.stage("aureole").reason.find("fit failed") != std::string::npos);
  CHECK(r.stage("sun_disk").ran);
  for (std::size_t b = 0; b < 3; ++b)
    CHECK(r.disk_direct_normal_rendered[b] ==
          doctest::Approx(r.disk_direct_normal_model[b]).epsilon(2e-3));
  for (const std::size_t p : s.saturated) {
    const Provenance prov = sphere::provenance_at(s.map, p);
    CHECK((prov == Provenance::sun_model || prov == Provenance::filled));
  }
}

TEST_CASE("disk rendering: conservation error against sub-pixels and run time") {
  // The rendered disk's ∫ L dΩ against the beam it stands for, as the sub-pixel count grows;
  // 512 x 256 (0.70 deg pixels, the disk's radius 0.27 deg). Error falls about as 1/S (the
  // disk's edge cuts sub-pixels); the automatic choice (64 here) must be below 2e-3.
  Scenario s = scenario(45.0, true);
  double previous = 1.0;
  for (const int sub : {4, 16, 64, 256}) {
    image::RadianceImage map = s.map;
    FillInputs in = fill_inputs(s.truth);
    in.options.disk_supersampling = sub;
    const auto start = std::chrono::steady_clock::now();
    const FillReport r = fill_sky(map, in);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double worst = 0;
    for (std::size_t b = 0; b < 3; ++b)
      worst = std::max(
          worst, std::abs(r.disk_direct_normal_rendered[b] / r.disk_direct_normal_model[b] - 1));
    MESSAGE("disk sub-pixels " << sub << "x" << sub << ": conservation error " << worst << ", fill "
                               << seconds << " s");
    if (sub >= 64)
      CHECK(worst < 2e-3);
    if (sub >= 16)
      CHECK(worst < previous * 1.5);  // no growth beyond sampling noise
    previous = worst;
  }
}

TEST_CASE("bad inputs: a band without a response, a map that is not a sphere map") {
  TruthScene scene;
  scene.height = 16;
  const Truth t = make_truth(scene);
  image::RadianceImage map = t.map;
  FillInputs in = fill_inputs(t);
  in.bands.pop_back();
  CHECK_THROWS_WITH_AS(fill_sky(map, in), doctest::Contains("has no spectral response"), rv::Error);
  image::RadianceImage plain(32, 16, map.bands());
  CHECK_THROWS_AS(fill_sky(plain, fill_inputs(t)), rv::Error);
  in = fill_inputs(t);
  in.sun.earth_sun_distance_au = 2.0;
  CHECK_THROWS_WITH_AS(fill_sky(map, in), doctest::Contains("Earth-Sun"), rv::Error);
}

}  // namespace
TEST_CASE(
    "band responses match the map's bands by name, else by the one name equal ignoring case") {
  Scenario s = scenario(45.0, true);
  FillInputs upper = fill_inputs(s.truth);
  for (auto& b : upper.bands)
    b.name = b.name == "r" ? "R" : b.name == "g" ? "G" : "B";  // a calibration's names
  image::RadianceImage map = s.map;
  const FillReport r = fill_sky(map, upper);
  CHECK(r.stage("sun_disk").ran);
  CHECK(r.json["closure"]["bands"].contains("r"));  // reported under the map's names
  // Two responses equal ignoring case and none exact: ambiguous, refused.
  FillInputs twice = fill_inputs(s.truth);
  twice.bands[0].name = "R";
  twice.bands.push_back(twice.bands[0]);
  twice.bands.back().name = "R ";
  twice.bands[1].name = "G";
  twice.bands.push_back(twice.bands[1]);
  twice.bands.back().name = "g ";
  map = s.map;
  CHECK_NOTHROW(fill_sky(map, twice));  // "R" matches "r" once ("R " is another name)
  twice.bands.back().name = "G";
  map = s.map;
  CHECK_THROWS_WITH_AS(fill_sky(map, twice), doctest::Contains("band 'g' has no spectral response"),
                       rv::Error);
}

TEST_CASE("a pyrheliometer scales the disk, and the beam the ground albedo is measured against") {
  Scenario s = scenario(45.0, true, 180, sim::SkyScale::two_stream);
  FillInputs in = fill_inputs(s.truth);  // a met turbidity
  image::RadianceImage first = s.map;
  const FillReport model = fill_sky(first, in);
  CHECK(model.json["atmosphere"]["beam_source"] == "model");
  const double broadband = model.json["atmosphere"]["direct_normal_broadband_w_m2"];
  in.met.pyrheliometer_dni_w_m2 = 1.1 * broadband;
  image::RadianceImage second = s.map;
  const FillReport read = fill_sky(second, in);
  CHECK(read.json["atmosphere"]["beam_source"] == "pyrheliometer");
  const auto a0 =
      model.json["atmosphere"]["inputs"]["ground_albedo"]["per_band"].get<std::vector<double>>();
  const auto a1 =
      read.json["atmosphere"]["inputs"]["ground_albedo"]["per_band"].get<std::vector<double>>();
  for (std::size_t b = 0; b < 3; ++b) {
    CAPTURE(b);
    // The disk carries the reading (float map: 1e-5).
    CHECK(read.disk_direct_normal_rendered[b] ==
          doctest::Approx(1.1 * model.disk_direct_normal_rendered[b]).epsilon(1e-5));
    // a = U / (D + B): with the beam 10 % stronger, a0 (D + B) / (D + 1.1 B).
    const double beam = model.direct_horizontal_model[b];
    const double diffuse = model.ghi_filled[b] - model.direct_horizontal_filled[b];
    CHECK(a1[b] ==
          doctest::Approx(a0[b] * (diffuse + beam) / (diffuse + 1.1 * beam)).epsilon(1e-3));
  }
}

}  // namespace rv::skyfill::test

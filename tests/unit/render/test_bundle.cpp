#include "test_bundle.hpp"

#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

#include "rv/core/atomic_file.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/render/environment_light.hpp"
#include "rv/sphere/sphere_map.hpp"

namespace rv::test {

void write_test_bundle(const std::filesystem::path& dir, const TestBundleOptions& o) {
  std::filesystem::create_directories(dir);
  const auto grid = sphere::LatLongGrid::with_height(o.height);
  const std::vector<std::string>& names = o.bands;
  std::vector<image::BandInfo> bands;
  for (const auto& n : names)
    bands.push_back({.name = n});
  image::RadianceImage map = sphere::make_sphere_map(grid, bands);
  for (std::size_t p = 0; p < grid.pixel_count(); ++p) {
    sphere::set_pixel(map, p, sphere::Provenance::measured);
    const bool sky = p / grid.width() < grid.height() / 2;
    for (const auto& n : names)
      map.plane(n)[p] = static_cast<float>(sky ? o.sky_radiance : o.ground_radiance);
  }
  const double deg = std::numbers::pi / 180.0;
  const double z = o.sun_zenith_deg * deg, a = o.sun_azimuth_deg * deg;
  const Vec3 sun_dir{std::sin(z) * std::sin(a), std::sin(z) * std::cos(a), std::cos(z)};
  nlohmann::json sun_bands = nlohmann::json::object();
  if (o.filled_sun) {
    // Paint the disk the way a sky fill does (its share of each pixel), so that taking it out
    // again leaves the sky.
    render::SunDisk disk{sun_dir, 0.2666 * deg, std::vector<double>(names.size(), -o.sun_radiance)};
    image::RadianceImage negative = map;
    for (const auto& n : names)
      for (auto& v : negative.plane(n))
        v = 0.0f;
    render::remove_sun_disk(negative, names, disk);  // adds the disk share: −(−L) · fraction
    for (const auto& n : names)
      for (std::size_t p = 0; p < grid.pixel_count(); ++p)
        map.plane(n)[p] += negative.plane(n)[p];
    for (const auto& n : names)
      sun_bands[n] = {{"mean_radiance", o.sun_radiance}};
  }
  image::write_exr(dir / "sky.exr", map);

  nlohmann::json j = {
      {"schema", "rv.bundle"},
      {"version", 1},
      {"time", {{"utc", "2026-06-21T10:00:00Z"}, {"source", "override"}}},
      {"place", {{"latitude_deg", 52.0}, {"longitude_deg", 5.0}, {"height_m", 10.0}}},
      {"sun", {{"zenith_deg", o.sun_zenith_deg}, {"azimuth_deg", o.sun_azimuth_deg}}},
      {"bands", nlohmann::json::array()},
      {"files", {{"sky", "sky.exr"}, {"at_range", nullptr}}}};
  for (std::size_t b = 0; b < names.size(); ++b) {
    const double c = o.band_centres_nm.at(b);
    const nlohmann::json response = {{"wavelength_nm", {c - 50.0, c - 49.0, c + 49.0, c + 50.0}},
                                     {"response", {0.0, 1.0, 1.0, 0.0}}};
    j["bands"].push_back(
        {{"name", names[b]}, {"unit", "W m-2 sr-1 nm-1"}, {"spectral_response", response}});
  }
  if (o.filled_sun)
    j["closure"] = {
        {"sky_fill", {{"sun", {{"angular_radius_deg", 0.2666}, {"bands", sun_bands}}}}}};
  if (o.at_range) {
    const std::size_t w = o.at_range_width, h = o.at_range_height;
    image::RadianceImage frame(w, h,
                               {{.name = "R"}, {.name = "G1"}, {.name = "G2"}, {.name = "B"}});
    // The camera's axes (as rv::composite::AtRangeView builds them) and its rays through the
    // image: focal length fx / 2 in image pixels, principal point at the centre.
    const double az = o.at_range_azimuth_deg * deg, dep = o.at_range_depression_deg * deg;
    const Vec3 forward{std::sin(az) * std::cos(dep), std::cos(az) * std::cos(dep), -std::sin(dep)};
    const Vec3 right = normalized(cross(forward, Vec3{0, 0, 1}));
    const Vec3 down = cross(forward, right);
    const double f = 0.5 * o.at_range_fx_photosites;
    for (std::size_t y = 0; y < h; ++y)
      for (std::size_t x = 0; x < w; ++x) {
        const Vec3 d = forward + right * ((double(x) + 0.5 - 0.5 * double(w)) / f) +
                       down * ((double(y) + 0.5 - 0.5 * double(h)) / f);
        const float v = static_cast<float>(d.z < 0 ? o.terrain_radiance : o.sky_radiance);
        for (std::size_t b = 0; b < 4; ++b)
          frame.plane(b)[y * w + x] = v;
      }
    image::write_exr(dir / "at-range.exr", frame);
    nlohmann::json cam{{"schema", "rv.camera/1"},
                       {"width_px", 2 * w},
                       {"height_px", 2 * h},
                       {"fx_px", o.at_range_fx_photosites},
                       {"fy_px", o.at_range_fx_photosites},
                       {"cx_px", double(w) - 0.5},
                       {"cy_px", double(h) - 0.5}};
    if (o.at_range_noise) {
      nlohmann::json bands_noise;
      for (const char* b : {"R", "G1", "G2", "B"})
        bands_noise[b] = {{"signal_dn_per_radiance", 40000.0},
                          {"shot_dn_per_e", 0.1},
                          {"read_variance_dn2", 1.0},
                          {"prnu_rel", 0.0}};
      cam["noise"] = {{"exposure_s", 0.01}, {"bands", bands_noise}};
    } else {
      cam["noise"] = nullptr;
    }
    write_file_atomically(dir / "at-range-camera.json", cam.dump(2));
    j["files"]["at_range"] = {{"image", "at-range.exr"}, {"camera", "at-range-camera.json"}};
  }
  write_file_atomically(dir / "bundle.json", j.dump(2));
}

}  // namespace rv::test

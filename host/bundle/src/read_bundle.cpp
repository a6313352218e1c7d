#include "rv/bundle/bundle_reader.hpp"

#include "rv/core/error.hpp"
#include "rv/core/json_reader.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/sphere/sphere_map.hpp"

namespace rv::bundle {
namespace {

namespace fs = std::filesystem;

// {wavelength_nm, response} of equal, non-zero length, finite, the wavelengths rising: what
// the renderer integrates a coating's reflectance against.
BandResponse band_response(const JsonReader& band) {
  const JsonReader r = band.object("spectral_response");
  BandResponse out{r.numbers("wavelength_nm"), r.numbers("response")};
  if (out.response.empty() || out.wavelength_nm.size() != out.response.size())
    band.bad("spectral_response",
             "{wavelength_nm: [...], response: [...]} of equal, non-zero length");
  for (std::size_t k = 1; k < out.wavelength_nm.size(); ++k)
    if (!(out.wavelength_nm[k] > out.wavelength_nm[k - 1]))
      r.bad("wavelength_nm", "rising wavelengths");
  return out;
}

// closure.sky_fill.sun (docs/formats/sky-fill-report.md): present with angular_radius_deg and
// bands when the fill painted the disk; then every band's mean_radiance must be there.
std::optional<FilledSunDisk> filled_sun_disk(const JsonReader& bundle,
                                             const std::vector<std::string>& bands) {
  const auto closure = bundle.optional_object("closure");
  const auto fill = closure ? closure->optional_object("sky_fill") : std::nullopt;
  const auto sun = fill ? fill->optional_object("sun") : std::nullopt;
  if (!sun || !sun->contains("angular_radius_deg") || !sun->contains("bands"))
    return std::nullopt;
  FilledSunDisk disk;
  disk.angular_radius_deg = sun->number("angular_radius_deg");
  if (!(disk.angular_radius_deg > 0))
    sun->bad("angular_radius_deg", "> 0");
  const JsonReader per_band = sun->object("bands");
  for (const auto& name : bands) {
    const JsonReader band = per_band.object(name);
    const double value = band.number("mean_radiance");
    if (value < 0)
      band.bad("mean_radiance", "a finite radiance >= 0");
    disk.mean_radiance.push_back(value);
  }
  return disk;
}

// closure.horizontal_irradiance[_sigma]: one value and one σ per band, both present or neither.
void horizontal_irradiance(const JsonReader& bundle, BundleSummary& s) {
  const auto closure = bundle.optional_object("closure");
  if (!closure || !closure->contains("horizontal_irradiance") ||
      !closure->contains("horizontal_irradiance_sigma"))
    return;
  const std::string expected =
      "one value and one sigma per band (" + std::to_string(s.bands.size()) + ")";
  if (!closure->json()["horizontal_irradiance"].is_array() ||
      closure->json()["horizontal_irradiance"].size() != s.bands.size())
    closure->bad("horizontal_irradiance", expected);
  s.horizontal_irradiance = closure->numbers("horizontal_irradiance", s.bands.size());
  s.horizontal_irradiance_sigma = closure->numbers("horizontal_irradiance_sigma", s.bands.size());
  for (std::size_t k = 0; k < s.bands.size(); ++k)
    if (s.horizontal_irradiance_sigma[k] < 0)
      closure->bad("horizontal_irradiance_sigma[" + std::to_string(k) + "]", "sigma >= 0");
}

}  // namespace

BundleSummary read_bundle(const fs::path& dir, image::RadianceImage* sky_map, SkyCheck check) {
  if (check == SkyCheck::header && sky_map != nullptr)
    throw Error("read_bundle: a header-only check hands back no sky map");
  const JsonReader j = JsonReader::parse_file(dir / "bundle.json", "bundle");
  j.expect_schema("schema", kBundleSchema);
  if (!j.contains("version") || !j.json()["version"].is_number_integer() ||
      j.json()["version"].get<int>() != kBundleSchemaVersion)
    j.fail("version", "unsupported bundle version", std::to_string(kBundleSchemaVersion),
           j.contains("version") ? json_for_message(j.json()["version"]) : "missing");
  BundleSummary s;
  s.dir = dir;
  s.utc = j.object("time").string("utc");
  const JsonReader place = j.object("place");
  s.latitude_deg = place.number("latitude_deg");
  s.longitude_deg = place.number("longitude_deg");
  s.height_m = place.number("height_m");
  const JsonReader sun = j.object("sun");
  s.sun_zenith_deg = sun.number("zenith_deg");
  s.sun_azimuth_deg = sun.number("azimuth_deg");
  const std::vector<JsonReader> bands = j.array("bands");
  if (bands.empty())
    j.bad("bands", "a non-empty array");
  for (const JsonReader& band : bands) {
    s.bands.push_back(band.string("name"));
    s.responses.push_back(band_response(band));
  }
  const JsonReader files = j.object("files");
  s.sky = dir / files.string("sky");
  image::RadianceImage map;
  std::vector<std::string> sky_bands;
  if (check == SkyCheck::pixels) {
    map = image::read_exr(s.sky);
    sphere::check_sphere_map(map, s.sky.string());
    sky_bands = map.band_names();
  } else {
    for (const auto& band : image::read_exr_header(s.sky).bands)
      sky_bands.push_back(band.name);
  }
  if (sky_bands != s.bands)
    throw Error(
        {.file = s.sky.string(), .field = "bands", .expected = "the bands bundle.json lists"},
        "sky map and bundle disagree");
  if (const auto at_range = files.optional_object("at_range")) {
    s.at_range = dir / at_range->string("image");
    s.at_range_camera = dir / at_range->string("camera");
    for (const fs::path& p : {s.at_range, s.at_range_camera})
      if (!fs::is_regular_file(p))
        throw Error(
            {.file = p.string(), .field = "files.at_range", .expected = "a file of the bundle"},
            "bundle file missing");
  }
  horizontal_irradiance(j, s);
  s.filled_sun = filled_sun_disk(j, s.bands);
  if (sky_map != nullptr)
    *sky_map = std::move(map);
  return s;
}

}  // namespace rv::bundle

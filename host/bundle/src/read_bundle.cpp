#include "rv/bundle/bundle.hpp"

#include <cmath>

#include "rv/core/error.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/image/sidecar.hpp"
#include "rv/sphere/sphere_map.hpp"

namespace rv::bundle {
namespace {

namespace fs = std::filesystem;

const nlohmann::json& member(const nlohmann::json& j, const std::string& key, const std::string& file,
                             const std::string& path, const char* expected) {
  if (!j.is_object() || !j.contains(key))
    throw Error({.file = file, .field = path + key, .expected = expected, .got = "missing"}, "incomplete bundle");
  return j[key];
}

double number(const nlohmann::json& j, const std::string& key, const std::string& file, const std::string& path) {
  const nlohmann::json& v = member(j, key, file, path, "a number");
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw Error({.file = file, .field = path + key, .expected = "a finite number", .got = v.dump()}, "bad bundle");
  return v.get<double>();
}

}  // namespace

BundleSummary read_bundle(const fs::path& dir, image::RadianceImage* sky_map, SkyCheck check) {
  if (check == SkyCheck::header && sky_map != nullptr)
    throw Error("read_bundle: a header-only check hands back no sky map");
  const fs::path file = dir / "bundle.json";
  const std::string name = file.string();
  const nlohmann::json j = image::read_json_file(file);
  if (!j.is_object() || j.value("schema", "") != kBundleSchema)
    throw Error({.file = name, .field = "schema", .expected = std::string("\"") + kBundleSchema + "\"",
                 .got = j.is_object() && j.contains("schema") ? j["schema"].dump() : "missing"},
                "not a bundle");
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() != kBundleSchemaVersion)
    throw Error({.file = name, .field = "version", .expected = std::to_string(kBundleSchemaVersion),
                 .got = j.contains("version") ? j["version"].dump() : "missing"},
                "unsupported bundle version");
  BundleSummary s;
  s.dir = dir;
  const nlohmann::json& time = member(j, "time", name, "", "the capture time");
  const nlohmann::json& utc = member(time, "utc", name, "time.", "an ISO 8601 UTC time");
  if (!utc.is_string())
    throw Error({.file = name, .field = "time.utc", .expected = "a string", .got = utc.dump()}, "bad bundle");
  s.utc = utc.get<std::string>();
  const nlohmann::json& place = member(j, "place", name, "", "the place");
  s.latitude_deg = number(place, "latitude_deg", name, "place.");
  s.longitude_deg = number(place, "longitude_deg", name, "place.");
  s.height_m = number(place, "height_m", name, "place.");
  const nlohmann::json& sun = member(j, "sun", name, "", "the sun");
  s.sun_zenith_deg = number(sun, "zenith_deg", name, "sun.");
  s.sun_azimuth_deg = number(sun, "azimuth_deg", name, "sun.");
  const nlohmann::json& bands = member(j, "bands", name, "", "the bands with their responses");
  if (!bands.is_array() || bands.empty())
    throw Error({.file = name, .field = "bands", .expected = "a non-empty array"}, "bad bundle");
  for (std::size_t k = 0; k < bands.size(); ++k) {
    const std::string path = "bands[" + std::to_string(k) + "].";
    const nlohmann::json& n = member(bands[k], "name", name, path, "a band name");
    const nlohmann::json& r = member(bands[k], "spectral_response", name, path, "the band's spectral response");
    if (!n.is_string() || !r.is_object() || !r.contains("wavelength_nm") || !r.contains("response") ||
        r["wavelength_nm"].size() != r["response"].size() || r["response"].empty())
      throw Error({.file = name, .field = path + "spectral_response",
                   .expected = "{wavelength_nm: [...], response: [...]} of equal, non-zero length"},
                  "bad bundle");
    s.bands.push_back(n.get<std::string>());
  }
  const nlohmann::json& files = member(j, "files", name, "", "the files");
  const nlohmann::json& sky = member(files, "sky", name, "files.", "sky.exr");
  if (!sky.is_string())
    throw Error({.file = name, .field = "files.sky", .expected = "a file name", .got = sky.dump()}, "bad bundle");
  s.sky = dir / sky.get<std::string>();
  image::RadianceImage map;
  std::vector<std::string> sky_bands;
  if (check == SkyCheck::pixels) {
    map = image::read_exr(s.sky);
    sphere::check_sphere_map(map, s.sky.string());
    sky_bands = map.band_names();
  } else {
    for (const auto& band : image::read_exr_header(s.sky).bands) sky_bands.push_back(band.name);
  }
  if (sky_bands != s.bands)
    throw Error({.file = s.sky.string(), .field = "bands", .expected = "the bands bundle.json lists"},
                "sky map and bundle disagree");
  if (files.contains("at_range") && files["at_range"].is_object()) {
    const nlohmann::json& a = files["at_range"];
    s.at_range = dir / a.value("image", "");
    s.at_range_camera = dir / a.value("camera", "");
    for (const fs::path& p : {s.at_range, s.at_range_camera})
      if (!fs::is_regular_file(p))
        throw Error({.file = p.string(), .field = "files.at_range", .expected = "a file of the bundle"},
                    "bundle file missing");
  }
  if (j.contains("closure") && j["closure"].is_object() &&
      j["closure"].contains("horizontal_irradiance") &&
      j["closure"].contains("horizontal_irradiance_sigma")) {
    const nlohmann::json& e = j["closure"]["horizontal_irradiance"];
    const nlohmann::json& u = j["closure"]["horizontal_irradiance_sigma"];
    if (!e.is_array() || !u.is_array() || e.size() != s.bands.size() || u.size() != s.bands.size())
      throw Error(
          {.file = name,
           .field = "closure.horizontal_irradiance",
           .expected = "one value and one sigma per band (" + std::to_string(s.bands.size()) + ")"},
          "bad bundle");
    for (std::size_t k = 0; k < s.bands.size(); ++k) {
      if (!e[k].is_number() || !u[k].is_number() || !std::isfinite(e[k].get<double>()) ||
          !std::isfinite(u[k].get<double>()) || u[k].get<double>() < 0)
        throw Error({.file = name,
                     .field = "closure.horizontal_irradiance[" + std::to_string(k) + "]",
                     .expected = "finite numbers, sigma >= 0"},
                    "bad bundle");
      s.horizontal_irradiance.push_back(e[k].get<double>());
      s.horizontal_irradiance_sigma.push_back(u[k].get<double>());
    }
  }
  if (sky_map != nullptr) *sky_map = std::move(map);
  return s;
}

}  // namespace rv::bundle

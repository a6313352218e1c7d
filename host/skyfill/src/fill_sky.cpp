// fill_sky: the order of the stages (docs/reference/sky-fill.md, "Order"):
//   1. what is fillable (saturated or invalid) and the sun's region (fillable sky pixels
//      connected to the disk, within aureole_max_deg);
//   2. the aureole fitted on the ring of measured pixels just outside that region;
//   3. blind spots (every other fillable pixel) filled from their surroundings;
//   4. the sun region's sky filled with the aureole law;
//   5. the turbidity (met, else estimated from the now hole-free sky's diffuse irradiance);
//   6. the disk rendered from SPECTRL2's direct beam and added in the sun region;
//   7. closure.
#include "rv/skyfill/fill_sky.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <numbers>
#include <string>

#include "closure.hpp"
#include "fill_pass.hpp"
#include "rv/atmosphere/spectrl2.hpp"
#include "rv/core/angles.hpp"
#include "rv/core/civil_calendar.hpp"
#include "rv/core/error.hpp"
#include "rv/skyfill/aureole.hpp"
#include "rv/skyfill/blind_spot.hpp"
#include "rv/skyfill/sun_disk.hpp"
#include "rv/sphere/sphere_map.hpp"
#include "rv/sun/solar_position.hpp"
#include "sun_region.hpp"
#include "sun_render.hpp"

namespace rv::skyfill {
namespace {

std::vector<spectral::Band> bands_in_map_order(const image::RadianceImage& map,
                                               const std::vector<spectral::Band>& given) {
  // A band matches by name, else by the one name equal ignoring case (the catalogue's r, g, b
  // are a calibration's R, G, B); the response then takes the map's name.
  const auto lower = [](std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
  };
  std::vector<spectral::Band> out;
  for (const auto& b : map.bands()) {
    auto it = std::find_if(given.begin(), given.end(),
                           [&](const spectral::Band& g) { return g.name == b.name; });
    if (it == given.end() &&
        std::count_if(given.begin(), given.end(),
                      [&](const spectral::Band& g) { return lower(g.name) == lower(b.name); }) == 1)
      it = std::find_if(given.begin(), given.end(),
                        [&](const spectral::Band& g) { return lower(g.name) == lower(b.name); });
    if (it == given.end()) {
      std::string names;
      for (const auto& g : given)
        names += (names.empty() ? "" : ", ") + g.name;
      throw Error({.field = "bands." + b.name,
                   .expected = "a spectral response for every band of the map",
                   .got = names.empty() ? "no responses" : "responses for " + names},
                  "band '" + b.name + "' has no spectral response");
    }
    out.push_back(*it);
    out.back().name = b.name;
  }
  return out;
}

void check_inputs(const FillInputs& in) {
  const Vec3& d = in.sun.direction_enu;
  const double length = norm(d);
  if (!std::isfinite(length) || !(length > 0.0))
    throw Error({.field = "sun.direction_enu", .expected = "a finite, non-zero direction"},
                "bad sun direction");
  if (!std::isfinite(in.sun.apparent_zenith_deg) || in.sun.apparent_zenith_deg < 0 ||
      in.sun.apparent_zenith_deg > 180)
    throw Error({.field = "sun.apparent_zenith_deg",
                 .expected = "0 ... 180",
                 .got = std::to_string(in.sun.apparent_zenith_deg)},
                "bad sun zenith");
  if (!(in.sun.earth_sun_distance_au > 0.95 && in.sun.earth_sun_distance_au < 1.05))
    throw Error({.field = "sun.earth_sun_distance_au",
                 .expected = "0.95 ... 1.05 AU",
                 .got = std::to_string(in.sun.earth_sun_distance_au)},
                "bad Earth-Sun distance");
  const FillOptions& o = in.options;
  if (!(o.aureole_max_deg > 0 && o.aureole_max_deg <= 45) || !(o.aureole_ring_width_deg > 0) ||
      o.aureole_supersampling < 1 || o.disk_min_supersampling < 1 || o.disk_supersampling < 0 ||
      !(o.blind_spot_ring_deg > 0))
    throw Error({.field = "options",
                 .expected = "aureole_max_deg in (0, 45], positive widths and supersampling"},
                "bad fill options");
}

}  // namespace

const StageReport& FillReport::stage(const std::string& name) const {
  for (const auto& s : stages)
    if (s.stage == name)
      return s;
  throw Error({.field = "stages", .expected = "a stage named '" + name + "'"},
              "no such stage in the fill report");
}

SunGeometry sun_geometry(const sun::CivilTime& time, double latitude_deg, double longitude_deg,
                         double elevation_m, const MetInputs& met) {
  sun::SolarPositionInput in =
      sun::solar_position_input(time, latitude_deg, longitude_deg, elevation_m);
  if (met.pressure_hpa)
    in.pressure_hpa = *met.pressure_hpa;
  if (met.temperature_c)
    in.temperature_c = *met.temperature_c;
  const sun::SolarPosition p = sun::solar_position(in);
  SunGeometry g;
  g.direction_enu = sun::sun_direction_enu(p);
  g.apparent_zenith_deg = p.zenith_deg;
  g.earth_sun_distance_au = p.earth_sun_distance_au;
  // Day of year of the local date (SPECTRL2 uses it only for the Earth–Sun distance).
  g.day_of_year = static_cast<int>(days_from_civil(time.year, time.month, time.day) -
                                   days_from_civil(time.year, 1, 1) + 1);
  return g;
}

namespace detail {

FillPass::FillPass(image::RadianceImage& map, const FillInputs& inputs)
    : start_(std::chrono::steady_clock::now()),
      map_(map),
      inputs_(inputs),
      grid_(sphere::check_sphere_map(map, "sphere map")) {
  check_inputs(inputs);
  bands_ = bands_in_map_order(map, inputs.bands);
  report_.json = {{"schema", kFillReportSchema}};
}

void FillPass::stage(std::string name, bool ran, std::string reason, std::size_t pixels) {
  report_.stages.push_back({std::move(name), ran, std::move(reason), pixels});
}

// Stage 1: what is fillable (saturated or invalid), and the sun's region.
void FillPass::classify_pixels() {
  image::RadianceImage& map = map_;
  const FillInputs& inputs = inputs_;
  const sphere::LatLongGrid& grid = grid_;
  const FillOptions& opt = inputs_.options;
  nlohmann::json& j = report_.json;
  auto& fillable = state_.fillable;
  auto& known = state_.known;
  auto& sun = state_.sun;
  auto& radius = state_.radius;
  auto& sun_up = state_.sun_up;
  auto& region = state_.region;
  auto& no_sun_reason = state_.no_sun_reason;
  auto& sun_fill = state_.sun_fill;
  auto& in_sun_region = state_.in_sun_region;
  fillable.assign(grid.pixel_count(), 0);
  known.assign(grid.pixel_count(), 0);
  std::size_t fillable_count = 0, saturated_count = 0;
  for (std::size_t p = 0; p < grid.pixel_count(); ++p) {
    const bool invalid = sphere::provenance_at(map, p) == sphere::Provenance::invalid;
    fillable[p] = invalid || map.is_saturated(p) ? 1 : 0;
    known[p] = fillable[p] ? 0 : 1;
    fillable_count += fillable[p];
    saturated_count += map.is_saturated(p) ? 1U : 0U;
  }
  sun = normalized(inputs.sun.direction_enu);
  radius = sun::sun_angular_radius_deg(inputs.sun.earth_sun_distance_au) * kRadiansPerDegree;
  sun_up = inputs.sun.apparent_zenith_deg < 90.0;
  if (!sun_up) {
    no_sun_reason = "the sun is below the horizon (apparent zenith " +
                    std::to_string(inputs.sun.apparent_zenith_deg) + " deg): no disk or aureole";
  } else {
    region = find_sun_region(grid, fillable, sun, radius, opt.aureole_max_deg * kRadiansPerDegree);
    if (region.disk_pixels_fillable == 0)
      no_sun_reason = region.disk_pixels == 0
                          ? "the sun's disk falls on no sky pixel"
                          : "the sun's pixels are measured (or already filled), none saturated or "
                            "invalid: nothing to fill";
  }
  sun_fill = no_sun_reason.empty();
  in_sun_region.assign(grid.pixel_count(), 0);
  for (const std::size_t p : region.pixels)
    in_sun_region[p] = 1;
  j["pixels"] = {
      {"total", grid.pixel_count()}, {"fillable", fillable_count}, {"saturated", saturated_count}};
}

// Stage 2: the aureole's power law fitted on the ring just outside the sun's region.
void FillPass::fit_aureole_ring() {
  image::RadianceImage& map = map_;
  const sphere::LatLongGrid& grid = grid_;
  const FillOptions& opt = inputs_.options;
  const std::size_t w = grid_.width(), nb = map_.band_count();
  auto& sun_fill = state_.sun_fill;
  auto& region = state_.region;
  auto& radius = state_.radius;
  auto& known = state_.known;
  auto& sun = state_.sun;
  auto& aureole = state_.aureole;
  auto& aureole_json = state_.aureole_json;
  auto& aureole_failure = state_.aureole_failure;
  if (sun_fill) {
    const double pixel = std::numbers::pi / static_cast<double>(grid.height());
    const double inner = std::max(region.edge_rad, radius);
    const double outer =
        inner + std::max(opt.aureole_ring_width_deg * kRadiansPerDegree, 3.0 * pixel);
    std::vector<AureoleSample> samples;
    for (std::size_t p = 0; p < grid.pixel_count(); ++p) {
      if (!known[p] || !is_sky_row(grid, p / w))
        continue;
      const double chi = angle_between(pixel_direction(grid, p % w, p / w), sun);
      if (chi <= inner || chi > outer)
        continue;
      AureoleSample s{chi, {}};
      bool positive = true;
      for (std::size_t b = 0; b < nb; ++b) {
        s.radiance.push_back(map.plane(b)[p]);
        positive = positive && map.plane(b)[p] > 0.0F;
      }
      if (positive)
        samples.push_back(std::move(s));
    }
    aureole_json = {{"law", "power law in scattering angle, L = A (chi / 1 deg)^-n"},
                    {"ring_inner_deg", inner / kRadiansPerDegree},
                    {"ring_outer_deg", outer / kRadiansPerDegree},
                    {"ring_pixels", samples.size()}};
    try {
      aureole.emplace(samples, radius);
      nlohmann::json per_band = nlohmann::json::object();
      for (std::size_t b = 0; b < nb; ++b) {
        const auto& f = aureole->bands()[b];
        per_band[map.bands()[b].name] = {{"amplitude_at_1deg", f.amplitude},
                                         {"exponent", f.exponent},
                                         {"rms_log_residual", f.rms_log},
                                         {"max_abs_log_residual", f.max_abs_log}};
      }
      aureole_json["bands"] = per_band;
    } catch (const Error& e) {
      aureole_failure = e.description();
    }
  }
}

// Stage 3: every other fillable pixel filled from its surroundings.
void FillPass::fill_blind_spots() {
  image::RadianceImage& map = map_;
  const sphere::LatLongGrid& grid = grid_;
  const FillOptions& opt = inputs_.options;
  FillReport& report = report_;
  nlohmann::json& j = report_.json;
  auto& fillable = state_.fillable;
  auto& in_sun_region = state_.in_sun_region;
  auto& sun_fill = state_.sun_fill;
  auto& aureole = state_.aureole;
  auto& region = state_.region;
  auto& known = state_.known;
  {
    std::vector<std::uint8_t> blind(grid.pixel_count(), 0);
    for (std::size_t p = 0; p < grid.pixel_count(); ++p)
      blind[p] = fillable[p] && !in_sun_region[p] ? 1 : 0;
    auto regions = connected_regions(grid, blind);
    // The aureole's sky, when its fit failed, is filled like a blind spot (the disk goes on top).
    if (sun_fill && !aureole)
      regions.push_back(region.pixels);
    nlohmann::json list = nlohmann::json::array();
    std::size_t filled = 0, left = 0;
    BlindSpotOptions bopt;
    bopt.ring_width_deg = opt.blind_spot_ring_deg;
    for (const auto& r : regions) {
      const BlindSpotFill f = fill_blind_spot(map, grid, r, known, bopt);
      (f.filled ? filled : left) += f.pixels;
      list.push_back({{"side", f.sky ? "sky" : "ground"},
                      {"method", f.method},
                      {"note", f.note},
                      {"pixels", f.pixels},
                      {"solid_angle_sr", f.solid_angle_sr},
                      {"centre_azimuth_deg", f.centre_azimuth_deg},
                      {"centre_elevation_deg", f.centre_elevation_deg},
                      {"radius_deg", f.radius_deg},
                      {"ring_pixels", f.ring_pixels},
                      {"ring_rms", f.ring_rms},
                      {"filled", f.filled}});
    }
    j["blind_spots"] = list;
    report.filled_pixels = filled;
    report.left_invalid_pixels = left;
    if (regions.empty())
      stage("blind_spots", false, "nothing invalid or saturated away from the sun");
    else
      stage("blind_spots", true,
            std::to_string(regions.size()) + " region(s) filled from their surroundings" +
                (left > 0 ? "; " + std::to_string(left) + " pixel(s) left invalid (see blind_spots)"
                          : ""),
            filled);
  }
}

// Stage 4: the sun region's sky filled with the aureole law.
void FillPass::fill_sun_region_sky() {
  image::RadianceImage& map = map_;
  const sphere::LatLongGrid& grid = grid_;
  const FillOptions& opt = inputs_.options;
  nlohmann::json& j = report_.json;
  auto& disk_s = state_.disk_s;
  auto& sun_fill = state_.sun_fill;
  auto& aureole = state_.aureole;
  auto& region = state_.region;
  auto& sun = state_.sun;
  auto& radius = state_.radius;
  auto& aureole_json = state_.aureole_json;
  auto& no_sun_reason = state_.no_sun_reason;
  auto& aureole_failure = state_.aureole_failure;
  disk_s = opt.disk_supersampling > 0
               ? opt.disk_supersampling
               : disk_supersampling(grid, radius, opt.disk_min_supersampling);
  if (sun_fill && aureole) {
    render_aureole(map, grid, region, sun, *aureole, disk_s, opt.aureole_supersampling);
    aureole_json["filled_pixels"] = region.pixels.size();
    stage("aureole", true,
          "fitted on " + std::to_string(aureole->sample_count()) +
              " ring pixels, extrapolated into " + std::to_string(region.pixels.size()) +
              " pixel(s)" +
              (region.reaches_limit
                   ? "; the saturated region extends beyond aureole_max_deg (rest: blind-spot fill)"
                   : ""),
          region.pixels.size());
  } else if (sun_fill) {
    stage("aureole", false,
          "fit failed (" + aureole_failure + "): the sun region's sky was filled as a blind spot",
          0);
  } else {
    stage("aureole", false, no_sun_reason);
  }
  j["aureole"] = aureole_json;
}

}  // namespace detail

FillReport fill_sky(image::RadianceImage& map, const FillInputs& inputs) {
  detail::FillPass pass(map, inputs);
  pass.classify_pixels();
  pass.fit_aureole_ring();
  pass.fill_blind_spots();
  pass.fill_sun_region_sky();
  pass.ground_albedo_and_turbidity();
  pass.render_sun_disk();
  pass.check_closure();
  return pass.take_report();
}

}  // namespace rv::skyfill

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
#include "rv/atmosphere/spectrl2.hpp"
#include "rv/core/angles.hpp"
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

// ∫ L sin e dΩ over the sky's valid, unsaturated pixels, per band.
std::vector<double> sky_horizontal_irradiance(const image::RadianceImage& map,
                                              const sphere::LatLongGrid& grid) {
  std::vector<double> out(map.band_count(), 0.0);
  for (std::size_t y = 0; y < grid.height(); ++y) {
    const double projected = grid.horizontal_projected_solid_angle_sr(y);
    if (projected == 0.0)
      continue;
    for (std::size_t x = 0; x < grid.width(); ++x) {
      const std::size_t p = y * grid.width() + x;
      if (map.is_invalid(p) || map.is_saturated(p))
        continue;
      for (std::size_t b = 0; b < map.band_count(); ++b)
        out[b] += static_cast<double>(map.plane(b)[p]) * projected;
    }
  }
  return out;
}

// ∫ L |sin e| dΩ over the measured or filled ground (the irradiance it sends up a horizontal
// plane), per band, and the share of the lower hemisphere's projected solid angle (π) that
// was measured (not filled). Rows straddling the horizon count their part below it.
struct GroundExitance {
  std::vector<double> irradiance;
  double covered_fraction = 0;
};
GroundExitance ground_upward_irradiance(const image::RadianceImage& map,
                                        const sphere::LatLongGrid& grid) {
  GroundExitance out{std::vector<double>(map.band_count(), 0.0), 0.0};
  const double width = static_cast<double>(grid.width());
  for (std::size_t y = 0; y < grid.height(); ++y) {
    const double bottom = grid.elevation_bottom_rad(y);
    if (bottom >= 0.0)
      continue;
    const double top = std::min(grid.elevation_top_rad(y), 0.0);
    const double projected =
        std::numbers::pi / width * (std::pow(std::sin(bottom), 2) - std::pow(std::sin(top), 2));
    for (std::size_t x = 0; x < grid.width(); ++x) {
      const std::size_t p = y * grid.width() + x;
      if (map.is_invalid(p) || map.is_saturated(p))
        continue;
      if (sphere::provenance_at(map, p) == sphere::Provenance::measured)
        out.covered_fraction += projected / std::numbers::pi;
      for (std::size_t b = 0; b < map.band_count(); ++b)
        out.irradiance[b] += static_cast<double>(map.plane(b)[p]) * projected;
    }
  }
  return out;
}

// The ground must be this well seen (measured share of the lower hemisphere's projected
// solid angle) for its albedo to be measured rather than assumed. The lower mirror's mount
// hides the nadir cap below about −70° (12 % of it).
constexpr double kAlbedoMinGroundCoverage = 0.75;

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
  static constexpr int kCumulative[12] = {0, 31, 59, 90, 120, 151, 181, 212, 243, 273, 304, 334};
  const bool leap = (time.year % 4 == 0 && time.year % 100 != 0) || time.year % 400 == 0;
  g.day_of_year = kCumulative[time.month - 1] + time.day + (leap && time.month > 2 ? 1 : 0);
  return g;
}

FillReport fill_sky(image::RadianceImage& map, const FillInputs& inputs) {
  const auto start = std::chrono::steady_clock::now();
  const sphere::LatLongGrid grid = sphere::check_sphere_map(map, "sphere map");
  check_inputs(inputs);
  const std::vector<spectral::Band> bands = bands_in_map_order(map, inputs.bands);
  const FillOptions& opt = inputs.options;
  const std::size_t w = grid.width(), nb = map.band_count();
  FillReport report;
  nlohmann::json& j = report.json;
  j = {{"schema", kFillReportSchema}};
  const auto stage = [&](std::string name, bool ran, std::string reason, std::size_t pixels = 0) {
    report.stages.push_back({std::move(name), ran, std::move(reason), pixels});
  };

  // --- 1. fillable pixels and the sun's region -------------------------------------------
  std::vector<std::uint8_t> fillable(grid.pixel_count()), known(grid.pixel_count());
  std::size_t fillable_count = 0, saturated_count = 0;
  for (std::size_t p = 0; p < grid.pixel_count(); ++p) {
    const bool invalid = sphere::provenance_at(map, p) == sphere::Provenance::invalid;
    fillable[p] = invalid || map.is_saturated(p) ? 1 : 0;
    known[p] = fillable[p] ? 0 : 1;
    fillable_count += fillable[p];
    saturated_count += map.is_saturated(p) ? 1U : 0U;
  }
  const Vec3 sun = normalized(inputs.sun.direction_enu);
  const double radius =
      sun::sun_angular_radius_deg(inputs.sun.earth_sun_distance_au) * kRadiansPerDegree;
  const bool sun_up = inputs.sun.apparent_zenith_deg < 90.0;
  detail::SunRegion region;
  std::string no_sun_reason;
  if (!sun_up) {
    no_sun_reason = "the sun is below the horizon (apparent zenith " +
                    std::to_string(inputs.sun.apparent_zenith_deg) + " deg): no disk or aureole";
  } else {
    region = detail::find_sun_region(grid, fillable, sun, radius,
                                     opt.aureole_max_deg * kRadiansPerDegree);
    if (region.disk_pixels_fillable == 0)
      no_sun_reason = region.disk_pixels == 0
                          ? "the sun's disk falls on no sky pixel"
                          : "the sun's pixels are measured (or already filled), none saturated or "
                            "invalid: nothing to fill";
  }
  const bool sun_fill = no_sun_reason.empty();
  std::vector<std::uint8_t> in_sun_region(grid.pixel_count(), 0);
  for (const std::size_t p : region.pixels)
    in_sun_region[p] = 1;
  j["pixels"] = {
      {"total", grid.pixel_count()}, {"fillable", fillable_count}, {"saturated", saturated_count}};

  // --- 2. aureole fit on the ring ---------------------------------------------------------
  std::optional<AureoleFit> aureole;
  nlohmann::json aureole_json = nullptr;
  std::string aureole_failure;
  if (sun_fill) {
    const double pixel = std::numbers::pi / static_cast<double>(grid.height());
    const double inner = std::max(region.edge_rad, radius);
    const double outer =
        inner + std::max(opt.aureole_ring_width_deg * kRadiansPerDegree, 3.0 * pixel);
    std::vector<AureoleSample> samples;
    for (std::size_t p = 0; p < grid.pixel_count(); ++p) {
      if (!known[p] || !is_sky_row(grid, p / w))
        continue;
      const double chi = detail::angle_between(detail::pixel_direction(grid, p % w, p / w), sun);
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

  // --- 3. blind spots ---------------------------------------------------------------------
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

  // --- 4. the aureole in the sun's region -------------------------------------------------
  const int disk_s = opt.disk_supersampling > 0
                         ? opt.disk_supersampling
                         : detail::disk_supersampling(grid, radius, opt.disk_min_supersampling);
  if (sun_fill && aureole) {
    detail::render_aureole(map, grid, region, sun, *aureole, disk_s, opt.aureole_supersampling);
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

  // --- 5. ground albedo and turbidity -----------------------------------------------------
  // The albedo (SPECTRL2's ground–sky reflection) is the met's, else the sphere's own ground:
  // per band, its upward irradiance over the downward one (the measured sky plus the model's
  // beam at the current turbidity, so it is refined with the turbidity below).
  nlohmann::json sources = nlohmann::json::object();
  MetInputs met = inputs.met;
  const GroundExitance ground = ground_upward_irradiance(map, grid);
  const bool albedo_measured =
      !met.ground_albedo && ground.covered_fraction >= kAlbedoMinGroundCoverage;
  const std::vector<double> sky_diffuse_measured = sky_horizontal_irradiance(map, grid);
  std::vector<double> band_albedo;
  const auto measure_albedo = [&](double turbidity) {
    std::vector<double> beam(nb, 0.0);
    if (sun_up) {
      nlohmann::json ignored = nlohmann::json::object();
      MetInputs m = met;
      m.ground_albedo = kAssumedGroundAlbedo;  // the beam does not depend on it
      const atmosphere::Spectrl2Spectra sp = atmosphere::spectrl2(
          spectrl2_input(m, inputs.sun.apparent_zenith_deg, inputs.sun.day_of_year,
                         inputs.site_elevation_m, turbidity, ignored));
      const spectral::Spectrum dni = atmosphere::spectrl2_spectrum(sp, sp.direct_normal, "dn");
      // With a pyrheliometer the beam is its reading in the model's spectral shape (stage 6).
      const double integral = dni.integral();
      const double scale = met.pyrheliometer_dni_w_m2 && integral > 0
                               ? std::max(*met.pyrheliometer_dni_w_m2, 0.0) / integral
                               : 1.0;
      beam = band_averages(dni, bands);
      for (double& v : beam)
        v *= scale * std::cos(inputs.sun.apparent_zenith_deg * kRadiansPerDegree);
    }
    band_albedo.assign(nb, 0.0);
    double mean = 0;
    for (std::size_t b = 0; b < nb; ++b) {
      const double down = sky_diffuse_measured[b] + beam[b];
      band_albedo[b] = down > 0 ? std::clamp(ground.irradiance[b] / down, 0.0, 1.0) : 0.0;
      mean += band_albedo[b] / static_cast<double>(nb);
    }
    met.ground_albedo = mean;
    sources["ground_albedo"] = {{"value", mean},
                                {"per_band", band_albedo},
                                {"source", "measured: the sphere's ground over its sky"}};
  };
  if (albedo_measured) {
    measure_albedo(inputs.met.aerosol_turbidity_500nm.value_or(opt.fallback_turbidity_500nm));
  } else if (!met.ground_albedo) {
    sources["ground_albedo"] = {
        {"value", kAssumedGroundAlbedo},
        {"source", "assumed: the sphere's ground is " +
                       std::to_string(static_cast<int>(100 * ground.covered_fraction)) +
                       " % seen (needs " +
                       std::to_string(static_cast<int>(100 * kAlbedoMinGroundCoverage)) + " %)"}};
  }

  double tau = opt.fallback_turbidity_500nm, tau_sigma = 0;
  nlohmann::json turbidity_json = nullptr;
  if (inputs.met.aerosol_turbidity_500nm) {
    tau = *inputs.met.aerosol_turbidity_500nm;
    tau_sigma = opt.met_turbidity_sigma;
    report.turbidity_source = "met";
    stage("turbidity", false, "given by the met data");
  } else if (sun_up) {
    try {
      const std::vector<double>& measured = sky_diffuse_measured;
      const auto estimate = [&] {
        nlohmann::json ignored = sources;
        const atmosphere::Spectrl2Input base =
            spectrl2_input(met, inputs.sun.apparent_zenith_deg, inputs.sun.day_of_year,
                           inputs.site_elevation_m, tau, ignored);
        return estimate_turbidity_from_diffuse(
            base, bands, measured, opt.diffuse_model_relative_uncertainty,
            albedo_measured ? band_albedo : std::vector<double>{});
      };
      TurbidityEstimate e = estimate();
      // The albedo's beam used the fallback turbidity: measure it again with the estimate
      // and re-estimate, twice (the albedo moves with the beam's share of the downward light,
      // τ with the albedo's small share of the diffuse: a weak coupling).
      for (int round = 0; albedo_measured && round < 2; ++round) {
        measure_albedo(e.turbidity_500nm);
        e = estimate();
      }
      tau = e.turbidity_500nm;
      tau_sigma = e.sigma;
      report.turbidity_source = "estimated from the sky";
      turbidity_json = {
          {"method", "SPECTRL2 diffuse horizontal band irradiance matched to the measured sky's"},
          {"turbidity_500nm", e.turbidity_500nm},
          {"sigma", e.sigma},
          {"rms_log_residual", e.rms_log_residual},
          {"at_search_bound", e.at_bound},
          {"measured_diffuse", e.measured_diffuse},
          {"model_diffuse", e.model_diffuse},
          {"evaluations", e.evaluations}};
      stage("turbidity", true,
            "estimated from the sky's diffuse irradiance" +
                std::string(e.at_bound ? " (at a search bound: the model does not fit the sky)"
                                       : ""));
    } catch (const Error& e) {
      tau_sigma = 0.5 * tau;
      report.turbidity_source = "fallback";
      stage("turbidity", false,
            "could not be estimated (" + e.description() + "): fallback value used");
    }
  } else {
    report.turbidity_source = "";
    stage("turbidity", false, "the sun is below the horizon: no direct beam to model");
  }
  report.turbidity_500nm = sun_up ? std::optional<double>(tau) : std::nullopt;

  // --- 6. the disk ------------------------------------------------------------------------
  nlohmann::json sun_json = {
      {"direction_enu", {sun.x, sun.y, sun.z}},
      {"apparent_zenith_deg", inputs.sun.apparent_zenith_deg},
      {"earth_sun_distance_au", inputs.sun.earth_sun_distance_au},
      {"angular_radius_deg", radius / kRadiansPerDegree},
      {"solid_angle_sr", disk_solid_angle_sr(radius)},
      {"limb_darkening", "Hestroffer & Magnan (1998), I(mu)/I(1) = mu^alpha(lambda)"}};
  std::vector<double> model_dni(nb, 0.0), model_diffuse(nb, 0.0), model_ghi(nb, 0.0);
  std::vector<double> dni_relative(nb, 0.0);
  nlohmann::json atmosphere_json = nullptr;
  std::optional<spectral::Spectrum> dni_used;
  if (sun_up) {
    const atmosphere::Spectrl2Input in =
        spectrl2_input(met, inputs.sun.apparent_zenith_deg, inputs.sun.day_of_year,
                       inputs.site_elevation_m, tau, sources);
    const atmosphere::Spectrl2Spectra s = atmosphere::spectrl2(in);
    spectral::Spectrum dni = atmosphere::spectrl2_spectrum(s, s.direct_normal, "direct_normal");
    const spectral::Spectrum diffuse =
        atmosphere::spectrl2_spectrum(s, s.diffuse_horizontal, "diffuse_horizontal");
    double beam_scale = 1.0, beam_relative = 0.0;
    if (inputs.met.pyrheliometer_dni_w_m2) {
      beam_scale = *inputs.met.pyrheliometer_dni_w_m2 / dni.integral();
      if (!std::isfinite(beam_scale) || beam_scale < 0)
        throw Error(
            {.field = "pyrheliometer_dni_w_m2", .expected = "a reading >= 0 with a model beam > 0"},
            "cannot scale the direct beam");
      dni = dni.scaled(beam_scale, "W m-2 nm-1");
      beam_relative = opt.pyrheliometer_relative_uncertainty;
    }
    model_dni = band_averages(dni, bands);
    dni_used = dni;
    model_diffuse = band_averages(diffuse, bands);
    const double cos_zenith = std::cos(inputs.sun.apparent_zenith_deg * kRadiansPerDegree);
    for (std::size_t b = 0; b < nb; ++b)
      model_ghi[b] = model_dni[b] * cos_zenith + model_diffuse[b];
    if (!inputs.met.pyrheliometer_dni_w_m2) {
      // The turbidity's uncertainty carried through the model's beam.
      atmosphere::Spectrl2Input shifted = in;
      shifted.aerosol_turbidity_500nm = tau + tau_sigma;
      const atmosphere::Spectrl2Spectra t = atmosphere::spectrl2(shifted);
      const auto dni_shifted =
          band_averages(atmosphere::spectrl2_spectrum(t, t.direct_normal, "dn"), bands);
      for (std::size_t b = 0; b < nb; ++b)
        dni_relative[b] =
            std::hypot(opt.model_direct_relative_uncertainty,
                       model_dni[b] > 0 ? std::log(model_dni[b] / dni_shifted[b]) : 0.0);
    } else {
      for (std::size_t b = 0; b < nb; ++b)
        dni_relative[b] = beam_relative;
    }
    atmosphere_json = {
        {"model", "SPECTRL2 (Bird & Riordan 1986)"},
        {"inputs", sources},
        {"turbidity_500nm", tau},
        {"turbidity_sigma", tau_sigma},
        {"turbidity_source", report.turbidity_source},
        {"turbidity_estimate", turbidity_json},
        {"relative_air_mass", s.relative_air_mass},
        {"direct_normal_broadband_w_m2", dni.integral()},
        {"beam_scale", beam_scale},
        {"beam_source", inputs.met.pyrheliometer_dni_w_m2 ? "pyrheliometer" : "model"},
        {"global_horizontal_broadband_w_m2", dni.integral() * cos_zenith + diffuse.integral()}};
    if (inputs.met.pyranometer_ghi_w_m2) {
      const double model = dni.integral() * cos_zenith + diffuse.integral();
      j["pyranometer"] = {
          {"measured_w_m2", *inputs.met.pyranometer_ghi_w_m2},
          {"model_w_m2", model},
          {"measured_over_model", model > 0 ? *inputs.met.pyranometer_ghi_w_m2 / model : 0.0}};
    }
  }
  j["atmosphere"] = atmosphere_json;
  if (!inputs.met.pyranometer_ghi_w_m2)
    j["pyranometer"] = nullptr;
  else if (!sun_up)
    j["pyranometer"] = {{"measured_w_m2", *inputs.met.pyranometer_ghi_w_m2},
                        {"model_w_m2", 0.0},
                        {"measured_over_model", nullptr}};

  std::vector<double> direct_h;
  if (sun_fill) {
    const SunDiskModel disk(*dni_used, bands, radius);
    const detail::DiskRender render =
        detail::render_disk(map, grid, region, sun, disk, disk_s, dni_relative);
    const std::vector<double>& rendered = render.rendered;
    direct_h = render.direct_horizontal;
    const double disk_omega_filled = render.omega_filled_sr;
    const std::size_t disk_pixels = render.pixels, disk_without_sky = render.without_sky;
    const double omega_disk_exact = disk.solid_angle_sr();
    nlohmann::json per_band = nlohmann::json::object();
    for (std::size_t b = 0; b < nb; ++b) {
      per_band[map.bands()[b].name] = {
          {"mean_radiance", disk.mean_radiance(b)},
          {"centre_radiance", disk.radiance(b, 1.0)},
          {"limb_radiance_mu_0.1", disk.radiance(b, 0.1)},
          {"direct_normal_model", model_dni[b]},
          {"direct_normal_rendered", rendered[b]},
          {"rendered_over_model", model_dni[b] > 0 ? rendered[b] / model_dni[b] : 0.0},
          {"relative_uncertainty", dni_relative[b]}};
    }
    sun_json["bands"] = per_band;
    sun_json["supersampling_per_side"] = disk_s;
    sun_json["disk_fraction_in_filled_pixels"] = disk_omega_filled / omega_disk_exact;
    sun_json["disk_pixels"] = disk_pixels;
    sun_json["disk_pixels_without_sky"] = disk_without_sky;
    report.disk_direct_normal_rendered = rendered;
    report.disk_direct_normal_model = model_dni;
    stage("sun_disk", true,
          "rendered into " + std::to_string(disk_pixels) + " pixel(s) (" + std::to_string(disk_s) +
              "x" + std::to_string(disk_s) + " sub-pixels each); " +
              std::to_string(
                  static_cast<int>(std::lround(100.0 * disk_omega_filled / omega_disk_exact))) +
              " % of the disk lies in filled pixels",
          disk_pixels);
  } else {
    stage("sun_disk", false, no_sun_reason);
  }
  j["sun"] = sun_json;

  // --- 7. closure -------------------------------------------------------------------------
  detail::ClosureModel closure_model{
      model_dni, model_diffuse, model_ghi,
      sun_up ? std::cos(inputs.sun.apparent_zenith_deg * kRadiansPerDegree) : 0.0};
  j["closure"] = detail::closure_json(map, closure_model, sun_fill ? &direct_h : nullptr, report);
  stage("closure", true,
        sun_up ? "filled sphere against SPECTRL2"
               : "filled sphere only (no model sky below the horizon)");

  std::size_t sun_pixels = 0;
  for (std::size_t p = 0; p < grid.pixel_count(); ++p)
    sun_pixels += sphere::provenance_at(map, p) == sphere::Provenance::sun_model ? 1U : 0U;
  report.sun_model_pixels = sun_pixels;
  report.left_invalid_pixels = 0;
  for (std::size_t p = 0; p < grid.pixel_count(); ++p)
    report.left_invalid_pixels += map.is_invalid(p) ? 1U : 0U;
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& s : report.stages)
    stages.push_back(
        {{"stage", s.stage}, {"ran", s.ran}, {"reason", s.reason}, {"pixels", s.pixels}});
  j["stages"] = stages;
  j["pixels"]["sun_model"] = report.sun_model_pixels;
  j["pixels"]["filled"] = report.filled_pixels;
  j["pixels"]["left_invalid"] = report.left_invalid_pixels;
  map.validate();
  j["run_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace rv::skyfill

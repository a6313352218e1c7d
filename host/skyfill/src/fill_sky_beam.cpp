// fill_sky's stages 5 to 7 (fill_pass.hpp): the ground albedo and the turbidity, SPECTRL2's
// direct beam and the disk rendered from it, and the closure of the filled sphere.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <string>

#include "closure.hpp"
#include "fill_pass.hpp"
#include "rv/atmosphere/spectrl2.hpp"
#include "rv/core/angles.hpp"
#include "rv/core/error.hpp"
#include "rv/skyfill/clear_sky.hpp"
#include "rv/skyfill/sun_disk.hpp"
#include "rv/sphere/sphere_map.hpp"
#include "sun_render.hpp"

namespace rv::skyfill::detail {
namespace {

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

}  // namespace

// Stage 5: the ground albedo (met, else the sphere's own ground) and the turbidity (met,
// else estimated from the now hole-free sky's diffuse irradiance).
void FillPass::ground_albedo_and_turbidity() {
  image::RadianceImage& map = map_;
  const FillInputs& inputs = inputs_;
  const sphere::LatLongGrid& grid = grid_;
  const std::vector<spectral::Band>& bands = bands_;
  const FillOptions& opt = inputs_.options;
  FillReport& report = report_;
  const std::size_t nb = map_.band_count();
  auto& sources = state_.sources;
  auto& met = state_.met;
  auto& band_albedo = state_.band_albedo;
  auto& tau = state_.tau;
  auto& tau_sigma = state_.tau_sigma;
  auto& turbidity_json = state_.turbidity_json;
  auto& sun_up = state_.sun_up;
  // The albedo (SPECTRL2's ground–sky reflection) is the met's, else the sphere's own ground:
  // per band, its upward irradiance over the downward one (the measured sky plus the model's
  // beam at the current turbidity, so it is refined with the turbidity below).
  sources = nlohmann::json::object();
  met = inputs.met;
  const GroundExitance ground = ground_upward_irradiance(map, grid);
  const bool albedo_measured =
      !met.ground_albedo && ground.covered_fraction >= kAlbedoMinGroundCoverage;
  const std::vector<double> sky_diffuse_measured = sky_horizontal_irradiance(map, grid);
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

  tau = opt.fallback_turbidity_500nm;
  tau_sigma = 0;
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
}

// Stage 6: SPECTRL2's direct beam (scaled to a pyrheliometer when there is one) and the
// disk rendered from it into the sun's region.
void FillPass::render_sun_disk() {
  image::RadianceImage& map = map_;
  const FillInputs& inputs = inputs_;
  const sphere::LatLongGrid& grid = grid_;
  const std::vector<spectral::Band>& bands = bands_;
  const FillOptions& opt = inputs_.options;
  FillReport& report = report_;
  nlohmann::json& j = report_.json;
  const std::size_t nb = map_.band_count();
  auto& sun = state_.sun;
  auto& radius = state_.radius;
  auto& sun_up = state_.sun_up;
  auto& sun_fill = state_.sun_fill;
  auto& region = state_.region;
  auto& disk_s = state_.disk_s;
  auto& sources = state_.sources;
  auto& met = state_.met;
  auto& tau = state_.tau;
  auto& tau_sigma = state_.tau_sigma;
  auto& turbidity_json = state_.turbidity_json;
  auto& model_dni = state_.model_dni;
  auto& model_diffuse = state_.model_diffuse;
  auto& model_ghi = state_.model_ghi;
  auto& dni_relative = state_.dni_relative;
  auto& dni_used = state_.dni_used;
  auto& direct_h = state_.direct_h;
  auto& no_sun_reason = state_.no_sun_reason;
  nlohmann::json sun_json = {
      {"direction_enu", {sun.x, sun.y, sun.z}},
      {"apparent_zenith_deg", inputs.sun.apparent_zenith_deg},
      {"earth_sun_distance_au", inputs.sun.earth_sun_distance_au},
      {"angular_radius_deg", radius / kRadiansPerDegree},
      {"solid_angle_sr", disk_solid_angle_sr(radius)},
      {"limb_darkening", "Hestroffer & Magnan (1998), I(mu)/I(1) = mu^alpha(lambda)"}};
  nlohmann::json atmosphere_json = nullptr;
  model_dni.assign(nb, 0.0);
  model_diffuse.assign(nb, 0.0);
  model_ghi.assign(nb, 0.0);
  dni_relative.assign(nb, 0.0);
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

  if (sun_fill) {
    const SunDiskModel disk(*dni_used, bands, radius);
    const DiskRender render = render_disk(map, grid, region, sun, disk, disk_s, dni_relative);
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
}

// Stage 7: the filled sphere against the model and the pyranometer; the totals.
void FillPass::check_closure() {
  image::RadianceImage& map = map_;
  const FillInputs& inputs = inputs_;
  const sphere::LatLongGrid& grid = grid_;
  FillReport& report = report_;
  nlohmann::json& j = report_.json;
  auto& model_dni = state_.model_dni;
  auto& model_diffuse = state_.model_diffuse;
  auto& model_ghi = state_.model_ghi;
  auto& sun_up = state_.sun_up;
  auto& sun_fill = state_.sun_fill;
  auto& direct_h = state_.direct_h;
  ClosureModel closure_model{
      model_dni, model_diffuse, model_ghi,
      sun_up ? std::cos(inputs.sun.apparent_zenith_deg * kRadiansPerDegree) : 0.0};
  j["closure"] = closure_json(map, closure_model, sun_fill ? &direct_h : nullptr, report);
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
  j["run_time_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace rv::skyfill::detail

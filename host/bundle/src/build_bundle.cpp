#include <spdlog/fmt/fmt.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <numbers>

#include "rv/bundle/bundle.hpp"
#include "rv/calib/apply_calibration.hpp"
#include "rv/calib/mirror/mirror_calibration_file.hpp"
#include "rv/calib/mirror/mirror_orientation.hpp"
#include "rv/calib/radiometric_json.hpp"
#include "rv/calib/source_certificate.hpp"
#include "rv/core/atomic_file.hpp"
#include "rv/core/build_info.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/file_hash.hpp"
#include "rv/firmware/rig_config.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/image/sidecar.hpp"
#include "rv/raw/isolated_decode.hpp"
#include "rv/skyfill/fill_sky.hpp"
#include "rv/sphere/sphere_map.hpp"
#include "rv/sun/iso8601.hpp"
#include "rv/unwarp/hemisphere_merge.hpp"
#include "rv/unwarp/mirror_reflectance.hpp"
#include "rv/unwarp/resample.hpp"
#include "rv/unwarp/unwarp_map_cache.hpp"
#include "sun_profile.hpp"
#include "time_conversion.hpp"

namespace rv::bundle {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

nlohmann::json file_reference(const fs::path& p) {
  const auto hashed = firmware::hash_file(p);
  return {{"file", p.string()},
          {"sha256", hashed ? nlohmann::json(hashed->sha256) : nlohmann::json(nullptr)}};
}

// The at-range camera's noise at its exposure (issue 11: the compositor adds the noise the
// inserted pixels would have had): per band, the signal in DN per unit band radiance
// (responsivity × shutter ratio × exposure) and the photon-transfer model var(DN) = read +
// K·S + (prnu·S)² of the calibration (docs/formats/radiometric-calibration.md).
nlohmann::json noise_model_json(const calib::SphereFitResult& calibration, double exposure_s,
                                const fs::path& calib_file) {
  double tau = 1.0;
  for (const auto& s : calibration.shutter)
    if (std::abs(s.nominal_s - exposure_s) <= 1e-4 * exposure_s && s.ratio.value)
      tau = *s.ratio.value;
  nlohmann::json bands = nlohmann::json::object();
  const std::array<std::pair<const char*, std::size_t>, 4> order{
      {{"R", 0}, {"G1", 1}, {"G2", 1}, {"B", 2}}};
  for (const auto& [band, c] : order) {
    const calib::ChannelCalibration& ch = calibration.channels[c];
    if (!ch.responsivity.value)
      return nullptr;
    bands[band] = {{"signal_dn_per_radiance", *ch.responsivity.value * tau * exposure_s},
                   {"shot_dn_per_e", ch.noise.shot_dn_per_e},
                   {"read_variance_dn2", ch.noise.read_variance_dn2},
                   {"prnu_rel", ch.noise.prnu_rel}};
  }
  return {{"model",
           "var(DN) = read_variance_dn2 + shot_dn_per_e S + (prnu_rel S)^2, S = "
           "signal_dn_per_radiance L"},
          {"exposure_s", exposure_s},
          {"shutter_ratio", tau},
          {"calibration", calib_file.string()},
          {"bands", bands}};
}

// The calibration's own scale uncertainty at the frame's exposure (issue 21: the composite's
// error budget): per band the relative σ of the responsivity and of the shutter ratio, in
// quadrature. The integrating source's certificate states none, and a source common to the
// cameras calibrated against it would cancel in a contrast anyway; the note says so.
nlohmann::json calibration_uncertainty_json(const calib::SphereFitResult& calibration,
                                            double exposure_s) {
  double tau_rel = 0.0;
  for (const auto& s : calibration.shutter)
    if (std::abs(s.nominal_s - exposure_s) <= 1e-4 * exposure_s && s.ratio.value &&
        *s.ratio.value > 0)
      tau_rel = s.ratio.sigma / *s.ratio.value;
  nlohmann::json bands = nlohmann::json::object();
  const std::array<std::pair<const char*, std::size_t>, 4> order{
      {{"R", 0}, {"G1", 1}, {"G2", 1}, {"B", 2}}};
  for (const auto& [band, c] : order) {
    const calib::ChannelCalibration& ch = calibration.channels[c];
    if (!ch.responsivity.value || !(*ch.responsivity.value > 0))
      return nullptr;
    const double r_rel = ch.responsivity.sigma / *ch.responsivity.value;
    bands[band] = std::sqrt(r_rel * r_rel + tau_rel * tau_rel);
  }
  return {
      {"relative_sigma", bands},
      {"source", "the responsivity's and the shutter ratio's fit σ of the radiometric calibration"},
      {"note",
       "the integrating source's certificate states no uncertainty; a scale common to the cameras "
       "calibrated "
       "against one source cancels in a contrast"}};
}

image::RadianceImage radiance_of(const fs::path& raw, const fs::path& calib_file,
                                 nlohmann::json* noise = nullptr,
                                 nlohmann::json* uncertainty = nullptr) {
  const calib::SphereFitResult calibration =
      calib::sphere_fit_from_json(image::read_json_file(calib_file), calib_file.string());
  const raw::DecodedRaw decoded = raw::decode_raw_file_isolated(raw);
  if (noise != nullptr)
    *noise = noise_model_json(calibration, decoded.metadata.exposure_s, calib_file);
  if (uncertainty != nullptr)
    *uncertainty = calibration_uncertainty_json(calibration, decoded.metadata.exposure_s);
  image::RadianceImage img = calib::apply_radiometric_calibration(
      calibration, {.mosaic = &decoded.mosaic,
                    .nominal_exposure_s = decoded.metadata.exposure_s,
                    .name = raw.string()});
  img.metadata()["raw"] = raw::raw_metadata_to_json(decoded.metadata);
  img.metadata()["calibration"] = calib_file.string();
  return img;
}

struct Hemisphere {
  image::RadianceImage map;
  nlohmann::json info;
};

Hemisphere unwarp_role(calib::mirror::MirrorRole role, const fs::path& raw,
                       const MirrorCameraCalibration& c,
                       const firmware::MirrorConfig& mirror_geometry,
                       const BundleOptions& options) {
  const auto mirror = calib::mirror::read_mirror_calibration(c.mirror);
  const calib::mirror::MirrorOrientation orientation =
      calib::mirror::orientation_or_nominal(c.orientation, role);
  unwarp::UnwarpMapOptions o;
  o.height = options.height;
  o.supersample = options.supersample;
  o.blind_spot_deg = options.blind_spot_deg;
  o.mounts = c.mounts;
  if (mirror_geometry.focal_parameter_mm > 0 && mirror_geometry.rim_radius_mm > 0)
    o.rim_zenith_deg =
        unwarp::rim_zenith_deg(mirror_geometry.rim_radius_mm, mirror_geometry.focal_parameter_mm);
  if (c.mask)
    o.frame_mask = unwarp::read_frame_mask(c.mask->string(), mirror.width_px, mirror.height_px);
  const std::vector<unwarp::MirrorReflectance> reflectance = {
      c.mirror_reflectance.empty()
          ? unwarp::MirrorReflectance{}
          : unwarp::parse_mirror_reflectance(c.mirror_reflectance, "mirror_reflectance")};
  const image::RadianceImage img = radiance_of(raw, c.radiometric);
  const unwarp::CachedMap cached =
      unwarp::cached_unwarp_map(options.map_cache, mirror.intrinsics, orientation, mirror.width_px,
                                mirror.height_px, o, options.threads);
  unwarp::ResampleSummary summary;
  Hemisphere h{
      unwarp::resample_hemisphere(cached.map, img, unwarp::channel_sampling_of(img, raw.string()),
                                  reflectance, raw.string(), options.threads, &summary),
      nullptr};
  h.info = {{"image", file_reference(raw)},
            {"radiometric_calibration", file_reference(c.radiometric)},
            {"mirror_calibration", file_reference(c.mirror)},
            {"orientation",
             c.orientation ? file_reference(*c.orientation) : nlohmann::json("nominal (rig file)")},
            {"measured_pixels", summary.measured},
            {"saturated_pixels", summary.saturated},
            {"map_from_cache", cached.from_cache},
            {"mirror_reflectance", unwarp::to_json(reflectance[0])}};
  return h;
}

nlohmann::json spectrum_json(const spectral::Spectrum& s) {
  return {{"wavelength_nm", s.wavelengths_nm()}, {"response", s.values()}};
}

}  // namespace

BundleResult build_bundle(const CaptureContext& capture, const CalibrationSet& calibrations,
                          const fs::path& rig_file, const fs::path& out_dir,
                          const BundleOptions& options) {
  if (fs::exists(out_dir))
    throw Error({.file = out_dir.string(),
                 .field = "out_dir",
                 .expected = "a bundle folder that does not exist yet"},
                "will not overwrite an existing bundle");
  const auto start = Clock::now();
  BundleResult result;
  result.dir = out_dir;
  auto stage = [&](std::string name, bool ran, std::string detail, double s = 0) {
    result.stages.push_back({std::move(name), ran, std::move(detail), s});
  };
  const firmware::RigConfig rig = firmware::load_rig_config(rig_file);
  for (const char* role : {"up", "down"})
    if (!capture.images_by_role.count(role))
      throw Error({.file = (capture.session_dir / "session.sqlite").string(),
                   .field = std::string("camera ") + role,
                   .expected = "a stored image of the " + std::string(role) + " mirror camera"},
                  "capture " + std::to_string(capture.capture_id) + " lacks a mirror image");
  if (!capture.site)
    throw Error({.file = (capture.session_dir / "session.sqlite").string(),
                 .field = "capture_sensors.gnss_sample_id",
                 .expected = "a GNSS fix with a position (the sun's direction needs the place)"},
                "capture without a position");

  // Time: the session's, in its recorded source, unless overridden (and then both are kept).
  const sun::CivilTime session_time = civil_utc_from_ns(capture.utc_ns);
  const sun::CivilTime time =
      options.time_override ? sun::parse_iso8601(*options.time_override, {.field = "time_override"})
                            : session_time;
  nlohmann::json time_json{
      {"utc", options.time_override ? *options.time_override : format_utc(session_time)},
      {"session_utc", format_utc(session_time)},
      {"source", options.time_override ? "override" : capture.utc_source},
      {"session_source", capture.utc_source},
      {"uncertainty_s",
       capture.utc_uncertainty_ns
           ? nlohmann::json(static_cast<double>(*capture.utc_uncertainty_ns) * 1e-9)
           : nlohmann::json(nullptr)}};
  if (options.time_override)
    time_json["override"] = {
        {"time", *options.time_override},
        {"reason", "given with --time: the session's clock is not the scene's"}};
  if (capture.utc_source == "free_running")
    time_json["note"] = "the capture has no GNSS or NTP time: the rig's free-running clock is used";

  // Stage: the two mirrors.
  auto t0 = Clock::now();
  Hemisphere sky = unwarp_role(calib::mirror::MirrorRole::up, capture.images_by_role.at("up"),
                               calibrations.up, rig.mirror_up, options);
  stage("unwarp_sky", true,
        fmt::format("{} pixels measured, {} saturated",
                    sky.info["measured_pixels"].get<std::size_t>(),
                    sky.info["saturated_pixels"].get<std::size_t>()),
        seconds_since(t0));
  t0 = Clock::now();
  Hemisphere ground =
      unwarp_role(calib::mirror::MirrorRole::down, capture.images_by_role.at("down"),
                  calibrations.down, rig.mirror_down, options);
  stage("unwarp_ground", true,
        fmt::format("{} pixels measured", ground.info["measured_pixels"].get<std::size_t>()),
        seconds_since(t0));
  t0 = Clock::now();
  unwarp::MergeSummary merge;
  image::RadianceImage sphere =
      unwarp::merge_hemispheres(sky.map, "sky", ground.map, "ground",
                                {.seam_half_width_deg = options.seam_half_width_deg}, &merge);
  stage("merge", true, fmt::format("{} blended at the seam", merge.blended), seconds_since(t0));

  // Stage: sun and blind-spot fill, closure (rv_skyfill decides what it needs).
  t0 = Clock::now();
  skyfill::MetInputs met;
  if (capture.met.is_object()) {
    if (capture.met.contains("pressure_pa"))
      met.pressure_hpa = capture.met["pressure_pa"].get<double>() / 100.0;
    if (capture.met.contains("air_temperature_c"))
      met.temperature_c = capture.met["air_temperature_c"].get<double>();
    if (capture.met.contains("relative_humidity_percent"))
      met.relative_humidity_pct = capture.met["relative_humidity_percent"].get<double>();
    if (capture.met.contains("global_horizontal_irradiance_w_m2"))
      met.pyranometer_ghi_w_m2 = capture.met["global_horizontal_irradiance_w_m2"].get<double>();
  }
  met.aerosol_turbidity_500nm = options.turbidity_500nm;
  const CaptureSite& site = *capture.site;
  skyfill::FillInputs fill;
  fill.sun = skyfill::sun_geometry(time, site.latitude_deg, site.longitude_deg, site.height_m, met);
  fill.site_elevation_m = site.height_m;
  fill.met = met;
  const std::string response_name = image::read_json_file(calibrations.up.radiometric)
                                        .value("inputs", nlohmann::json::object())
                                        .value("camera_response", "");
  if (response_name.empty())
    throw Error({.file = calibrations.up.radiometric.string(),
                 .field = "inputs.camera_response",
                 .expected = "the camera's channel responses (a catalogue name or CSV)"},
                "calibration without its camera response");
  const std::vector<spectral::Spectrum> rgb = calib::load_camera_response(response_name);
  const char* names[3] = {"R", "G", "B"};
  nlohmann::json bands = nlohmann::json::array();
  for (std::size_t k = 0; k < 3; ++k) {
    fill.bands.push_back(spectral::make_band(names[k], rgb[k]));
    bands.push_back({{"name", names[k]},
                     {"unit", std::string(image::kSpectralRadianceUnit)},
                     {"centre_nm", fill.bands.back().centre_nm()},
                     {"response_source", response_name},
                     {"spectral_response", spectrum_json(rgb[k])}});
  }
  const skyfill::FillReport report = skyfill::fill_sky(sphere, fill);
  stage("sky_fill", true,
        fmt::format("{} sun-model pixels, {} filled, {} left invalid", report.sun_model_pixels,
                    report.filled_pixels, report.left_invalid_pixels),
        seconds_since(t0));
  // The sun fit as a picture: radiance against the angle from the sun (sun-fit.*).
  const nlohmann::json profile = sun_profile(sphere, fill.sun.direction_enu,
                                             report.json.value("aureole", nlohmann::json(nullptr)));
  if (profile.is_null())
    stage("sun_fit_plot", false, "left out: the sun is below the horizon");

  // Stage: the at-range image, when its camera has a calibration.
  nlohmann::json at_range = nullptr;
  image::RadianceImage range_image;
  nlohmann::json range_camera;
  const bool range_image_present = capture.images_by_role.count("range") > 0;
  if (range_image_present && calibrations.range_radiometric) {
    t0 = Clock::now();
    const fs::path raw = capture.images_by_role.at("range");
    nlohmann::json noise, uncertainty;
    range_image = radiance_of(raw, *calibrations.range_radiometric, &noise, &uncertainty);
    const firmware::CameraConfig& cam = rig.camera(firmware::CameraRole::range);
    range_camera = {
        {"schema", "rv.camera/1"},
        {"model", "pinhole (rig file optics; no at-range geometric calibration yet)"},
        {"camera", cam.id},
        {"image", file_reference(raw)},
        {"width_px", range_image.width() * 2},
        {"height_px", range_image.height() * 2},
        {"pixel_convention", "OpenCV: pixel centres at integers, full-resolution photosites"},
        {"noise", noise},
        {"calibration_uncertainty", uncertainty}};
    if (cam.optics) {
      // The photosite pitch of this frame: the rig file's sensor width over the frame's width
      // (a virtual-rig capture at a reduced scale keeps the field of view with fewer, larger
      // photosites; a full-size frame gives the rig file's pitch).
      const double frame_width = static_cast<double>(range_image.width() * 2);
      const double pitch_um =
          cam.optics->width_px > 0
              ? cam.optics->pixel_pitch_um * static_cast<double>(cam.optics->width_px) / frame_width
              : cam.optics->pixel_pitch_um;
      // The focal length the frame was taken at: EXIF FocalLength when the file has it (a zoom
      // may not be where the rig file says), else the rig file's.
      const double exif_mm = range_image.metadata()
                                 .value("raw", nlohmann::json::object())
                                 .value("focal_length_mm", 0.0);
      const double focal_mm = exif_mm > 0 ? exif_mm : cam.optics->focal_length_mm;
      const double f_px = focal_mm / (pitch_um * 1e-3);
      range_camera["focal_length_mm"] = focal_mm;
      range_camera["focal_length_source"] =
          exif_mm > 0 ? "EXIF FocalLength" : "rig file (the frame has no EXIF FocalLength)";
      range_camera["rig_file_focal_length_mm"] = cam.optics->focal_length_mm;
      range_camera["pixel_pitch_um"] = pitch_um;
      range_camera["fx_px"] = f_px;
      range_camera["fy_px"] = f_px;
      range_camera["cx_px"] = 0.5 * (static_cast<double>(range_image.width() * 2) - 1.0);
      range_camera["cy_px"] = 0.5 * (static_cast<double>(range_image.height() * 2) - 1.0);
    }
    at_range = {{"image", "at-range.exr"},
                {"camera", "at-range-camera.json"},
                {"radiometric_calibration", file_reference(*calibrations.range_radiometric)}};
    stage("at_range", true, "the at-range frame calibrated to band radiance", seconds_since(t0));
  } else {
    stage("at_range", false,
          range_image_present
              ? "left out: no [range] radiometric calibration in " + calibrations.file.string()
              : "left out: the capture has no at-range image");
  }
  stage("lwir", false,
        "left out: the capture has no LWIR frames (rview lwir stitch makes a separate sphere)");

  // bundle.json
  const sphere::SphereStatistics stats = sphere::sphere_statistics(sphere);
  nlohmann::json merge_json = nlohmann::json::array();
  for (const auto& a : merge.agreement)
    merge_json.push_back({{"band", a.band},
                          {"pixels", a.pixels},
                          {"mean_relative_difference", a.mean_relative_difference},
                          {"rms_relative_difference", a.rms_relative_difference}});
  const Vec3 d = fill.sun.direction_enu;
  double sun_az = std::atan2(d.x, d.y) * 180.0 / std::numbers::pi;
  if (sun_az < 0)
    sun_az += 360.0;
  nlohmann::json b{
      {"schema", kBundleSchema},
      {"version", kBundleSchemaVersion},
      {"software", std::string(rv::build_info::version)},
      {"capture", {{"session", capture.session_dir.string()}, {"capture_id", capture.capture_id}}},
      {"time", time_json},
      {"place",
       {{"latitude_deg", site.latitude_deg},
        {"longitude_deg", site.longitude_deg},
        {"height_m", site.height_m},
        {"height_reference", site.height_reference},
        {"gnss_age_s", static_cast<double>(site.age_ns) * 1e-9},
        {"gnss_stale", site.stale}}},
      {"sun",
       {{"zenith_deg", fill.sun.apparent_zenith_deg},
        {"azimuth_deg", sun_az},
        {"direction_enu", {d.x, d.y, d.z}},
        {"earth_sun_distance_au", fill.sun.earth_sun_distance_au},
        {"model",
         "NREL SPA (Reda & Andreas 2004), refraction from the met pressure and temperature"}}},
      {"met",
       {{"values", capture.met},
        {"age_s", capture.met_age_ns
                      ? nlohmann::json(static_cast<double>(*capture.met_age_ns) * 1e-9)
                      : nlohmann::json(nullptr)},
        {"stale", capture.met_stale}}},
      {"rig", {{"id", rig.id}, {"name", rig.name}, {"file", file_reference(rig_file)}}},
      {"calibration",
       {{"set", file_reference(calibrations.file)}, {"sky", sky.info}, {"ground", ground.info}}},
      {"bands", bands},
      {"files",
       {{"sky", "sky.exr"},
        {"at_range", at_range},
        {"sun_fit", profile.is_null()
                        ? nlohmann::json(nullptr)
                        : nlohmann::json{"sun-fit.json", "sun-fit.csv", "sun-fit.png"}}}},
      {"provenance_solid_angle_sr",
       {{"invalid", stats.solid_angle_sr[0]},
        {"measured", stats.solid_angle_sr[1]},
        {"sun_model", stats.solid_angle_sr[2]},
        {"filled", stats.solid_angle_sr[3]}}},
      {"closure",
       {{"seam_agreement", merge_json},
        {"horizontal_irradiance", stats.horizontal_irradiance},
        {"horizontal_irradiance_sigma", stats.horizontal_irradiance_sigma},
        {"sky_fill", report.json}}},
      {"stages", nlohmann::json::array()}};
  stage("bundle", true,
        "bundle.json, sky.exr" + std::string(at_range.is_null() ? "" : ", at-range.exr"),
        seconds_since(start));
  for (const BundleStage& s : result.stages)
    b["stages"].push_back(
        {{"stage", s.stage}, {"ran", s.ran}, {"detail", s.detail}, {"seconds", s.seconds}});
  sphere.metadata()["bundle"] = {
      {"schema", kBundleSchema}, {"time", time_json}, {"capture_id", capture.capture_id}};

  // Everything into a temporary folder, then one rename: the bundle is whole or absent.
  const fs::path tmp = out_dir.parent_path() /
                       (".tmp-" + std::to_string(::getpid()) + "-" + out_dir.filename().string());
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  try {
    image::write_exr(tmp / "sky.exr", sphere);
    if (!at_range.is_null()) {
      image::write_exr(tmp / "at-range.exr", range_image);
      write_file_atomically(tmp / "at-range-camera.json", range_camera.dump(2) + "\n");
    }
    if (!profile.is_null())
      b["files"]["sun_fit"] = write_sun_profile(tmp, profile);
    write_file_atomically(tmp / "bundle.json", b.dump(2) + "\n");
    fs::rename(tmp, out_dir);
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(tmp, ignored);
    throw;
  }
  result.bundle = std::move(b);
  return result;
}

}  // namespace rv::bundle

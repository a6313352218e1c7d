#include "rv/sim/capture_kinds.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <string>

#include "rv/core/atomic_file.hpp"
#include "rv/core/build_info.hpp"
#include "rv/core/error.hpp"
#include "rv/sim/capture_writer.hpp"
#include "rv/sim/chessboard_scene.hpp"
#include "rv/sim/scene_render.hpp"
#include "rv/sim/sensor_exposure.hpp"
#include "rv/sim/world.hpp"
#include "rv/spectral/spectral_library.hpp"
#include "rv/sun/solar_position.hpp"

namespace rv::sim {
namespace {

namespace fs = std::filesystem;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::uint64_t derived_seed(std::uint64_t seed, const std::string& what) {
  return seed * 0x9E3779B97F4A7C15ULL ^ std::hash<std::string>{}(what);
}

fs::path prepare_output(const fs::path& out_dir) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir)) {
    throw Error({.file = out_dir.string(), .expected = "a folder that can be created"},
                "cannot create the output folder: " + ec.message());
  }
  return out_dir;
}

nlohmann::json manifest_header(const char* kind, const VirtualRig& rig,
                               const SimulationSettings& settings) {
  return {{"schema", "rv.sim.manifest/1"},
          {"kind", kind},
          {"software",
           std::string("rview ") + build_info::version + " (" + build_info::git_describe + ")"},
          {"rig", rig.config.source_file.string()},
          {"rig_id", rig.config.id},
          {"seed", settings.seed},
          {"scale", settings.scale},
          {"time", sun::format_iso8601_local(settings.time, settings.time.hour +
                                                                settings.time.minute / 60.0 +
                                                                settings.time.second / 3600.0)},
          {"frames", nlohmann::json::array()},
          {"timing_s", nlohmann::json::object()}};
}

void write_manifest(const fs::path& out_dir, const nlohmann::json& manifest) {
  write_file_atomically(out_dir / "manifest.json", manifest.dump(2) + "\n");
}

void scale_camera(PerspectiveCamera& camera, double scale) {
  const auto scaled_size = [scale](std::size_t size) {
    const auto even =
        2 * static_cast<std::size_t>(std::lround(static_cast<double>(size) * scale / 2.0));
    return std::max<std::size_t>(even, 22);  // the DNG minimum LibRaw decodes
  };
  const double width_m = static_cast<double>(camera.width_px) * camera.pixel_pitch_m;
  camera.width_px = scaled_size(camera.width_px);
  camera.height_px = scaled_size(camera.height_px);
  camera.pixel_pitch_m = width_m / static_cast<double>(camera.width_px);
  camera.principal_point_offset_x_px *= scale;
  camera.principal_point_offset_y_px *= scale;
}

struct RenderedFrame {
  RawFrame frame;
  RenderStats stats;
  double expose_s = 0.0;
};

RawFrame expose_rates(const SimulatedCamera& camera, const ElectronRateImage& rates,
                      double exposure_s, std::uint64_t seed, unsigned threads) {
  const SensorSimulator sensor(camera.sensor, static_cast<int>(rates.width),
                               static_cast<int>(rates.height));
  ExposureInput input;
  input.width = static_cast<int>(rates.width);
  input.height = static_cast<int>(rates.height);
  input.electron_rate_e_per_s = rates.rate_e_per_s;
  input.nominal_exposure_s = exposure_s;
  input.seed = seed;
  input.threads = static_cast<int>(threads);
  return sensor.expose(input);
}

nlohmann::json stats_json(const RenderStats& stats) {
  return {{"rays", stats.rays},
          {"rays_to_world", stats.rays_to_world},
          {"rays_outside_rim", stats.rays_outside_rim},
          {"rays_on_camera", stats.rays_on_camera},
          {"rays_on_mount", stats.rays_on_mount},
          {"rays_missed_mirror", stats.rays_missed_mirror},
          {"render_s", stats.seconds}};
}

nlohmann::json camera_geometry_json(const PerspectiveCamera& camera) {
  return {{"focal_length_m", camera.focal_length_m},
          {"pixel_pitch_m", camera.pixel_pitch_m},
          {"width_px", camera.width_px},
          {"height_px", camera.height_px},
          {"k1", camera.k1},
          {"k2", camera.k2},
          {"position_m", {camera.position_m.x, camera.position_m.y, camera.position_m.z}}};
}

nlohmann::json mirror_view_json(const MirrorView& view) {
  const auto& m = view.mirror;
  return {{"camera", camera_geometry_json(view.camera)},
          {"mirror",
           {{"focal_parameter_m", m.focal_parameter_m},
            {"rim_radius_m", m.rim_radius_m},
            {"facing_up", m.facing_up},
            {"apex_position_m", {m.apex_position_m.x, m.apex_position_m.y, m.apex_position_m.z}},
            {"reflectance", m.reflectance.name()}}},
          {"occluder_radius_m", view.occluder_radius_m}};
}

sun::SolarPosition solar_position_at(const VirtualRig& rig, const sun::CivilTime& time) {
  if (!rig.config.gnss.position) {
    throw Error({.file = rig.config.source_file.string(),
                 .field = "sensors.gnss",
                 .expected = "source = \"sim\" with a position (the virtual rig's site)"},
                "the virtual rig needs the simulated site position");
  }
  const auto& site = *rig.config.gnss.position;
  const sun::SolarPositionInput input =
      sun::solar_position_input(time, site.latitude_deg, site.longitude_deg, site.height_m);
  return sun::solar_position(input);
}

}  // namespace

VirtualRig scaled_rig(const VirtualRig& rig, double scale) {
  if (!(scale > 0.0) || scale > 1.0) {
    throw Error({.field = "scale",
                 .expected = "a resolution scale in (0, 1]",
                 .got = std::to_string(scale)},
                "invalid scale");
  }
  VirtualRig scaled = rig;
  for (auto* view : {&scaled.up_view, &scaled.down_view})
    scale_camera(view->camera, scale);
  scale_camera(scaled.range_camera, scale);
  scaled.up.sensor.pixel_pitch_m = scaled.up_view.camera.pixel_pitch_m;
  scaled.down.sensor.pixel_pitch_m = scaled.down_view.camera.pixel_pitch_m;
  scaled.range.sensor.pixel_pitch_m = scaled.range_camera.pixel_pitch_m;
  return scaled;
}

WorldConfig world_for_instant(const VirtualRig& rig, const sun::CivilTime& time,
                              const SimulationSettings& settings) {
  const sun::SolarPosition sun = solar_position_at(rig, time);
  WorldConfig world;
  world.sun_direction_enu = sun::sun_direction_enu(sun);
  world.earth_sun_distance_au = sun.earth_sun_distance_au;
  world.cie_sky_type = settings.cie_sky_type;
  world.sky_scale = settings.sky_scale.value_or(
      settings.cie_sky_type >= 11 ? SkyScale::two_stream : SkyScale::ies_daylight);
  world.rig_height_m = rig.rig_height_m;
  world.ground_seed = derived_seed(settings.seed, "ground");
  return world;
}

double metered_exposure_s(const std::vector<float>& rate_e_per_s, double full_well_e) {
  std::vector<float> sorted = rate_e_per_s;
  if (sorted.empty())
    return 1.0 / 125.0;
  const auto rank = static_cast<std::size_t>(0.99 * static_cast<double>(sorted.size() - 1));
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(rank), sorted.end());
  const double p99 = static_cast<double>(sorted[rank]);
  // Whole stops from 30 s down to 1/8000 s (rounded marked values as cameras show them).
  static const double stops[] = {30,         15,         8,          4,         2,
                                 1,          1.0 / 2,    1.0 / 4,    1.0 / 8,   1.0 / 15,
                                 1.0 / 30,   1.0 / 60,   1.0 / 125,  1.0 / 250, 1.0 / 500,
                                 1.0 / 1000, 1.0 / 2000, 1.0 / 4000, 1.0 / 8000};
  for (const double t : stops) {
    if (p99 * t <= 0.7 * full_well_e)
      return t;
  }
  return stops[std::size(stops) - 1];
}

nlohmann::json simulate_capture(const VirtualRig& base_rig, const SimulationSettings& settings,
                                const fs::path& out_dir) {
  const auto total_start = std::chrono::steady_clock::now();
  prepare_output(out_dir);
  const VirtualRig rig = scaled_rig(base_rig, settings.scale);
  nlohmann::json manifest = manifest_header("capture", rig, settings);

  auto start = std::chrono::steady_clock::now();
  const WorldConfig world_config = world_for_instant(rig, settings.time, settings);
  const World world(world_config);
  const AtRangeScene at_range(world, default_at_range_layout());
  manifest["timing_s"]["world"] = seconds_since(start);
  manifest["world"] = world.truth_json();
  manifest["at_range"] = at_range.truth_json();

  struct View {
    const char* kind;
    const char* stem;
    const SimulatedCamera* camera;
    const MirrorView* mirror;  // nullptr: the at-range perspective view
  };
  const View views[] = {{"sky-mirror", "capture-sky", &rig.up, &rig.up_view},
                        {"ground-mirror", "capture-ground", &rig.down, &rig.down_view},
                        {"at-range", "capture-range", &rig.range, nullptr}};
  for (const View& view : views) {
    RenderOptions options{.samples_per_axis = view.camera->samples_per_axis,
                          .seed = derived_seed(settings.seed, view.stem),
                          .threads = settings.threads,
                          .incidence_table_size = 19};
    start = std::chrono::steady_clock::now();
    const ElectronRateImage rates =
        view.mirror != nullptr
            ? render_mirror_view(*view.mirror, world, view.camera->sensor, options)
            : render_camera_view(rig.range_camera, at_range, view.camera->sensor, options);
    const double render_s = seconds_since(start);
    start = std::chrono::steady_clock::now();
    const double exposure_s =
        metered_exposure_s(rates.rate_e_per_s, view.camera->sensor.full_well_e);
    const RawFrame frame = expose_rates(*view.camera, rates, exposure_s,
                                        derived_seed(settings.seed, view.kind), settings.threads);
    const double expose_s = seconds_since(start);
    start = std::chrono::steady_clock::now();
    nlohmann::json scene{
        {"render", stats_json(rates.stats)},
        {"optics", view.mirror != nullptr
                       ? mirror_view_json(*view.mirror)
                       : nlohmann::json{{"camera", camera_geometry_json(rig.range_camera)}}},
        {"exposure_metered_s", exposure_s},
        {"world", "see manifest.json: world"}};
    nlohmann::json entry = write_frame(out_dir, {.stem = view.stem,
                                                 .kind = view.kind,
                                                 .camera = view.camera,
                                                 .frame = &frame,
                                                 .time = settings.time,
                                                 .truth = scene,
                                                 .preview = settings.previews});
    const double write_s = seconds_since(start);
    entry["timing_s"] = {{"render", render_s}, {"expose", expose_s}, {"write", write_s}};
    manifest["frames"].push_back(std::move(entry));
    manifest["timing_s"][std::string(view.kind)] = {
        {"render", render_s}, {"expose", expose_s}, {"write", write_s}};
  }
  manifest["timing_s"]["total"] = seconds_since(total_start);
  write_manifest(out_dir, manifest);
  return manifest;
}

nlohmann::json simulate_sphere(const VirtualRig& base_rig, const SimulationSettings& settings,
                               const SphereSettings& sphere, const fs::path& out_dir) {
  const auto total_start = std::chrono::steady_clock::now();
  prepare_output(out_dir);
  const VirtualRig rig = scaled_rig(base_rig, settings.scale);
  nlohmann::json manifest = manifest_header("sphere", rig, settings);
  if (sphere.levels_w_m2_sr_nm.empty() || sphere.exposures_s.empty() ||
      sphere.frames_per_step < 1) {
    throw Error({.field = "sphere series", .expected = "levels, exposures and ≥ 1 frame per step"},
                "empty sphere series");
  }
  // The source: a quartz-tungsten-halogen lamp's spectrum (CIE illuminant A, 2856 K) scaled
  // to the requested radiance at 560 nm.
  const spectral::Spectrum lamp = spectral::load_spectrum("a");
  const double lamp_560 = lamp.value_at(560.0);
  const SimulatedCamera& camera = sphere.camera == firmware::CameraRole::up     ? rig.up
                                  : sphere.camera == firmware::CameraRole::down ? rig.down
                                                                                : rig.range;
  const PerspectiveCamera& geometry = sphere.camera == firmware::CameraRole::up ? rig.up_view.camera
                                      : sphere.camera == firmware::CameraRole::down
                                          ? rig.down_view.camera
                                          : rig.range_camera;
  manifest["camera"] = {{"id", camera.config.id},
                        {"role", std::string(firmware::to_string(sphere.camera))}};
  int index = 0;
  // Previews of the first lit and the first dark frame only: the others look the same.
  bool lit_previewed = false;
  bool dark_previewed = false;
  const auto add_frame = [&](const ElectronRateImage& rates, double exposure_s, const char* kind,
                             double level) {
    bool& previewed = level > 0.0 ? lit_previewed : dark_previewed;
    const bool preview = settings.previews && !previewed;
    previewed = true;
    const std::string stem = std::string(kind) + "-" + std::to_string(index++);
    const RawFrame frame = expose_rates(camera, rates, exposure_s,
                                        derived_seed(settings.seed, stem), settings.threads);
    nlohmann::json truth{{"source_radiance_at_560nm_w_m2_sr_nm", level},
                         {"source_spectrum", "CIE illuminant A shape (2856 K)"}};
    if (level > 0.0) {
      truth["source_spectral_radiance"] = {
          {"wavelength_nm", lamp.wavelengths_nm()},
          {"w_m2_sr_nm", lamp.scaled(level / lamp_560, "W m-2 sr-1 nm-1").values()}};
    }
    manifest["frames"].push_back(write_frame(out_dir, {.stem = stem,
                                                       .kind = kind,
                                                       .camera = &camera,
                                                       .frame = &frame,
                                                       .time = settings.time,
                                                       .truth = truth,
                                                       .preview = preview}));
  };
  const ElectronRateImage dark{geometry.width_px,
                               geometry.height_px,
                               std::vector<float>(geometry.width_px * geometry.height_px, 0.0f),
                               {}};
  for (const double level : sphere.levels_w_m2_sr_nm) {
    const ElectronRateImage rates =
        render_uniform_source(lamp.scaled(level / lamp_560, "W m-2 sr-1 nm-1"), camera.sensor,
                              geometry.width_px, geometry.height_px);
    for (const double exposure_s : sphere.exposures_s) {
      for (int k = 0; k < sphere.frames_per_step; ++k)
        add_frame(rates, exposure_s, "sphere", level);
    }
  }
  for (const double exposure_s : sphere.exposures_s) {
    for (int k = 0; k < sphere.frames_per_step; ++k)
      add_frame(dark, exposure_s, "dark", 0.0);
  }
  manifest["timing_s"]["total"] = seconds_since(total_start);
  write_manifest(out_dir, manifest);
  return manifest;
}

nlohmann::json simulate_target(const VirtualRig& base_rig, const SimulationSettings& settings,
                               const TargetSettings& target, const fs::path& out_dir) {
  const auto total_start = std::chrono::steady_clock::now();
  prepare_output(out_dir);
  const VirtualRig rig = scaled_rig(base_rig, settings.scale);
  nlohmann::json manifest = manifest_header("target", rig, settings);
  // A lit room: 500 lx-class irradiance of D65 shape on the board (relative SPD scaled to
  // 1.5 W m⁻² nm⁻¹ at 560 nm).
  const spectral::Spectrum d65 = spectral::load_spectrum("d65");
  const spectral::Spectrum irradiance =
      d65.scaled(1.5 / d65.value_at(560.0), "W m-2 nm-1").renamed("board_irradiance");
  const ChessboardSpec board;
  struct Assembly {
    const char* name;
    const SimulatedCamera* camera;
    const MirrorView* view;
  };
  for (const Assembly& assembly :
       {Assembly{"sky", &rig.up, &rig.up_view}, Assembly{"ground", &rig.down, &rig.down_view}}) {
    const auto poses = chessboard_poses_around_mirror(assembly.view->mirror.apex_position_m,
                                                      assembly.view->mirror.facing_up, target.poses,
                                                      derived_seed(settings.seed, assembly.name));
    for (std::size_t k = 0; k < poses.size(); ++k) {
      const ChessboardScene scene(board, poses[k], irradiance);
      const std::string stem = std::string("target-") + assembly.name + "-" + std::to_string(k);
      RenderOptions options{.samples_per_axis = assembly.camera->samples_per_axis,
                            .seed = derived_seed(settings.seed, stem),
                            .threads = settings.threads,
                            .incidence_table_size = 19};
      const ElectronRateImage rates =
          render_mirror_view(*assembly.view, scene, assembly.camera->sensor, options);
      const double exposure_s =
          metered_exposure_s(rates.rate_e_per_s, assembly.camera->sensor.full_well_e);
      const RawFrame frame =
          expose_rates(*assembly.camera, rates, exposure_s,
                       derived_seed(settings.seed, stem + "-noise"), settings.threads);
      nlohmann::json corners = nlohmann::json::array();
      for (const Vec3& c : scene.inner_corners_m())
        corners.push_back({c.x, c.y, c.z});
      nlohmann::json truth{
          {"board",
           {{"inner_corners", {board.inner_corners_x, board.inner_corners_y}},
            {"square_m", board.square_m},
            {"centre_m", {poses[k].centre_m.x, poses[k].centre_m.y, poses[k].centre_m.z}},
            {"inner_corners_rig_m", corners}}},
          {"optics", mirror_view_json(*assembly.view)},
          {"render", stats_json(rates.stats)}};
      manifest["frames"].push_back(write_frame(out_dir, {.stem = stem,
                                                         .kind = "target",
                                                         .camera = assembly.camera,
                                                         .frame = &frame,
                                                         .time = settings.time,
                                                         .truth = truth,
                                                         .preview = settings.previews}));
    }
  }
  manifest["timing_s"]["total"] = seconds_since(total_start);
  write_manifest(out_dir, manifest);
  return manifest;
}

nlohmann::json simulate_day(const VirtualRig& base_rig, const SimulationSettings& settings,
                            const DaySettings& day, const fs::path& out_dir) {
  const auto total_start = std::chrono::steady_clock::now();
  prepare_output(out_dir);
  const VirtualRig rig = scaled_rig(base_rig, settings.scale);
  nlohmann::json manifest = manifest_header("day", rig, settings);
  if (!(day.interval_min >= 1.0)) {
    throw Error({.field = "interval_min", .expected = "at least 1 minute"}, "invalid interval");
  }
  if (!(day.exposure_s >= 0.0 && day.exposure_s <= 30.0)) {
    throw Error({.field = "exposure_s", .expected = "0 (metered) or a shutter time up to 30 s"},
                "invalid exposure");
  }
  sun::CivilTime midnight = settings.time;
  midnight.hour = 0;
  midnight.minute = 0;
  midnight.second = 0.0;
  const sun::SolarPosition noon = solar_position_at(rig, settings.time);
  if (!noon.sunrise_h || !noon.sunset_h) {
    throw Error({.field = "time", .expected = "a day on which the sun rises and sets"},
                "polar day or night at the simulated site");
  }
  // The rig turned by its attitude error (rig_attitude.hpp); the site and the truth attitude
  // go into the manifest (the site is what a session's GNSS would record).
  const MirrorView sky_view = rotated_mirror_view(rig.up_view, rig_to_world(day.rig_attitude));
  const auto& site = *rig.config.gnss.position;
  manifest["site"] = {{"latitude_deg", site.latitude_deg},
                      {"longitude_deg", site.longitude_deg},
                      {"height_m", site.height_m}};
  manifest["rig_attitude"] = {{"heading_deg", day.rig_attitude.heading_deg},
                              {"pitch_deg", day.rig_attitude.pitch_deg},
                              {"roll_deg", day.rig_attitude.roll_deg}};
  // From 15 minutes before sunrise (the sun below the horizon) to 15 minutes after sunset.
  int index = 0;
  for (double hour = *noon.sunrise_h - 0.25; hour <= *noon.sunset_h + 0.25;
       hour += day.interval_min / 60.0) {
    sun::CivilTime time = midnight;
    time.hour = static_cast<int>(std::floor(hour));
    time.minute = static_cast<int>(std::floor((hour - time.hour) * 60.0));
    time.second = std::floor(((hour - time.hour) * 60.0 - time.minute) * 60.0);
    const sun::SolarPosition position = solar_position_at(rig, time);
    const World world(world_for_instant(rig, time, settings));
    const std::string stem = "day-" + std::to_string(index++);
    RenderOptions options{.samples_per_axis = rig.up.samples_per_axis,
                          .seed = derived_seed(settings.seed, stem),
                          .threads = settings.threads,
                          .incidence_table_size = 19};
    const ElectronRateImage rates = render_mirror_view(sky_view, world, rig.up.sensor, options);
    const double exposure_s =
        day.exposure_s > 0.0 ? day.exposure_s
                             : metered_exposure_s(rates.rate_e_per_s, rig.up.sensor.full_well_e);
    const RawFrame frame = expose_rates(
        rig.up, rates, exposure_s, derived_seed(settings.seed, stem + "-noise"), settings.threads);
    const Vec3 d = world.sun_direction_enu();
    nlohmann::json truth{{"sun",
                          {{"zenith_deg", position.zenith_deg},
                           {"azimuth_deg", position.azimuth_deg},
                           {"direction_enu", {d.x, d.y, d.z}}}},
                         {"local_time_h", hour},
                         {"rig_attitude", manifest["rig_attitude"]},
                         {"optics", mirror_view_json(sky_view)},
                         {"render", stats_json(rates.stats)}};
    manifest["frames"].push_back(write_frame(out_dir, {.stem = stem,
                                                       .kind = "day",
                                                       .camera = &rig.up,
                                                       .frame = &frame,
                                                       .time = time,
                                                       .truth = truth,
                                                       .preview = settings.previews}));
  }
  manifest["timing_s"]["total"] = seconds_since(total_start);
  write_manifest(out_dir, manifest);
  return manifest;
}

}  // namespace rv::sim

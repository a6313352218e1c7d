#include "rv/bundle/capture_context.hpp"

#include "rv/core/error.hpp"
#include "rv/firmware/rig_config.hpp"
#include "rv/firmware/session_reader.hpp"

namespace rv::bundle {

namespace fs = std::filesystem;

CaptureContext read_capture_context(const fs::path& session_dir, std::int64_t capture_id) {
  const fs::path file = session_dir / "session.sqlite";
  if (!fs::is_regular_file(file))
    throw Error({.file = file.string(), .expected = "a session database"}, "no session here");
  const firmware::SessionReader session = firmware::SessionReader::open(session_dir);
  CaptureContext c;
  c.session_dir = session_dir;
  c.capture_id = capture_id;
  c.rig_file = session_dir / "rig.toml";
  const auto capture = session.capture(capture_id);
  if (!capture)
    throw Error({.file = file.string(),
                 .field = "capture",
                 .expected = "a capture of this session",
                 .got = std::to_string(capture_id)},
                "no such capture");
  c.state = capture->state;
  if (c.state != "complete")
    throw Error(
        {.file = file.string(), .field = "captures.state", .expected = "complete", .got = c.state},
        "capture " + std::to_string(capture_id) + " is not complete");
  const auto sensors = session.capture_sensors(capture_id);
  if (!sensors)
    throw Error({.file = file.string(),
                 .field = "capture_sensors",
                 .expected = "the sensors chosen for the capture",
                 .got = "no row for capture " + std::to_string(capture_id)},
                "capture without its time and sensors");
  c.utc_ns = sensors->capture_utc_ns;
  c.utc_source = sensors->utc_source;
  c.utc_uncertainty_ns = sensors->utc_uncertainty_ns;
  c.met_age_ns = sensors->met_age_ns;
  c.met_stale = sensors->met_stale;
  if (!sensors->met_values.empty()) {
    try {
      c.met = nlohmann::json::parse(sensors->met_values);
    } catch (const nlohmann::json::exception& e) {
      throw Error({.file = file.string(),
                   .field = "capture_sensors.met_values",
                   .expected = "a JSON object",
                   .got = e.what()},
                  "damaged met values");
    }
  }
  if (sensors->gnss_sample_id) {
    const auto fix = session.gnss_position(*sensors->gnss_sample_id);
    if (fix && fix->latitude_deg && fix->longitude_deg) {
      CaptureSite site;
      site.latitude_deg = *fix->latitude_deg;
      site.longitude_deg = *fix->longitude_deg;
      if (fix->ellipsoidal_height_m) {
        site.height_m = *fix->ellipsoidal_height_m;
        site.height_reference = "ellipsoid";
      } else if (fix->altitude_msl_m) {
        site.height_m = *fix->altitude_msl_m;
        site.height_reference = "msl";
      } else {
        site.height_reference = "unknown (0 m assumed)";
      }
      site.age_ns = sensors->gnss_age_ns;
      site.stale = sensors->gnss_stale;
      c.site = site;
    }
  }
  // Roles from the session's copy of the rig file.
  const firmware::RigConfig rig = firmware::load_rig_config(c.rig_file);
  for (const firmware::StoredCameraRow& row : session.cameras(capture_id)) {
    if (row.download_state != "stored" || !row.file_name || row.file_name->empty())
      continue;
    for (const firmware::CameraConfig& cam : rig.cameras)
      if (cam.id == row.camera_id)
        c.images_by_role[std::string(firmware::to_string(cam.role))] =
            session_dir / "captures" / std::to_string(capture_id) / *row.file_name;
  }
  return c;
}

}  // namespace rv::bundle

// The JSON form of a rig configuration: what `rigd --check-config --json` prints and what
// sessions record next to the copy of the rig file. Keys and names match the TOML file.
#include <array>
#include <cstdio>

#include "rv/firmware/rig_config.hpp"

#include "camera_model_config.hpp"

namespace rv::firmware {

std::string_view to_string(CameraRole role) noexcept {
  switch (role) {
    case CameraRole::up:
      return "up";
    case CameraRole::down:
      return "down";
    case CameraRole::range:
      return "range";
  }
  return "?";
}

std::string_view to_string(CameraDriver driver) noexcept {
  switch (driver) {
    case CameraDriver::gphoto2:
      return "gphoto2";
    case CameraDriver::card:
      return "card";
    case CameraDriver::sim:
      return "sim";
  }
  return "?";
}

std::string_view to_string(GpioDriver driver) noexcept {
  return driver == GpioDriver::gpiod ? "gpiod" : "sim";
}

std::string_view to_string(GnssSource source) noexcept {
  switch (source) {
    case GnssSource::none:
      return "none";
    case GnssSource::gpsd:
      return "gpsd";
    case GnssSource::nmea_serial:
      return "nmea-serial";
    case GnssSource::sim:
      return "sim";
  }
  return "?";
}

std::string_view to_string(MetSource source) noexcept {
  switch (source) {
    case MetSource::none:
      return "none";
    case MetSource::wxt_serial:
      return "wxt-serial";
    case MetSource::nmea_serial:
      return "nmea-serial";
    case MetSource::sim:
      return "sim";
  }
  return "?";
}

namespace {

template <typename T>
nlohmann::json or_null(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

nlohmann::json mirror_json(const MirrorConfig& mirror) {
  return {{"focal_parameter_mm", mirror.focal_parameter_mm},
          {"rim_radius_mm", mirror.rim_radius_mm},
          {"camera_distance_mm", mirror.camera_distance_mm}};
}

nlohmann::json camera_json(const CameraConfig& camera) {
  return {{"id", camera.id},
          {"role", to_string(camera.role)},
          {"driver", to_string(camera.driver)},
          {"model", camera.model},
          {"port", or_null(camera.port)},
          {"serial", or_null(camera.serial)},
          {"shutter_lag_ms", camera.shutter_lag_ms},
          {"wake_line", camera.lines.wake},
          {"release_line", camera.lines.release},
          {"sync_line", or_null(camera.lines.sync)},
          {"optics", camera.optics ? detail::to_json(*camera.optics) : nlohmann::json(nullptr)},
          {"simulation",
           camera.simulation ? detail::to_json(*camera.simulation) : nlohmann::json(nullptr)}};
}

nlohmann::json gnss_json(const GnssConfig& gnss) {
  nlohmann::json json{{"source", to_string(gnss.source)}};
  switch (gnss.source) {
    case GnssSource::none:
      break;
    case GnssSource::gpsd:
      json["host"] = gnss.host;
      json["port"] = gnss.port;
      break;
    case GnssSource::nmea_serial:
      json["device"] = gnss.device;
      json["baud"] = gnss.baud;
      break;
    case GnssSource::sim:
      if (gnss.position) {
        json["latitude_deg"] = gnss.position->latitude_deg;
        json["longitude_deg"] = gnss.position->longitude_deg;
        json["height_m"] = gnss.position->height_m;
      }
      break;
  }
  return json;
}

nlohmann::json met_json(const MetConfig& met) {
  nlohmann::json json{{"source", to_string(met.source)}};
  if (met.source == MetSource::wxt_serial || met.source == MetSource::nmea_serial) {
    json["device"] = met.device;
    json["baud"] = met.baud;
  }
  return json;
}

std::string mode_text(unsigned mode) {
  std::array<char, 8> text{};
  std::snprintf(text.data(), text.size(), "%04o", mode & 0777u);
  return text.data();
}

}  // namespace

nlohmann::json to_json(const RigConfig& config) {
  nlohmann::json targets = nlohmann::json::object();
  for (const auto& target : config.targets)
    targets[target.name] = {{"latitude_deg", target.latitude_deg},
                            {"longitude_deg", target.longitude_deg},
                            {"height_m", target.height_m}};
  nlohmann::json cameras = nlohmann::json::array();
  for (const auto& camera : config.cameras)
    cameras.push_back(camera_json(camera));
  return {
      {"format_version", config.format_version},
      {"id", config.id},
      {"name", config.name},
      {"source_file", config.source_file.string()},
      {"gpio",
       {{"driver", to_string(config.gpio.driver)},
        {"chip", config.gpio.chip},
        {"trigger_line", config.gpio.trigger_line},
        {"debounce_ms", config.gpio.debounce_ms},
        {"status_led_line", or_null(config.gpio.status_led_line)},
        {"buzzer_line", or_null(config.gpio.buzzer_line)}}},
      {"timing",
       {{"window_ms", config.timing.window_ms},
        {"wake_lead_ms", config.timing.wake_lead_ms},
        {"lag_compensation", config.timing.lag_compensation},
        {"max_compensation_ms", config.timing.max_compensation_ms}}},
      {"cameras", cameras},
      {"sensors", {{"gnss", gnss_json(config.gnss)}, {"met", met_json(config.met)}}},
      {"targets", targets},
      {"mirrors",
       {{"up", mirror_json(config.mirror_up)}, {"down", mirror_json(config.mirror_down)}}},
      {"control",
       {{"socket", config.control.socket.string()},
        {"mode", mode_text(config.control.mode)},
        {"group", or_null(config.control.group)}}},
      {"session", {{"store_dir", config.session_store.string()}}},
  };
}

}  // namespace rv::firmware

// Reading a rig file: first every value with its own type and range (TomlTable does those),
// then unknown keys (finish()), then the rules that relate several fields, each reported at
// the line of the value that breaks it. docs/formats/rig-config.md lists the same rules.
#include "rv/firmware/rig_config.hpp"

#include <sys/un.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>

#include "camera_model_config.hpp"
#include "rv/core/error.hpp"
#include "rv/core/toml_reader.hpp"

namespace rv::firmware {
namespace {

namespace fs = std::filesystem;
using rv::NumberRange;
using rv::TomlTable;

constexpr std::int64_t kMaxLineOffset = 65535;  // a sanity bound; the chip checks the real one
constexpr std::array kBaudRates{1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200};

// Where values that the cross-field rules talk about were found.
struct LineUse {
  unsigned offset;
  ErrorContext where;
};

struct Locations {
  std::vector<LineUse> lines;
  std::vector<ErrorContext> camera_tables;  // parallel to RigConfig::cameras
  std::vector<ErrorContext> camera_roles;
  std::vector<ErrorContext> camera_ports;  // field empty when absent
  std::vector<ErrorContext> camera_serials;
  ErrorContext cameras_table;
  ErrorContext lag_compensation;
  ErrorContext gnss_device;
  ErrorContext met_device;
  ErrorContext socket;
};

std::string where_text(const ErrorContext& where) {
  return "'" + where.field + "' (line " + std::to_string(where.line.value_or(0)) + ")";
}

// Identifiers name sessions and directories, so they stay portable.
bool is_identifier(std::string_view text) {
  return !text.empty() && text.size() <= 64 && text.front() != '-' &&
         std::all_of(text.begin(), text.end(), [](char c) {
           return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
         });
}
constexpr const char* kIdentifierRule =
    "1 to 64 characters of a-z, 0-9, '_' and '-', not starting with '-'";

std::string read_identifier(const TomlTable& table, std::string_view key) {
  auto text = table.required<std::string>(key);
  if (!is_identifier(text)) {
    table.fail(key, "invalid identifier", kIdentifierRule, quote_for_message(text));
  }
  return text;
}

std::string read_nonempty(const TomlTable& table, std::string_view key) {
  auto text = table.required<std::string>(key);
  if (text.empty())
    table.fail(key, "empty string", "a non-empty string");
  return text;
}

unsigned read_line(const TomlTable& table, std::string_view key, Locations& locations) {
  const auto offset = static_cast<unsigned>(table.required_int(key, 0, kMaxLineOffset));
  locations.lines.push_back({offset, table.context(key)});
  return offset;
}

std::optional<unsigned> read_optional_line(const TomlTable& table, std::string_view key,
                                           Locations& locations) {
  if (!table.contains(key)) {
    (void)table.optional<std::int64_t>(key);  // a known key, even when absent
    return std::nullopt;
  }
  return read_line(table, key, locations);
}

fs::path resolve(const fs::path& base_directory, const std::string& text) {
  const fs::path path(text);
  return path.is_relative() ? (base_directory / path).lexically_normal() : path;
}

std::string read_device(const TomlTable& table, ErrorContext& where) {
  auto device = read_nonempty(table, "device");
  if (device.front() != '/') {
    table.fail("device", "not an absolute path", "a device such as /dev/ttyUSB0",
               quote_for_message(device));
  }
  where = table.context("device");
  return device;
}

int read_baud(const TomlTable& table, int default_baud) {
  const auto baud = table.optional<int>("baud", default_baud);
  if (std::find(kBaudRates.begin(), kBaudRates.end(), baud) == kBaudRates.end()) {
    table.fail("baud", "unsupported baud rate",
               "one of 1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200", std::to_string(baud));
  }
  return baud;
}

// Keys that only some sources use: present with another source, they are an error.
void forbid_other_sources(const TomlTable& table, std::string_view source,
                          const std::map<std::string_view, std::vector<std::string_view>>& users) {
  for (const auto& [key, sources] : users) {
    if (std::find(sources.begin(), sources.end(), source) != sources.end())
      continue;
    std::string reason = "used only when source is";
    for (std::size_t i = 0; i < sources.size(); ++i) {
      reason += std::string(i ? " or '" : " '") + std::string(sources[i]) + "'";
    }
    table.forbid(key, reason + ", not '" + std::string(source) + "'");
  }
}

GpioConfig read_gpio(const TomlTable& table, Locations& locations) {
  GpioConfig gpio;
  gpio.driver = table.optional_choice("driver", "gpiod", {"gpiod", "sim"}) == "sim"
                    ? GpioDriver::sim
                    : GpioDriver::gpiod;
  gpio.chip = read_nonempty(table, "chip");
  gpio.trigger_line = read_line(table, "trigger_line", locations);
  gpio.debounce_ms = table.optional_double("debounce_ms", 20.0, NumberRange::closed(0, 1000, "ms"));
  gpio.status_led_line = read_optional_line(table, "status_led_line", locations);
  gpio.buzzer_line = read_optional_line(table, "buzzer_line", locations);
  return gpio;
}

TimingConfig read_timing(const std::optional<TomlTable>& table, Locations& locations) {
  TimingConfig timing;
  if (!table)
    return timing;
  timing.window_ms = table->optional_double("window_ms", 35.0, NumberRange::positive(1000, "ms"));
  timing.wake_lead_ms =
      table->optional_double("wake_lead_ms", 500.0, NumberRange::closed(0, 10000, "ms"));
  timing.lag_compensation = table->optional<bool>("lag_compensation", false);
  locations.lag_compensation = table->context("lag_compensation");
  timing.max_compensation_ms =
      table->optional_double("max_compensation_ms", 100.0, NumberRange::closed(0, 1000, "ms"));
  return timing;
}

CameraConfig read_camera(const std::string& id, const TomlTable& table, Locations& locations) {
  CameraConfig camera;
  camera.id = id;
  locations.camera_tables.push_back(table.context());
  const std::string role = table.required_choice("role", {"up", "down", "range"});
  camera.role = role == "up"     ? CameraRole::up
                : role == "down" ? CameraRole::down
                                 : CameraRole::range;
  locations.camera_roles.push_back(table.context("role"));
  const std::string driver = table.required_choice("driver", {"gphoto2", "card", "sim"});
  camera.driver = driver == "sim"    ? CameraDriver::sim
                  : driver == "card" ? CameraDriver::card
                                     : CameraDriver::gphoto2;
  camera.model = read_nonempty(table, "model");
  if (camera.driver != CameraDriver::gphoto2) {
    table.forbid("port", "used only by the gphoto2 driver, not by '" + driver + "'");
  }
  if (camera.driver == CameraDriver::card && !table.optional<std::string>("serial")) {
    // rview ingest tells the card's files from the other cameras' by the EXIF serial.
    table.fail("serial", "missing",
               "the body's serial number: rview ingest finds a card camera's images by it");
  }
  camera.port = table.optional<std::string>("port");
  camera.serial = table.optional<std::string>("serial");
  locations.camera_ports.push_back(camera.port ? table.context("port") : ErrorContext{});
  locations.camera_serials.push_back(camera.serial ? table.context("serial") : ErrorContext{});
  if ((camera.port && camera.port->empty()) || (camera.serial && camera.serial->empty())) {
    table.fail(camera.port && camera.port->empty() ? "port" : "serial", "empty string",
               "a non-empty string");
  }
  camera.shutter_lag_ms =
      table.required_double("shutter_lag_ms", NumberRange::closed(0, 2000, "ms"));
  camera.lines.wake = read_line(table, "wake_line", locations);
  camera.lines.release = read_line(table, "release_line", locations);
  camera.lines.sync = read_optional_line(table, "sync_line", locations);
  if (const auto optics = table.optional_table("optics")) {
    camera.optics = detail::read_camera_optics(*optics);
  }
  if (camera.driver != CameraDriver::sim) {
    table.forbid("simulation", "simulated sensor truth belongs to sim cameras only");
  }
  if (const auto simulation = table.optional_table("simulation")) {
    camera.simulation = detail::read_camera_simulation(*simulation);
  }
  return camera;
}

GnssConfig read_gnss(const TomlTable& table, Locations& locations) {
  GnssConfig gnss;
  const std::string source =
      table.required_choice("source", {"none", "gpsd", "nmea-serial", "sim"});
  forbid_other_sources(table, source,
                       {{"device", {"nmea-serial"}},
                        {"baud", {"nmea-serial"}},
                        {"host", {"gpsd"}},
                        {"port", {"gpsd"}},
                        {"latitude_deg", {"sim"}},
                        {"longitude_deg", {"sim"}},
                        {"height_m", {"sim"}}});
  if (source == "gpsd") {
    gnss.source = GnssSource::gpsd;
    gnss.host = table.optional<std::string>("host", "localhost");
    if (gnss.host.empty())
      table.fail("host", "empty string", "a host name or address");
    gnss.port = static_cast<int>(table.optional_int("port", 2947, 1, 65535));
  } else if (source == "nmea-serial") {
    gnss.source = GnssSource::nmea_serial;
    gnss.device = read_device(table, locations.gnss_device);
    gnss.baud = read_baud(table, 4800);
  } else if (source == "sim") {
    gnss.source = GnssSource::sim;
    gnss.position = SimulatedPosition{
        table.required_double("latitude_deg", NumberRange::closed(-90, 90, "deg")),
        table.required_double("longitude_deg", NumberRange::closed(-180, 180, "deg")),
        table.required_double("height_m", NumberRange::closed(-500, 9000, "m"))};
  }
  return gnss;
}

MetConfig read_met(const TomlTable& table, Locations& locations) {
  MetConfig met;
  const std::string source =
      table.required_choice("source", {"none", "wxt-serial", "nmea-serial", "sim"});
  forbid_other_sources(
      table, source,
      {{"device", {"wxt-serial", "nmea-serial"}}, {"baud", {"wxt-serial", "nmea-serial"}}});
  if (source == "wxt-serial" || source == "nmea-serial") {
    const bool wxt = source == "wxt-serial";
    met.source = wxt ? MetSource::wxt_serial : MetSource::nmea_serial;
    met.device = read_device(table, locations.met_device);
    met.baud = read_baud(table, wxt ? 19200 : 4800);  // the WXT5x0 factory setting is 19200
  } else {
    met.source = source == "sim" ? MetSource::sim : MetSource::none;
  }
  return met;
}

std::string format_mm(double value) {
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), "%g mm", value);
  return text.data();
}

MirrorConfig read_mirror(const TomlTable& table) {
  MirrorConfig mirror;
  mirror.focal_parameter_mm =
      table.required_double("focal_parameter_mm", NumberRange::positive(1000, "mm"));
  mirror.rim_radius_mm = table.required_double("rim_radius_mm", NumberRange::positive(1000, "mm"));
  mirror.camera_distance_mm =
      table.required_double("camera_distance_mm", NumberRange::positive(100000, "mm"));
  const double rim_height_mm =
      mirror.rim_radius_mm * mirror.rim_radius_mm / (2.0 * mirror.focal_parameter_mm);
  if (mirror.camera_distance_mm <= rim_height_mm) {
    table.fail("camera_distance_mm", "camera inside the mirror",
               "more than the rim height r^2/(2p) = " + format_mm(rim_height_mm),
               format_mm(mirror.camera_distance_mm));
  }
  return mirror;
}

unsigned parse_mode(const TomlTable& table) {
  const auto text = table.optional<std::string>("mode", "0660");
  const bool octal =
      (text.size() == 3 || text.size() == 4) &&
      std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '7'; }) &&
      (text.size() == 3 || text.front() == '0');
  if (!octal) {
    table.fail("mode", "invalid permission bits", "an octal string such as \"0660\"",
               quote_for_message(text));
  }
  const auto mode = static_cast<unsigned>(std::stoul(text, nullptr, 8));
  if ((mode & 0002u) != 0) {
    table.fail("mode", "socket writable by everyone", "no write permission for others",
               quote_for_message(text));
  }
  return mode;
}

ControlConfig read_control(const std::optional<TomlTable>& table, const fs::path& base,
                           Locations& locations) {
  ControlConfig control;
  if (!table)
    return control;
  if (auto socket = table->optional<std::string>("socket")) {
    if (socket->empty())
      table->fail("socket", "empty string", "a socket path");
    control.socket = resolve(base, *socket);
  }
  locations.socket = table->context("socket");
  control.mode = parse_mode(*table);
  control.group = table->optional<std::string>("group");
  if (control.group && control.group->empty())
    table->fail("group", "empty string", "a group name");
  return control;
}

[[noreturn]] void fail_at(ErrorContext where, std::string description, std::string expected = {}) {
  where.expected = std::move(expected);
  throw Error(std::move(where), std::move(description));
}

void check_roles(const RigConfig& config, const Locations& locations) {
  for (std::size_t i = 0; i < config.cameras.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (config.cameras[j].role == config.cameras[i].role) {
        fail_at(locations.camera_roles[i],
                "role '" + std::string(to_string(config.cameras[i].role)) +
                    "' is already taken by camera '" + config.cameras[j].id + "' (line " +
                    std::to_string(locations.camera_roles[j].line.value_or(0)) + ")",
                "exactly one camera per role");
      }
    }
  }
  for (const CameraRole role : {CameraRole::up, CameraRole::down, CameraRole::range}) {
    const bool found = std::any_of(config.cameras.begin(), config.cameras.end(),
                                   [role](const CameraConfig& c) { return c.role == role; });
    if (!found) {
      fail_at(locations.cameras_table, "no camera has role '" + std::string(to_string(role)) + "'",
              "exactly one camera for each of up, down, range");
    }
  }
}

void check_identities(const RigConfig& config, const Locations& locations) {
  for (std::size_t i = 0; i < config.cameras.size(); ++i) {
    const CameraConfig& camera = config.cameras[i];
    if (camera.driver == CameraDriver::gphoto2 && !camera.port && !camera.serial) {
      ErrorContext where = locations.camera_tables[i];
      fail_at(where, "a gphoto2 camera needs 'port' or 'serial' to be told apart from the others",
              "port = \"usb:BUS,DEV\" or serial = \"...\"");
    }
    for (std::size_t j = 0; j < i; ++j) {
      const CameraConfig& other = config.cameras[j];
      if (camera.port && camera.port == other.port) {
        fail_at(locations.camera_ports[i], "port '" + *camera.port + "' is already used by " +
                                               where_text(locations.camera_ports[j]));
      }
      if (camera.serial && camera.serial == other.serial) {
        fail_at(locations.camera_serials[i], "serial '" + *camera.serial + "' is already used by " +
                                                 where_text(locations.camera_serials[j]));
      }
    }
  }
}

void check_lines(const RigConfig& config, const Locations& locations) {
  // In file order, so that the later of two uses is the one reported.
  std::vector<LineUse> lines = locations.lines;
  std::stable_sort(lines.begin(), lines.end(), [](const LineUse& a, const LineUse& b) {
    return std::pair(a.where.line.value_or(0), a.where.column.value_or(0)) <
           std::pair(b.where.line.value_or(0), b.where.column.value_or(0));
  });
  for (std::size_t i = 0; i < lines.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (lines[i].offset == lines[j].offset) {
        fail_at(lines[i].where,
                "GPIO line " + std::to_string(lines[i].offset) + " is already used by " +
                    where_text(lines[j].where),
                "a line of its own");
      }
    }
  }
  if (!config.timing.lag_compensation)
    return;
  for (std::size_t i = 0; i < config.cameras.size(); ++i) {
    if (!config.cameras[i].lines.sync) {
      ErrorContext where = locations.camera_tables[i];
      where.field += ".sync_line";
      fail_at(where,
              "missing sync line: lag compensation is on (timing.lag_compensation, line " +
                  std::to_string(locations.lag_compensation.line.value_or(0)) +
                  ") and learns each camera's lag from its sync edges",
              "a sync_line for every camera, or lag_compensation = false");
    }
  }
}

void check_sensors_and_paths(const RigConfig& config, const Locations& locations) {
  if (!config.gnss.device.empty() && config.gnss.device == config.met.device) {
    fail_at(locations.met_device,
            "device '" + config.met.device + "' is already used by " +
                where_text(locations.gnss_device),
            "a serial device of its own");
  }
  // The kernel's limit on a UNIX socket path (sun_path, including the terminating NUL).
  constexpr std::size_t kMaxSocketPath = sizeof(sockaddr_un::sun_path) - 1;
  if (config.control.socket.string().size() > kMaxSocketPath) {
    ErrorContext where = locations.socket;
    where.got = std::to_string(config.control.socket.string().size()) + " bytes ('" +
                config.control.socket.string() + "')";
    fail_at(where, "socket path too long",
            "at most " + std::to_string(kMaxSocketPath) + " bytes once resolved");
  }
}

RigConfig read_rig(const TomlTable& root, const fs::path& file) {
  RigConfig config;
  Locations locations;
  config.source_file = file;
  const fs::path base = file.parent_path();
  config.format_version = root.required<int>("format_version");
  if (config.format_version != kRigFormatVersion) {
    root.fail("format_version", "unsupported rig file version", std::to_string(kRigFormatVersion),
              std::to_string(config.format_version));
  }
  config.id = read_identifier(root, "id");
  config.name = read_nonempty(root, "name");
  config.gpio = read_gpio(root.table("gpio"), locations);
  config.timing = read_timing(root.optional_table("timing"), locations);

  const TomlTable cameras = root.table("cameras");
  locations.cameras_table = cameras.context();
  for (const auto& [id, table] : cameras.subtables()) {
    if (!is_identifier(id)) {
      ErrorContext where = table.context();
      where.got = quote_for_message(id);
      fail_at(where, "invalid camera name", kIdentifierRule);
    }
    config.cameras.push_back(read_camera(id, table, locations));
  }

  const TomlTable sensors = root.table("sensors");
  config.gnss = read_gnss(sensors.table("gnss"), locations);
  config.met = read_met(sensors.table("met"), locations);

  if (const auto targets = root.optional_table("targets")) {
    for (const auto& [name, table] : targets->subtables()) {
      if (!is_identifier(name)) {
        ErrorContext where = table.context();
        where.got = quote_for_message(name);
        fail_at(where, "invalid target name", kIdentifierRule);
      }
      TargetPoint target;
      target.name = name;
      target.latitude_deg =
          table.required_double("latitude_deg", NumberRange::closed(-90, 90, "deg"));
      target.longitude_deg =
          table.required_double("longitude_deg", NumberRange::closed(-180, 180, "deg"));
      target.height_m =
          table.optional_double("height_m", 0.0, NumberRange::closed(-500, 9000, "m"));
      config.targets.push_back(std::move(target));
    }
  }

  const TomlTable mirrors = root.table("mirrors");
  config.mirror_up = read_mirror(mirrors.table("up"));
  config.mirror_down = read_mirror(mirrors.table("down"));

  config.control = read_control(root.optional_table("control"), base, locations);
  if (const auto session = root.optional_table("session")) {
    if (auto store = session->optional<std::string>("store_dir")) {
      if (store->empty())
        session->fail("store_dir", "empty string", "a directory");
      config.session_store = resolve(base, *store);
    }
  }

  root.finish();  // unknown keys before the rules, so a misspelt key is named as such
  check_roles(config, locations);
  check_identities(config, locations);
  check_lines(config, locations);
  check_sensors_and_paths(config, locations);
  return config;
}

}  // namespace

const CameraConfig& RigConfig::camera(CameraRole role) const {
  for (const auto& camera : cameras) {
    if (camera.role == role)
      return camera;
  }
  throw Error("rig '" + id + "' has no camera with role '" + std::string(to_string(role)) + "'");
}

RigConfig parse_rig_config(std::string_view text, const fs::path& file_name) {
  return read_rig(TomlTable::parse_string(text, file_name.string()), file_name);
}

RigConfig load_rig_config(const fs::path& path) {
  return read_rig(TomlTable::parse_file(path), path);
}

}  // namespace rv::firmware

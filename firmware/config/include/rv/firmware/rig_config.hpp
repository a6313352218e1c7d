#pragma once
// The model of one rig file (rigs/NAME.toml): which cameras the rig has and what each looks
// through, how they are wired to the GPIO chip, the timing rules of a capture, where position,
// time and weather come from, the nominal mirror geometry, and where rigd listens and stores
// sessions. docs/formats/rig-config.md documents every key; load_rig_config() checks every
// rule listed there and reports the first violation as "FILE:LINE:COL: field 'F': ...".
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rv::firmware {

inline constexpr int kRigFormatVersion = 1;

// What a camera photographs: the sky mirror (up), the ground mirror (down), or the scene at
// range. A rig has exactly one camera of each role.
enum class CameraRole { up, down, range };
enum class CameraDriver { gphoto2, card, sim };
enum class GpioDriver { gpiod, sim };
enum class GnssSource { none, gpsd, nmea_serial, sim };
enum class MetSource { none, wxt_serial, nmea_serial, sim };

// Names as written in rig files ("nmea-serial", ...).
std::string_view to_string(CameraRole role) noexcept;
std::string_view to_string(CameraDriver driver) noexcept;
std::string_view to_string(GpioDriver driver) noexcept;
std::string_view to_string(GnssSource source) noexcept;
std::string_view to_string(MetSource source) noexcept;

// Line offsets on the rig's GPIO chip (libgpiod numbering).
struct CameraLines {
  unsigned wake = 0;             // output: half-press, wakes the camera's meter
  unsigned release = 0;          // output: full press, fires the shutter
  std::optional<unsigned> sync;  // input: flash X-contact, marks the start of exposure
};

// [cameras.NAME.optics]: the camera's imaging facts, known from the data sheet (a real rig
// may omit them; the simulator and the calibrations use them as nominal values).
struct CameraOptics {
  double focal_length_mm = 0.0;
  double f_number = 0.0;
  std::size_t width_px = 0;
  std::size_t height_px = 0;
  double pixel_pitch_um = 0.0;
  std::string cfa = "RGGB";  // colour of the 2×2 CFA tile, row by row
  int adc_bits = 12;
};

// [cameras.NAME.simulation]: the truth the virtual rig simulates for a sim camera; the
// pipeline never reads these (it must measure them).
struct CameraSimulation {
  std::string sensitivities = "nikon-d70";  // built-in spectral sensitivity table
  double peak_quantum_efficiency = 0.35;
  double full_well_e = 40000.0;
  double read_noise_e = 12.0;
  double dark_current_e_per_s = 0.5;
  double prnu_sigma = 0.008;    // relative per-pixel gain non-uniformity
  double gain_e_per_dn = 10.0;  // conversion gain
  double black_level_dn = 128.0;
  double exposure_error_sigma = 0.02;  // actual/nominal − 1, drawn once per shutter speed
  double vignetting_falloff = 0.0;     // extra radial falloff beyond cos⁴, at the corner
  double decentre_x_mm = 0.0;          // mirror axis offset from the camera axis
  double decentre_y_mm = 0.0;
  double tilt_x_deg = 0.0;  // mirror axis tilt about the camera's x and y
  double tilt_y_deg = 0.0;
  double k1 = 0.0;  // lens radial distortion (Brown–Conrady)
  double k2 = 0.0;
  double occluder_radius_mm = 40.0;  // camera body and mount seen in the mirror
  double mount_arm_radius_mm = 0.0;  // the strut from the camera to the mirror; 0: none
  int samples_per_pixel_axis = 2;    // supersampling: n × n rays per pixel
};

struct CameraConfig {
  std::string id;  // the NAME of [cameras.NAME]
  CameraRole role = CameraRole::up;
  CameraDriver driver = CameraDriver::sim;
  std::string model;                  // e.g. "Nikon D100", as libgphoto2 names it
  std::optional<std::string> port;    // libgphoto2 port ("usb:001,004"); gphoto2 only
  std::optional<std::string> serial;  // serial number the camera reports (required: card)
  double shutter_lag_ms = 0.0;        // nominal release-to-exposure delay
  CameraLines lines;
  std::optional<CameraOptics> optics;          // the virtual rig requires it
  std::optional<CameraSimulation> simulation;  // sim cameras only; the virtual rig requires it
};

struct GpioConfig {
  GpioDriver driver = GpioDriver::gpiod;
  std::string chip;           // "gpiochip0", "/dev/gpiochip0" or a chip label
  unsigned trigger_line = 0;  // input: the technician's trigger button
  double debounce_ms = 20.0;
  std::optional<unsigned> status_led_line;  // output
  std::optional<unsigned> buzzer_line;      // output
};

struct TimingConfig {
  double window_ms = 35.0;             // largest acceptable skew between exposure starts
  double wake_lead_ms = 500.0;         // wake lines asserted this long before the first release
  bool lag_compensation = false;       // release slower cameras earlier (needs sync lines)
  double max_compensation_ms = 100.0;  // bound on how much earlier any camera is released
};

// Fixed position reported by the simulated receiver.
struct SimulatedPosition {
  double latitude_deg = 0.0;   // WGS84
  double longitude_deg = 0.0;  // WGS84
  double height_m = 0.0;       // ellipsoidal
};

struct GnssConfig {
  GnssSource source = GnssSource::none;
  std::string device;                         // nmea-serial: e.g. "/dev/ttyACM0"
  int baud = 4800;                            // nmea-serial
  std::string host = "localhost";             // gpsd
  int port = 2947;                            // gpsd
  std::optional<SimulatedPosition> position;  // sim
};

struct MetConfig {
  MetSource source = MetSource::none;
  std::string device;  // wxt-serial, nmea-serial: e.g. "/dev/ttyUSB0"
  int baud = 0;        // wxt-serial: 19200 by default; nmea-serial: 4800 by default
};

// Nominal paraboloid, z = r^2 / (2 p) from the vertex, p the focal parameter (semi-latus
// rectum, twice the focal length; Nayar's h in "Catadioptric Omnidirectional Camera", CVPR
// 1997). The calibration refines these; they seed the fit and the virtual rig.
struct MirrorConfig {
  double focal_parameter_mm = 0.0;
  double rim_radius_mm = 0.0;
  double camera_distance_mm = 0.0;  // camera's entrance pupil to the mirror vertex, on axis
};

struct ControlConfig {
  std::filesystem::path socket = "/run/renderview/rigd.sock";  // UNIX socket for rigctl
  unsigned mode = 0660;                                        // permission bits
  std::optional<std::string> group;                            // group that owns the socket
};

// A named point the rig looks at (a target board, a vehicle position): geodesic range and
// azimuth from the rig's GNSS fix are reported for it (rigctl sensors, the at-range geometry).
struct TargetPoint {
  std::string name;
  double latitude_deg = 0.0;   // WGS84
  double longitude_deg = 0.0;  // WGS84
  double height_m = 0.0;       // ellipsoidal
};

struct RigConfig {
  int format_version = kRigFormatVersion;
  std::string id;                     // short name used in session names: [a-z0-9_-]
  std::string name;                   // free text
  std::filesystem::path source_file;  // the file this was loaded from
  GpioConfig gpio;
  TimingConfig timing;
  std::vector<CameraConfig> cameras;  // in the file's order; one per role
  GnssConfig gnss;
  MetConfig met;
  std::vector<TargetPoint> targets;  // [targets.NAME], in the file's order; may be empty
  MirrorConfig mirror_up;
  MirrorConfig mirror_down;
  ControlConfig control;
  std::filesystem::path session_store = "/var/lib/renderview/sessions";

  const CameraConfig& camera(CameraRole role) const;  // always present after loading
};

// Reads and validates a rig file. Relative paths in it (socket, session store) are resolved
// against the file's directory. Throws rv::Error naming file, line, column and field.
RigConfig load_rig_config(const std::filesystem::path& path);
// The same from text; `file_name` is used in messages and to resolve relative paths.
RigConfig parse_rig_config(std::string_view text, const std::filesystem::path& file_name);

// Every field, defaults filled in, absent optional values as null; paths as resolved.
nlohmann::json to_json(const RigConfig& config);

}  // namespace rv::firmware

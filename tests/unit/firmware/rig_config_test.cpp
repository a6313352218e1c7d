#include <doctest/doctest.h>

#include <string>
#include <utility>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/firmware/rig_config.hpp"

namespace {

namespace fw = rv::firmware;

// A small valid rig. Each error case edits it; the edited line that breaks a rule carries a
// "#!" comment, and the error must name that line.
constexpr const char* kValidRig = R"(format_version = 1
id = "t"
name = "Test rig"

[gpio]
chip = "gpiochip0"
trigger_line = 1

[timing]
lag_compensation = false

[cameras.sky]
role = "up"
driver = "sim"
model = "Nikon D100"
shutter_lag_ms = 80
wake_line = 10
release_line = 11
sync_line = 12

[cameras.ground]
role = "down"
driver = "sim"
model = "Nikon D100"
shutter_lag_ms = 80
wake_line = 20
release_line = 21
sync_line = 22

[cameras.range]
role = "range"
driver = "sim"
model = "Nikon D1X"
shutter_lag_ms = 58
wake_line = 30
release_line = 31
sync_line = 32

[sensors.gnss]
source = "none"

[sensors.met]
source = "none"

[mirrors.up]
focal_parameter_mm = 20
rim_radius_mm = 25
camera_distance_mm = 700

[mirrors.down]
focal_parameter_mm = 20
rim_radius_mm = 25.0
camera_distance_mm = 700
)";

struct Edit {
  std::string from;  // replaced at its first occurrence; "" appends `to` at the end
  std::string to;
};

struct RuleCase {
  const char* name;
  std::vector<Edit> edits;
  const char* message;  // expected part of what()
};

std::string apply(std::vector<Edit> edits) {
  std::string text = kValidRig;
  for (const auto& edit : edits) {
    if (edit.from.empty()) {
      text += edit.to;
      continue;
    }
    const auto at = text.find(edit.from);
    REQUIRE_MESSAGE(at != std::string::npos, "edit not applicable: ", edit.from);
    text.replace(at, edit.from.size(), edit.to);
  }
  return text;
}

int marked_line(const std::string& text) {
  const auto at = text.find("#!");
  if (at == std::string::npos)
    return 0;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

const std::vector<RuleCase>& rule_cases() {
  static const std::vector<RuleCase> cases{
      {"two cameras with one role",
       {{"role = \"range\"", "role = \"up\" #!"}},
       "field 'cameras.range.role': role 'up' is already taken by camera 'sky' (line 13): "
       "expected exactly one camera per role"},
      {"a role without a camera",
       {{"[cameras.sky]", "[cameras.sky] #!"},
        {"[cameras.range]\nrole = \"range\"\ndriver = \"sim\"\nmodel = \"Nikon D1X\"\n"
         "shutter_lag_ms = 58\nwake_line = 30\nrelease_line = 31\nsync_line = 32\n",
         ""}},
       "field 'cameras': no camera has role 'range': expected exactly one camera for each of up, "
       "down, range"},
      {"a GPIO line used twice",
       {{"wake_line = 20", "wake_line = 10 #!"}},
       "field 'cameras.ground.wake_line': GPIO line 10 is already used by "
       "'cameras.sky.wake_line' (line 17): expected a line of its own"},
      {"wake and release on one line",
       {{"release_line = 11", "release_line = 10 #!"}},
       "GPIO line 10 is already used by 'cameras.sky.wake_line' (line 17)"},
      {"a sync line on the trigger line",
       {{"sync_line = 32", "sync_line = 1 #!"}},
       "GPIO line 1 is already used by 'gpio.trigger_line' (line 7)"},
      {"the buzzer on a camera line",
       {{"trigger_line = 1", "trigger_line = 1\nbuzzer_line = 31"},
        {"release_line = 31", "release_line = 31 #!"}},
       "field 'cameras.range.release_line': GPIO line 31 is already used by 'gpio.buzzer_line'"},
      {"window_ms must be positive",
       {{"lag_compensation = false", "window_ms = 0 #!"}},
       "field 'timing.window_ms': out of range: expected a number in (0, 1000] ms, got 0"},
      {"lag compensation needs every sync line",
       {{"lag_compensation = false", "lag_compensation = true"},
        {"[cameras.ground]", "[cameras.ground] #!"},
        {"sync_line = 22\n", ""}},
       "field 'cameras.ground.sync_line': missing sync line: lag compensation is on "
       "(timing.lag_compensation, line 10)"},
      {"a misspelt table header is named at its own line, not as the table it leaves missing",
       {{"[sensors.gnss]", "[sensor.gnss] #!"}},
       "field 'sensor.gnss': unknown key (did you mean 'sensors.gnss'?)"},
      {"a misspelt key is named before the rules it breaks",
       {{"lag_compensation = false", "lag_compensation = true"},
        {"sync_line = 22", "sync_lin = 22 #!"}},
       "field 'cameras.ground.sync_lin': unknown key (did you mean 'sync_line'?)"},
      {"a gphoto2 camera needs an identity",
       {{"[cameras.range]\nrole = \"range\"\ndriver = \"sim\"",
         "[cameras.range] #!\nrole = \"range\"\ndriver = \"gphoto2\""}},
       "field 'cameras.range': a gphoto2 camera needs 'port' or 'serial'"},
      {"two cameras with one serial",
       {{"model = \"Nikon D100\"", "model = \"Nikon D100\"\nserial = \"2004512\""},
        {"model = \"Nikon D1X\"", "model = \"Nikon D1X\"\nserial = \"2004512\" #!"}},
       "field 'cameras.range.serial': serial '2004512' is already used by 'cameras.sky.serial' "
       "(line 16)"},
      {"two cameras on one port",
       {{"role = \"up\"\ndriver = \"sim\"",
         "role = \"up\"\ndriver = \"gphoto2\"\nport = \"usb:001,004\""},
        {"role = \"down\"\ndriver = \"sim\"",
         "role = \"down\"\ndriver = \"gphoto2\"\nport = \"usb:001,004\" #!"}},
       "field 'cameras.ground.port': port 'usb:001,004' is already used by 'cameras.sky.port'"},
      {"a sim camera has no port",
       {{"model = \"Nikon D1X\"", "model = \"Nikon D1X\"\nport = \"usb:1,2\" #!"}},
       "field 'cameras.range.port': not allowed: used only by the gphoto2 driver"},
      {"a card camera needs its serial (ingest matches its card files by it)",
       {{"[cameras.range]\nrole = \"range\"\ndriver = \"sim\"",
         "[cameras.range] #!\nrole = \"range\"\ndriver = \"card\""}},
       "field 'cameras.range.serial': missing: expected the body's serial number"},
      {"a card camera has no port",
       {{"[cameras.range]\nrole = \"range\"\ndriver = \"sim\"",
         "[cameras.range]\nrole = \"range\"\ndriver = \"card\"\nserial = \"5009213\"\n"
         "port = \"usb:1,2\" #!"}},
       "field 'cameras.range.port': not allowed: used only by the gphoto2 driver, not by 'card'"},
      {"unknown driver",
       {{"[cameras.range]\nrole = \"range\"\ndriver = \"sim\"",
         "[cameras.range]\nrole = \"range\"\ndriver = \"usb\" #!"}},
       "field 'cameras.range.driver': unknown value: expected one of gphoto2, card, sim, got "
       "'usb'"},
      {"unknown role",
       {{"role = \"down\"", "role = \"side\" #!"}},
       "field 'cameras.ground.role': unknown value: expected one of up, down, range, got 'side'"},
      {"camera names are identifiers",
       {{"[cameras.ground]", "[cameras.\"Ground Cam\"] #!"}},
       "field 'cameras.\"Ground Cam\"': invalid camera name"},
      {"gpsd takes no baud",
       {{"source = \"none\"", "source = \"gpsd\"\nbaud = 9600 #!"}},
       "field 'sensors.gnss.baud': not allowed: used only when source is 'nmea-serial', not "
       "'gpsd'"},
      {"nmea-serial needs a device",
       {{"[sensors.gnss]\nsource = \"none\"", "[sensors.gnss] #!\nsource = \"nmea-serial\""}},
       "field 'sensors.gnss.device': missing required key: expected a string"},
      {"devices are absolute paths",
       {{"source = \"none\"", "source = \"nmea-serial\"\ndevice = \"ttyUSB0\" #!"}},
       "field 'sensors.gnss.device': not an absolute path"},
      {"baud rates are standard",
       {{"source = \"none\"",
         "source = \"nmea-serial\"\ndevice = \"/dev/ttyACM0\"\nbaud = 9601 #!"}},
       "field 'sensors.gnss.baud': unsupported baud rate"},
      {"GNSS and met on one serial device",
       {{"source = \"none\"", "source = \"nmea-serial\"\ndevice = \"/dev/ttyUSB0\""},
        {"[sensors.met]\nsource = \"none\"",
         "[sensors.met]\nsource = \"wxt-serial\"\ndevice = \"/dev/ttyUSB0\" #!"}},
       "field 'sensors.met.device': device '/dev/ttyUSB0' is already used by "
       "'sensors.gnss.device'"},
      {"met sim takes no device",
       {{"[sensors.met]\nsource = \"none\"",
         "[sensors.met]\nsource = \"sim\"\ndevice = \"/dev/x\" #!"}},
       "field 'sensors.met.device': not allowed: used only when source is 'wxt-serial' or "
       "'nmea-serial', not 'sim'"},
      {"sim GNSS latitude in range",
       {{"source = \"none\"",
         "source = \"sim\"\nlatitude_deg = 91 #!\nlongitude_deg = 0\nheight_m = 0"}},
       "field 'sensors.gnss.latitude_deg': out of range: expected a number in [-90, 90] deg"},
      {"the camera is outside the mirror",
       {{"camera_distance_mm = 700", "camera_distance_mm = 10 #!"}},
       "field 'mirrors.up.camera_distance_mm': camera inside the mirror"},
      {"a mirror is required",
       {{"[mirrors.down]", "[mirrors.dowm] #!"}},
       "field 'mirrors.down': missing required table (found 'dowm', a misspelling?)"},
      {"the socket is not world-writable",
       {{"", "[control]\nmode = \"0666\" #!\n"}},
       "field 'control.mode': socket writable by everyone"},
      {"socket mode is octal text",
       {{"", "[control]\nmode = \"66x\" #!\n"}},
       "field 'control.mode': invalid permission bits"},
      {"socket path fits sun_path",
       {{"", "[control]\nsocket = \"/" + std::string(120, 's') + "\" #!\n"}},
       "field 'control.socket': socket path too long"},
      {"format version",
       {{"format_version = 1", "format_version = 2 #!"}},
       "field 'format_version': unsupported rig file version: expected 1, got 2"},
      {"rig id is an identifier",
       {{"id = \"t\"", "id = \"Test Rig\" #!"}},
       "field 'id': invalid identifier"},
      {"negative shutter lag",
       {{"shutter_lag_ms = 58", "shutter_lag_ms = -1 #!"}},
       "field 'cameras.range.shutter_lag_ms': out of range"},
      {"line offsets are integers",
       {{"wake_line = 30", "wake_line = 30.0 #!"}},
       "field 'cameras.range.wake_line': wrong type: expected an integer, got a float (30)"},
  };
  return cases;
}

// An unknown key must be an error in every table of the file.
const std::vector<RuleCase>& unknown_key_cases() {
  static const std::vector<RuleCase> cases{
      {"root",
       {{"name = \"Test rig\"", "name = \"Test rig\"\ncolour = 1 #!"}},
       "field 'colour': unknown key"},
      {"gpio",
       {{"trigger_line = 1", "trigger_line = 1\nchip_label = 1 #!"}},
       "field 'gpio.chip_label': unknown key"},
      {"timing",
       {{"lag_compensation = false", "window = 30 #!"}},
       "field 'timing.window': unknown key"},
      {"camera",
       {{"shutter_lag_ms = 58", "shutter_lag_ms = 58\nwake_ms = 3 #!"}},
       "field 'cameras.range.wake_ms': unknown key: expected one of role, driver, model"},
      {"gnss",
       {{"source = \"none\"", "source = \"none\"\nfix = 3 #!"}},
       "field 'sensors.gnss.fix': unknown key"},
      {"sensors",
       {{"[sensors.met]", "[sensors.wind] #!\n[sensors.met]"}},
       "field 'sensors.wind': unknown key"},
      {"mirror",
       {{"rim_radius_mm = 25.0", "rim_radius_mm = 25.0\nconic = -1 #!"}},
       "field 'mirrors.down.conic': unknown key"},
      {"third mirror",
       {{"", "[mirrors.side] #!\nrim_radius_mm = 1\n"}},
       "field 'mirrors.side': unknown key"},
      {"control", {{"", "[control]\nport = 80 #!\n"}}, "field 'control.port': unknown key"},
      {"session",
       {{"", "[session]\nstore = \"x\" #!\n"}},
       "field 'session.store': unknown key: expected one of store_dir"},
      {"new table", {{"", "[[extras]] #!\n"}}, "field 'extras': unknown key"},
      {"odd sensor width",
       {{"",
         "[cameras.sky.optics]\nfocal_length_mm = 200\nf_number = 8\nwidth_px = 3007 #!\n"
         "height_px = 2000\npixel_pitch_um = 7.8\n"}},
       "field 'cameras.sky.optics.width_px': odd sensor size"},
      {"unknown CFA",
       {{"",
         "[cameras.sky.optics]\nfocal_length_mm = 200\nf_number = 8\nwidth_px = 3008\n"
         "height_px = 2000\npixel_pitch_um = 7.8\ncfa = \"RGBW\" #!\n"}},
       "field 'cameras.sky.optics.cfa'"},
      {"simulation key misspelt",
       {{"", "[cameras.sky.simulation]\nfull_well = 40000 #!\n"}},
       "field 'cameras.sky.simulation.full_well': unknown key"},
      {"simulation value out of range",
       {{"", "[cameras.sky.simulation]\nprnu_sigma = 0.5 #!\n"}},
       "field 'cameras.sky.simulation.prnu_sigma'"},
  };
  return cases;
}

void check_cases(const std::vector<RuleCase>& cases) {
  for (const auto& c : cases) {
    const std::string name = c.name;
    CAPTURE(name);
    const std::string text = apply(c.edits);
    const int line = marked_line(text);
    REQUIRE(line > 0);
    try {
      (void)fw::parse_rig_config(text, "rigs/t.toml");
      FAIL("no error; expected: ", c.message);
    } catch (const rv::Error& error) {
      const std::string what = error.what();
      CAPTURE(what);
      CHECK(what.find(c.message) != std::string::npos);
      CHECK(error.context().file == "rigs/t.toml");
      CHECK(error.context().line.value_or(0) == line);
      CHECK(what.rfind("rigs/t.toml:" + std::to_string(line) + ":", 0) == 0);
    }
  }
}

}  // namespace

TEST_CASE("the test rig is valid and gets its defaults") {
  const fw::RigConfig rig = fw::parse_rig_config(kValidRig, "/srv/rigs/t.toml");
  CHECK(rig.id == "t");
  CHECK(rig.gpio.driver == fw::GpioDriver::gpiod);
  CHECK(rig.gpio.debounce_ms == 20.0);
  CHECK(!rig.gpio.status_led_line);
  CHECK(rig.timing.window_ms == 35.0);
  CHECK(!rig.timing.lag_compensation);
  REQUIRE(rig.cameras.size() == 3);
  CHECK(rig.cameras[0].id == "sky");  // file order
  CHECK(rig.camera(fw::CameraRole::range).lines.release == 31);
  CHECK(rig.control.mode == 0660);
  CHECK(rig.control.socket == "/run/renderview/rigd.sock");
  CHECK(rig.session_store == "/var/lib/renderview/sessions");
}

TEST_CASE("relative paths are resolved against the rig file's directory") {
  const std::string text =
      std::string(kValidRig) +
      "[control]\nsocket = \"../run/rigd.sock\"\n[session]\nstore_dir = \"sessions\"\n";
  const fw::RigConfig rig = fw::parse_rig_config(text, "/srv/rigs/t.toml");
  CHECK(rig.control.socket == "/srv/run/rigd.sock");
  CHECK(rig.session_store == "/srv/rigs/sessions");
}

TEST_CASE("every rule violation is reported at its line") {
  check_cases(rule_cases());
}

TEST_CASE("an unknown key anywhere is an error") {
  check_cases(unknown_key_cases());
}

TEST_CASE("the shipped rig files load") {
  const fw::RigConfig sim = fw::load_rig_config(RV_RIGS_DIR "/sim.toml");
  CHECK(sim.id == "sim");
  CHECK(sim.gpio.driver == fw::GpioDriver::sim);
  CHECK(sim.timing.lag_compensation);
  for (const auto& camera : sim.cameras) {
    CHECK(camera.driver == fw::CameraDriver::sim);
    CHECK(camera.lines.sync.has_value());
    // The virtual rig needs the optics and the simulated truth of every camera.
    REQUIRE(camera.optics.has_value());
    REQUIRE(camera.simulation.has_value());
    CHECK(camera.optics->width_px * camera.optics->height_px > 6'000'000);
  }
  CHECK(sim.camera(fw::CameraRole::up).simulation->full_well_e == 42000.0);
  CHECK(sim.camera(fw::CameraRole::up).optics->cfa == "GBRG");
  CHECK(sim.gnss.source == fw::GnssSource::sim);
  CHECK(sim.met.source == fw::MetSource::sim);
  CHECK(sim.mirror_up.rim_radius_mm == 25.0);

  const fw::RigConfig field = fw::load_rig_config(RV_RIGS_DIR "/example-field-rig.toml");
  CHECK(field.gpio.driver == fw::GpioDriver::gpiod);
  CHECK(field.gpio.chip == "gpiochip0");
  CHECK(field.camera(fw::CameraRole::up).driver == fw::CameraDriver::gphoto2);
  CHECK(field.camera(fw::CameraRole::range).driver == fw::CameraDriver::card);  // the D1x
  CHECK(field.camera(fw::CameraRole::range).serial == "5009213");
  CHECK(field.gnss.source == fw::GnssSource::gpsd);
  CHECK(field.gnss.port == 2947);
  CHECK(field.met.source == fw::MetSource::wxt_serial);
  CHECK(field.met.device == "/dev/ttyUSB0");
  CHECK(field.met.baud == 19200);
  CHECK(field.control.group == "renderview");
}

TEST_CASE("simulated sensor truth is refused for a real camera") {
  std::string text = kValidRig;
  const std::string from = "driver = \"sim\"";
  text.replace(text.find(from), from.size(), "driver = \"gphoto2\"\nport = \"usb:001,004\"");
  text += "[cameras.sky.simulation]\nfull_well_e = 40000\n";
  CHECK_THROWS_WITH_AS((void)fw::parse_rig_config(text, "rigs/t.toml"),
                       doctest::Contains("sim cameras only"), rv::Error);
}

TEST_CASE("a card camera: fired by its lines, identified by its serial") {
  std::string text = kValidRig;
  const std::string from = "[cameras.range]\nrole = \"range\"\ndriver = \"sim\"";
  text.replace(text.find(from), from.size(),
               "[cameras.range]\nrole = \"range\"\ndriver = \"card\"\nserial = \"5009213\"");
  const fw::RigConfig rig = fw::parse_rig_config(text, "rigs/t.toml");
  REQUIRE(rig.cameras.size() == 3);
  CHECK(rig.cameras[2].driver == fw::CameraDriver::card);
  CHECK(rig.cameras[2].serial == "5009213");
  CHECK(fw::to_json(rig)["cameras"][2]["driver"] == "card");
}

TEST_CASE("the JSON form holds every field") {
  const fw::RigConfig sim = fw::load_rig_config(RV_RIGS_DIR "/sim.toml");
  const nlohmann::json json = fw::to_json(sim);
  CHECK(json["format_version"] == 1);
  CHECK(json["id"] == "sim");
  CHECK(json["gpio"]["driver"] == "sim");
  CHECK(json["gpio"]["buzzer_line"] == 22);
  CHECK(json["timing"]["window_ms"] == 35.0);
  REQUIRE(json["cameras"].size() == 3);
  CHECK(json["cameras"][0]["id"] == "sky");
  CHECK(json["cameras"][0]["role"] == "up");
  CHECK(json["cameras"][0]["port"].is_null());
  CHECK(json["cameras"][2]["sync_line"] == 12);
  CHECK(json["sensors"]["gnss"]["source"] == "sim");
  CHECK(json["sensors"]["gnss"]["latitude_deg"] == 42.5128);
  CHECK(json["mirrors"]["down"]["focal_parameter_mm"] == 20.0);
  CHECK(json["control"]["mode"] == "0660");
  CHECK(json["control"]["group"].is_null());

  const nlohmann::json field =
      fw::to_json(fw::load_rig_config(RV_RIGS_DIR "/example-field-rig.toml"));
  CHECK(field["sensors"]["gnss"] ==
        nlohmann::json{{"source", "gpsd"}, {"host", "localhost"}, {"port", 2947}});
  CHECK(field["sensors"]["met"]["baud"] == 19200);
}

TEST_CASE("a missing rig file is one clear error") {
  CHECK_THROWS_WITH_AS((void)fw::load_rig_config("/nonexistent/rig.toml"),
                       doctest::Contains("cannot open '/nonexistent/rig.toml'"), rv::Error);
}

TEST_CASE("named target points: read in order, checked, unknown keys refused") {
  const std::string text = std::string(kValidRig) +
                           "[targets.board]\nlatitude_deg = 42.5200\nlongitude_deg = -83.0353\n"
                           "height_m = 150\n[targets.far_tree]\nlatitude_deg = 42.5236\n"
                           "longitude_deg = -83.0353\n";
  const fw::RigConfig rig = fw::parse_rig_config(text, "/srv/rigs/t.toml");
  REQUIRE(rig.targets.size() == 2);
  CHECK(rig.targets[0].name == "board");
  CHECK(rig.targets[0].height_m == 150.0);
  CHECK(rig.targets[1].height_m == 0.0);  // default: on the ellipsoid
  CHECK(fw::to_json(rig)["targets"]["far_tree"]["latitude_deg"] == 42.5236);
  CHECK_THROWS_WITH_AS(
      fw::parse_rig_config(
          std::string(kValidRig) + "[targets.x]\nlatitude_deg = 91\nlongitude_deg = 0\n", "t.toml"),
      doctest::Contains("targets.x.latitude_deg"), rv::Error);
  CHECK_THROWS_WITH_AS(fw::parse_rig_config(std::string(kValidRig) +
                                                "[targets.x]\nlatitude_deg = 1\nlongitude_deg = 0\n"
                                                "lat = 3\n",
                                            "t.toml"),
                       doctest::Contains("unknown key"), rv::Error);
}

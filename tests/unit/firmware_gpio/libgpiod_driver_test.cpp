// The real libgpiod driver. Without a GPIO chip (this build machine, CI) only its error paths
// can run; the gpio-sim case below runs where a chip exists, the gpio-sim configfs is
// mounted and the test runs as root, and is skipped with a message otherwise.
#include "rv/firmware/libgpiod_rig_gpio.hpp"
#include "rv/firmware/make_rig_gpio.hpp"

#include "rv/firmware/rig_config.hpp"

#include "rv/core/error.hpp"

#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

using namespace rv::firmware;
namespace fs = std::filesystem;

namespace {
const RigConfig& sim_rig() {
  static const RigConfig config = load_rig_config(RV_RIGS_DIR "/sim.toml");
  return config;
}

GpioLinePlan plan_on(const std::string& chip) {
  GpioLinePlan plan = plan_gpio_lines(sim_rig());
  plan.chip = chip;
  return plan;
}

std::string error_of(const GpioLinePlan& plan) {
  try {
    LibgpiodRigGpio gpio(plan);
  } catch (const rv::Error& e) {
    return e.what();
  }
  return "(no error)";
}

bool any_gpiochip() {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/dev", ec)) {
    if (entry.path().filename().string().rfind("gpiochip", 0) == 0)
      return true;
  }
  return false;
}
}  // namespace

TEST_CASE("libgpiod: opening a missing chip by name gives one clear error naming it") {
  const std::string message = error_of(plan_on("gpiochip987"));
  CHECK(message ==
        "cannot open GPIO chip 'gpiochip987' (/dev/gpiochip987): No such file or directory "
        "(no such chip on this board; check [gpio] chip in the rig file)");
  CHECK_THROWS_WITH_AS(probe_gpio_chip("gpiochip987"), doctest::Contains("gpiochip987"), rv::Error);
}

TEST_CASE("libgpiod: gpiochip0 (the rig files' chip) where the board has none") {
  if (fs::exists("/dev/gpiochip0")) {
    MESSAGE("skipped: /dev/gpiochip0 exists on this machine");
    return;
  }
  const std::string message = error_of(plan_on("gpiochip0"));
  CHECK(message.find(
            "cannot open GPIO chip 'gpiochip0' (/dev/gpiochip0): No such file or directory") == 0);
}

TEST_CASE("libgpiod: a missing path and a missing label name what was looked for") {
  CHECK(error_of(plan_on("/dev/rv-no-such-gpiochip"))
            .find("cannot open GPIO chip '/dev/rv-no-such-gpiochip': No such file or directory") ==
        0);
  const std::string by_label = error_of(plan_on("rv-no-such-label"));
  CHECK(by_label.find(
            "cannot open GPIO chip labelled 'rv-no-such-label' (searched /dev/gpiochip*)") == 0);
  CHECK(error_of(plan_on("")) == "cannot open GPIO chip: the rig file's [gpio] chip is empty");
}

TEST_CASE("libgpiod: make_rig_gpio picks the real driver for driver = \"gpiod\"") {
  RigConfig config = sim_rig();
  config.gpio.driver = GpioDriver::gpiod;
  config.gpio.chip = "gpiochip987";
  CHECK_THROWS_WITH_AS(make_rig_gpio(config), doctest::Contains("'gpiochip987'"), rv::Error);
}

// --- gpio-sim (Linux >= 5.17, CONFIG_GPIO_SIM, configfs, root) ---------------------------
namespace {
const fs::path kGpioSim = "/sys/kernel/config/gpio-sim";

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.flush();
  REQUIRE_MESSAGE(out.good(), "cannot write '" << path.string() << "'");
}
std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::string text;
  std::getline(in, text);
  return text;
}

// One simulated chip with 32 lines, removed again when the test ends.
struct GpioSimChip {
  fs::path dir = kGpioSim / ("rv-test-" + std::to_string(::getpid()));
  std::string chip_name;
  fs::path line_dir;  // sysfs directory holding sim_gpioN/{value,pull}
  GpioSimChip() {
    fs::create_directory(dir);
    fs::create_directory(dir / "bank0");
    write_text(dir / "bank0" / "num_lines", "32");
    write_text(dir / "live", "1");
    chip_name = read_text(dir / "bank0" / "chip_name");
    line_dir = fs::path("/sys/devices/platform") / read_text(dir / "dev_name") / chip_name;
  }
  ~GpioSimChip() {
    std::ofstream(dir / "live") << "0";
    std::error_code ec;
    fs::remove(dir / "bank0", ec);
    fs::remove(dir, ec);
  }
  std::string value(unsigned line) const {
    return read_text(line_dir / ("sim_gpio" + std::to_string(line)) / "value");
  }
  void pull(unsigned line, const char* how) const {
    write_text(line_dir / ("sim_gpio" + std::to_string(line)) / "pull", how);
  }
};
}  // namespace

TEST_CASE("libgpiod: drives and reads a gpio-sim chip (root, gpio-sim only)") {
  std::string lacking;
  if (!any_gpiochip())
    lacking += " no /dev/gpiochip*;";
  if (!fs::is_directory(kGpioSim))
    lacking += " no gpio-sim configfs at " + kGpioSim.string() + " (modprobe gpio-sim);";
  if (::geteuid() != 0)
    lacking += " not root;";
  if (!lacking.empty()) {
    lacking.pop_back();
    MESSAGE("skipped: the gpio-sim test needs a simulated chip, and here there is" << lacking);
    return;
  }
  GpioSimChip sim;
  GpioLinePlan plan;
  plan.chip = sim.chip_name;
  plan.trigger = 0;
  plan.debounce_ms = 0.0;
  plan.cameras = {{.camera_id = "a", .wake = 1, .release = 2, .sync = 3},
                  {.camera_id = "b", .wake = 4, .release = 5, .sync = 6}};
  plan.status_led = 7;
  sim.pull(0, "pull-up");  // the button's pull-up: idle high
  LibgpiodRigGpio gpio(plan);

  gpio.set_wake(true);
  CHECK(sim.value(1) == "1");
  CHECK(sim.value(4) == "1");
  const BulkWriteTiming t = gpio.set_release({true, true});
  CHECK(t.after_ns >= t.before_ns);
  CHECK(sim.value(2) == "1");
  CHECK(sim.value(5) == "1");
  gpio.set_release({false, false});
  CHECK(sim.value(2) == "0");
  gpio.set_status_led(true);
  CHECK(sim.value(7) == "1");

  const std::int64_t before_ns = gpio.now_ns();
  sim.pull(0, "pull-down");  // press: a falling edge, stamped on CLOCK_MONOTONIC
  const auto edge = gpio.wait_edge(1'000'000'000);
  REQUIRE(edge);
  CHECK(edge->source == EdgeSource::trigger);
  CHECK(edge->direction == EdgeDirection::falling);
  CHECK(edge->timestamp_ns >= before_ns);
  CHECK(edge->timestamp_ns <= gpio.now_ns());

  // A second request of the same line from another consumer names the holder.
  const std::string busy = error_of(plan);
  CHECK(busy.find("Device or resource busy") != std::string::npos);
  CHECK(busy.find("held by 'rigd'") != std::string::npos);
}

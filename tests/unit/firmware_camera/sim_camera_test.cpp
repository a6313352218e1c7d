// The simulated camera: seeded shutter-lag statistics, the card-write delay, file names,
// never-fires and vanishing cameras. Times are on a simulated clock (ns); nothing sleeps.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/firmware/shutter_lag.hpp"
#include "rv/firmware/sim_camera.hpp"

namespace {

namespace fw = rv::firmware;

fw::CameraConfig sky_config(double shutter_lag_ms = 80.0) {
  fw::CameraConfig config;
  config.id = "sky";
  config.role = fw::CameraRole::up;
  config.driver = fw::CameraDriver::sim;
  config.model = "Nikon D100";
  config.serial = "SIM-D100-UP";
  config.shutter_lag_ms = shutter_lag_ms;
  return config;
}

struct Stats {
  double mean = 0.0;
  double sd = 0.0;
  double min = INFINITY;
};

Stats stats_of(const std::vector<double>& values) {
  Stats s;
  for (double v : values) {
    s.mean += v;
    s.min = std::min(s.min, v);
  }
  s.mean /= static_cast<double>(values.size());
  for (double v : values)
    s.sd += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(s.sd / static_cast<double>(values.size() - 1));
  return s;
}

constexpr std::int64_t kMs = 1'000'000;

}  // namespace

TEST_CASE("sim camera: 1000 lags have the rig file's mean and the configured spread") {
  // n = 1000 draws of N(80, 3²): the standard error of the mean is 3/√1000 = 0.095 ms and
  // of the sample standard deviation 3/√(2·999) = 0.067 ms. The tolerances (0.4 ms, 0.3 ms)
  // are > 4 standard errors, so they hold for any seed, yet a wrong mean or spread (e.g. a
  // jitter used as variance, 9 ms², or a uniform of the same width) fails them.
  for (std::uint64_t seed : {1u, 2u, 12345u}) {
    fw::SimCamera camera(sky_config(80.0), std::make_shared<fw::SyntheticRawSource>(16),
                         {.lag_jitter_ms = 3.0, .write_ms = 0.0, .seed = seed});
    std::vector<double> lags_ms;
    std::int64_t release_ns = 1'000 * kMs;
    for (int i = 0; i < 1000; ++i, release_ns += 10'000 * kMs) {
      const auto exposure_ns = camera.release(release_ns);
      REQUIRE(exposure_ns.has_value());
      lags_ms.push_back(static_cast<double>(*exposure_ns - release_ns) / 1e6);
    }
    const Stats s = stats_of(lags_ms);
    INFO("seed " << seed << ": mean " << s.mean << " ms, sd " << s.sd << " ms");
    CHECK(std::abs(s.mean - 80.0) < 0.4);
    CHECK(std::abs(s.sd - 3.0) < 0.3);
    CHECK(camera.captures_fired() == 1000);
  }
}

TEST_CASE("sim camera: the same seed gives the same lags, another seed or role differs") {
  auto draws = [](std::uint64_t seed, fw::CameraRole role) {
    fw::CameraConfig config = sky_config();
    config.role = role;
    fw::SimCamera camera(config, std::make_shared<fw::SyntheticRawSource>(16),
                         {.lag_jitter_ms = 3.0, .seed = seed});
    std::vector<std::int64_t> out;
    for (int i = 0; i < 5; ++i)
      out.push_back(*camera.release(0));
    return out;
  };
  CHECK(draws(7, fw::CameraRole::up) == draws(7, fw::CameraRole::up));
  CHECK(draws(7, fw::CameraRole::up) != draws(8, fw::CameraRole::up));
  CHECK(draws(7, fw::CameraRole::up) != draws(7, fw::CameraRole::down));
}

TEST_CASE("shutter lag: a jitter as large as the mean never gives a negative lag") {
  fw::ShutterLagModel lag(2.0, 3.0, 99);
  for (int i = 0; i < 1000; ++i)
    CHECK(lag.draw_ms() >= 0.0);
  fw::ShutterLagModel fixed(58.0, 0.0, 1);
  CHECK(fixed.draw_ns() == 58 * kMs);
  CHECK_THROWS_AS(fw::ShutterLagModel(-1.0, 1.0, 1), rv::Error);
  CHECK_THROWS_AS(fw::ShutterLagModel(80.0, NAN, 1), rv::Error);
}

TEST_CASE("sim camera: the option's mean overrides the rig file's lag") {
  fw::SimCamera camera(sky_config(80.0), std::make_shared<fw::SyntheticRawSource>(16),
                       {.mean_lag_ms = 130.0, .lag_jitter_ms = 0.0});
  CHECK(camera.release(5 * kMs) == 135 * kMs);
}

TEST_CASE("sim camera: a file appears once its write has finished, each exactly once") {
  auto source = std::make_shared<fw::SyntheticRawSource>(64);
  fw::SimCamera camera(sky_config(80.0), source, {.lag_jitter_ms = 0.0, .write_ms = 1500.0});
  CHECK(camera.identity().serial == "SIM-D100-UP");
  CHECK(camera.identity().port == "sim:sky");
  camera.configure(
      {.image_format = fw::ImageFormat::raw, .exposure_mode = fw::ExposureMode::manual});
  CHECK(camera.settings().exposure_mode == fw::ExposureMode::manual);

  CHECK(camera.release(1000 * kMs) == 1080 * kMs);
  CHECK(camera.collect_new_files(2579 * kMs).empty());  // written at 1080 + 1500 ms
  const auto files = camera.collect_new_files(2580 * kMs);
  REQUIRE(files.size() == 1);
  CHECK(files[0].folder == fw::SimCamera::kFolder);
  CHECK(files[0].name == "DSC_0001.RAW");
  CHECK(files[0].bytes == source->raw_file(0, fw::CameraRole::up).bytes);
  CHECK(files[0].size_bytes == 64);
  CHECK(camera.collect_new_files(100'000 * kMs).empty());

  CHECK(camera.release(10'000 * kMs).has_value());
  const auto second = camera.collect_new_files(20'000 * kMs);
  REQUIRE(second.size() == 1);
  CHECK(second[0].name == "DSC_0002.RAW");
  CHECK(second[0].bytes == source->raw_file(1, fw::CameraRole::up).bytes);
}

TEST_CASE("sim camera: a camera that never fires gives no exposure and no file") {
  fw::SimCamera camera(sky_config(), std::make_shared<fw::SyntheticRawSource>(16),
                       {.fault = fw::SimCameraFault::never_fires});
  for (int i = 0; i < 10; ++i)
    CHECK_FALSE(camera.release(i * 1000 * kMs).has_value());
  CHECK(camera.captures_fired() == 0);
  CHECK(camera.collect_new_files(1'000'000 * kMs).empty());
  camera.set_fault(fw::SimCameraFault::none);
  CHECK(camera.release(0).has_value());
}

TEST_CASE("sim camera: a camera vanishing mid-capture fires, then fails naming itself") {
  fw::SimCamera camera(sky_config(), std::make_shared<fw::SyntheticRawSource>(16),
                       {.lag_jitter_ms = 0.0, .write_ms = 100.0});
  CHECK(camera.release(0).has_value());
  REQUIRE(camera.collect_new_files(1000 * kMs).size() == 1);

  camera.set_fault(fw::SimCameraFault::vanishes_mid_capture);
  CHECK(camera.release(2000 * kMs) == 2080 * kMs);  // the shutter did fire: a sync edge
  try {
    (void)camera.collect_new_files(10'000 * kMs);
    FAIL("collect_new_files should throw");
  } catch (const rv::Error& error) {
    const std::string what = error.what();
    INFO(what);
    CHECK(what.find("camera 'sky' (Nikon D100 #SIM-D100-UP on sim:sky) vanished mid-capture") !=
          std::string::npos);
  }
  CHECK_FALSE(camera.release(20'000 * kMs).has_value());  // gone: does not fire
  CHECK_THROWS_AS(camera.collect_new_files(30'000 * kMs), rv::Error);

  // Re-plugged: the file it had written is on its card and can be collected.
  camera.set_fault(fw::SimCameraFault::none);
  const auto files = camera.collect_new_files(30'000 * kMs);
  REQUIRE(files.size() == 1);
  CHECK(files[0].name == "DSC_0002.RAW");
}

TEST_CASE("sim camera: invalid options are refused naming the camera") {
  auto source = std::make_shared<fw::SyntheticRawSource>(16);
  try {
    fw::SimCamera camera(sky_config(), source, {.lag_jitter_ms = -1.0});
    FAIL("constructor should throw");
  } catch (const rv::Error& error) {
    CHECK(std::string(error.what()).find("camera 'sky'") != std::string::npos);
  }
  CHECK_THROWS_AS(fw::SimCamera(sky_config(), nullptr), rv::Error);
  CHECK_THROWS_AS(fw::SimCamera(sky_config(), source, {.write_ms = -5.0}), rv::Error);
}

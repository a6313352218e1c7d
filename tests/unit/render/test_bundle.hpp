#pragma once
// A synthetic bundle on disk for the scene-file tests: bundle.json with the keys read_bundle
// validates and a sky.exr sphere map of uniform sky and ground radiance per band, optionally
// with a filled sun disk (closure.sky_fill.sun) painted into the map.
#include <filesystem>
#include <string>
#include <vector>

namespace rv::test {

struct TestBundleOptions {
  std::size_t height = 32;
  double sky_radiance = 0.05, ground_radiance = 0.02;  // per band, W m-2 sr-1 nm-1
  double sun_zenith_deg = 40, sun_azimuth_deg = 135;
  bool filled_sun = true;
  double sun_radiance = 2000;  // disk radiance per band
  // Band names and their response windows (a flat response over [centre − 50, centre + 50] nm).
  std::vector<std::string> bands{"R", "G", "B"};
  std::vector<double> band_centres_nm{600, 540, 460};
  // An at-range frame (bands R, G1, G2, B; at-range.exr + at-range-camera.json, rv.camera/1
  // in full-resolution photosites): a pinhole looking along `at_range_azimuth_deg`, tilted
  // down by `at_range_depression_deg`, `at_range_height_m` above a uniform terrain of
  // `terrain_radiance`, the sky above the horizon of `sky_radiance`. Only for R, G, B.
  bool at_range = false;
  std::size_t at_range_width = 200, at_range_height = 120;  // image pixels (2 × 2 blocks)
  double at_range_fx_photosites = 20000;
  double at_range_azimuth_deg = 0, at_range_depression_deg = 0.5, at_range_height_m = 1.5;
  double terrain_radiance = 0.03;
  bool at_range_noise = true;
};

void write_test_bundle(const std::filesystem::path& dir, const TestBundleOptions& options = {});

}  // namespace rv::test

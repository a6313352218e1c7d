#include "chart_fixture.hpp"

#include "rv/spectral/spectral_library.hpp"

namespace rv::test {

const spectral::Spectrum& at_range_illuminant() {
  static const spectral::Spectrum e = sim::at_range_chart_irradiance();
  return e;
}
const std::vector<spectral::Spectrum>& ohta() {
  static const auto r = spectral::load_spectra("colorchecker-ohta");
  return r;
}
const spectral::BandSet& d70() {
  static const auto b = spectral::load_band_set("nikon-d70");
  return b;
}

spectral::BandSet photon_counting_d70() {
  std::vector<spectral::Spectrum> curves;
  for (const auto& band : d70().bands) {
    std::vector<double> v;
    for (std::size_t i = 0; i < band.response.size(); ++i) {
      v.push_back(band.response.values()[i] * band.response.wavelengths_nm()[i] / 550.0);
    }
    curves.emplace_back(band.name, band.response.wavelengths_nm(), v);
  }
  return spectral::camera_rgb_band_set("d70-photon", curves);
}

sim::ChartCapture capture(bool noise, const spectral::Spectrum* illuminant,
                          std::array<std::array<double, 2>, 4> corners) {
  sim::ChartCaptureSettings s;
  s.reflectances = ohta();
  s.irradiance = illuminant ? *illuminant : at_range_illuminant();
  s.noise = noise;
  s.corners_px = corners;
  return sim::simulate_chart_capture(s);
}

calib::ChartCorners true_corners(const sim::ChartCapture& c) {
  calib::ChartCorners out{.corners_px = {}, .source = "truth"};
  for (std::size_t i = 0; i < 4; ++i) {
    out.corners_px[i] = {c.truth["corners_px"][i][0].get<double>(),
                         c.truth["corners_px"][i][1].get<double>()};
  }
  return out;
}

}  // namespace rv::test

// OpenCV 4.6's mcc detector leaves a few cv::fastMalloc blocks allocated at exit (seen with
// LeakSanitizer in every detection case; the stacks end inside libopencv_core without frame
// pointers). LeakSanitizer reads this hook in ASan builds only; our own allocations are not
// made through OpenCV and stay checked.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libopencv_core.so\n";
}

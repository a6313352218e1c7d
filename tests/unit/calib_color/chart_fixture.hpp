#pragma once
// Shared fixtures: the at-range chart illuminant, the D70 camera, and simulated captures.
#include "rv/calib/checker_calibration.hpp"
#include "rv/sim/chart_capture.hpp"
#include "rv/spectral/band.hpp"

namespace rv::test {

const spectral::Spectrum& at_range_illuminant();  // computed once
const std::vector<spectral::Spectrum>& ohta();
const spectral::BandSet& d70();
// The simulated sensor's energy response: s_c(λ) · λ (photon counting, flat lens).
spectral::BandSet photon_counting_d70();
// A chart capture under `illuminant` (default: the at-range one), noise on or off.
sim::ChartCapture capture(bool noise, const spectral::Spectrum* illuminant = nullptr,
                          std::array<std::array<double, 2>, 4> corners = {
                              {{60, 50}, {260, 50}, {260, 180}, {60, 180}}});
calib::ChartCorners true_corners(const sim::ChartCapture& c);

}  // namespace rv::test

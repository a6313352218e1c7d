#pragma once
// Sensor noise for the inserted pixels (issue 11): the photograph already carries the at-range
// camera's noise, the rendered vehicle and the shadowed terrain do not (the shadow even scales
// the photograph's noise down with the signal). So each pixel of the final image gets the
// variance that is missing,
//   σ²_add = s² [σ²(O) − w² σ²(B)],
// σ(L) the camera's photon-transfer noise of one photograph pixel at radiance L (shot + read
// + PRNU, at the frame's exposure: at-range-camera.json "noise"), O the composite, B the
// photograph, w the background's weight in the pixel, and s the factor by which resampling
// scales a photograph pixel's noise into a final pixel: min(1, k) for the area resampling to
// the eye grid (k eye pixels per photograph pixel; upsampling keeps it) times the noise gain
// √Σh² of the blur-and-decimate filter h. Gaussian noise: the shot noise's Poisson
// distribution is Gaussian to < 1 % in its variance at the hundreds of electrons of a lit
// pixel.
#include <array>
#include <cstdint>

#include <nlohmann/json.hpp>

#include "rv/composite/at_range_view.hpp"
#include "rv/image/radiance_image.hpp"

namespace rv::composite {

// √Σh² of the 2-D blur (σ fine pixels) followed by the 2 × 2 mean, for white input noise.
double blur_decimate_noise_gain(double sigma_px);

struct NoiseReport {
  double scale = 0;                          // s
  std::array<double, 3> mean_added_sigma{};  // per band, over the pixels that received noise
  std::size_t pixels = 0;
  nlohmann::json to_json() const;
};

// Adds the missing noise to `final_image` (bands R, G, B) in place; `background` is the
// photograph on the same grid, `weight` the background weight w on it.
NoiseReport add_missing_noise(image::RadianceImage& final_image,
                              const image::RadianceImage& background,
                              const std::vector<float>& weight,
                              const std::array<BandNoise, 3>& noise, double scale,
                              std::uint64_t seed);

}  // namespace rv::composite

#pragma once
// The flat field of a radiometric calibration: the relative illumination V of every photosite
// (its own colour's vignetting, 1 at that colour's optical centre) with its standard
// uncertainty, at the mosaic's full resolution. Written by `rview calib sphere --flat-field`,
// read by `rview apply-calib --flat-field`. EXR layout (docs/formats/radiometric-calibration.md,
// "Flat-field EXR"): band "V" (unit "1"), extra plane "uncertainty.V", metadata
// {"schema": kFlatFieldSchema, "cfa", "source", "resolves_prnu", "calibration"}.
#include <cstddef>
#include <string>
#include <vector>

#include "rv/calib/radiometric_calibration.hpp"
#include "rv/image/radiance_image.hpp"

namespace rv::calib {

inline constexpr const char* kFlatFieldSchema = "rv.calib.flat-field/1";

struct FlatField {
  std::size_t width = 0, height = 0;  // photosites
  raw::CfaPattern cfa = raw::CfaPattern::rggb;
  std::vector<float> relative{};  // V, row-major; > 0 and finite
  std::vector<float> sigma{};     // standard uncertainty of V; ≥ 0 and finite
  // "model": the fitted radial model sampled at each photosite centre (x + 0.5, y + 0.5); it
  // is smooth, so a photosite's own PRNU is not in it and apply-calib keeps the PRNU term of
  // the noise model. A measured map that resolves single photosites sets resolves_prnu.
  std::string source = "model";
  bool resolves_prnu = false;
};

// V of each photosite from the fit's radial model, σ_V² = gᵀ C g with g = ∂V/∂(cx, cy, k2, k4,
// k6) (VignettingModel::gradient) and C those parameters' covariance from the fit (the
// reported one; the diagonal of the estimates where the covariance lacks a parameter; 0 for
// parameters held fixed). rv::Error when a value is not finite or V ≤ 0 somewhere (a fit
// whose polynomial turns negative inside the frame).
FlatField flat_field_from_fit(const SphereFitResult& fit);

// As a RadianceImage for write_exr; `calibration` (the JSON's path) goes into the metadata.
image::RadianceImage flat_field_to_image(const FlatField& flat, const std::string& calibration);

// Back from read_exr; rv::Error naming `file` for another schema, a missing band or plane, a
// value that is not finite, V ≤ 0 or σ < 0.
FlatField flat_field_from_image(const image::RadianceImage& image, const std::string& file);

}  // namespace rv::calib

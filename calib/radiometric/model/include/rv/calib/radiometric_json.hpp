#pragma once
// The radiometric calibration as JSON ("schema": "rv.calib.radiometric/1"), documented in
// docs/formats/radiometric-calibration.md: per colour the responsivity, black level, dark
// current, non-linearity, vignetting and noise model with uncertainties; the shutter table;
// the covariance of every fitted parameter; the solver trace; what is unidentifiable.
#include <nlohmann/json.hpp>

#include "rv/calib/radiometric_calibration.hpp"

namespace rv::calib {

inline constexpr const char* kRadiometricSchema = "rv.calib.radiometric/1";

// `inputs`: what the fit read (series, certificate, response), copied into "inputs".
nlohmann::json to_json(const SphereFitResult& result, const nlohmann::json& inputs);

nlohmann::json to_json(const Estimate& estimate);

// The units the calibration states (the "units" object of the JSON).
inline constexpr const char* kBandRadianceUnit = "W m-2 sr-1 nm-1";
inline constexpr const char* kResponsivityUnit = "DN s-1 per (W m-2 sr-1 nm-1)";

// Reads a calibration written by to_json back (what apply-calib needs: sensor, channels,
// shutter table, parameter names and covariance, noise model). rv::Error naming `file` and
// the key for a wrong schema, a missing key, a wrong type, a non-finite number, a null
// responsivity or black level, a covariance whose size is not parameters², or a band
// radiance unit other than kBandRadianceUnit. The trace and inputs are not read back.
SphereFitResult sphere_fit_from_json(const nlohmann::json& json, const std::string& file);

}  // namespace rv::calib

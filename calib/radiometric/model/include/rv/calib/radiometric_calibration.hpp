#pragma once
// An absolute radiometric calibration as its file holds it (rv.calib.radiometric/1,
// docs/formats/radiometric-calibration.md): per CFA colour the responsivity, black level, dark
// current, non-linearity, vignetting and noise model with their uncertainties, the shutter
// table and the parameters' covariance. The model part (issue 23): what applying a
// calibration needs, without the Ceres fit that makes it (sphere_fit.hpp, rv_calib_radiometric).
// The model itself: sphere_fit.hpp's header and docs/reference/radiometric-calibration.md.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "rv/calib/vignetting_model.hpp"
#include "rv/core/fit_iteration.hpp"
#include "rv/raw/raw_mosaic.hpp"

namespace rv::calib {

inline constexpr int kRadiometricChannels = 3;  // r, g, b

// A fitted parameter. `value` is empty when the data cannot identify it (`note` says why).
struct Estimate {
  std::optional<double> value{};
  double sigma = 0.0;          // reported standard uncertainty: max(model, cluster)
  double sigma_model = 0.0;    // ceres::Covariance × reduced chi-square
  double sigma_cluster = 0.0;  // block-clustered sandwich
  std::string note{};
};

struct NoiseModel {  // per photosite: var(DN) = read + shot_dn_per_e × S + prnu² S²
  double read_variance_dn2 = 0.0;
  double shot_dn_per_e = 0.0;  // the system gain K of EMVA 1288 (shot variance = K S)
  double prnu_rel = 0.0;
};

struct ChannelCalibration {
  std::string channel{};    // "r", "g", "b"
  Estimate responsivity{};  // DN s⁻¹ / (W m⁻² sr⁻¹ nm⁻¹)
  Estimate black_level_dn{};
  Estimate dark_current_dn_per_s{};
  Estimate nonlinearity{};          // β
  double saturation_span_dn = 0.0;  // W
  VignettingModel vignetting{};
  std::array<Estimate, 5> vignetting_estimates{};  // cx, cy, k2, k4, k6
  NoiseModel noise{};
  std::vector<double> band_radiance{};  // per source setting, W m⁻² sr⁻¹ nm⁻¹
  std::size_t blocks_used = 0, blocks_saturated = 0, blocks_downweighted = 0;
  double rms_residual_rel = 0.0;  // rms of (mean − μ)/μ over the lit blocks
};

struct ShutterSpeed {
  double nominal_s = 0.0;
  Estimate ratio{};  // τ: actual / nominal, relative to the longest speed (τ = 1 there)
};

struct SphereFitResult {
  std::size_t width = 0, height = 0, block_px = 0;
  raw::CfaPattern cfa = raw::CfaPattern::rggb;
  double white_level_dn = 0.0;
  std::array<ChannelCalibration, kRadiometricChannels> channels{};
  std::vector<ShutterSpeed> shutter{};  // ascending nominal time
  // The free parameters' names ("r.responsivity", "shutter[2]", …) and their covariance
  // (physical units, the reported one: elementwise the larger of the two estimates on the
  // diagonal's scale), row-major, for propagation in apply-calib.
  std::vector<std::string> parameter_names{};
  std::vector<double> covariance{};
  std::vector<FitIteration> trace{};
  std::string solver_message{};
  std::string covariance_method{};
  double reduced_chi_square = 0.0;
  std::size_t residuals = 0, parameters = 0, frames = 0, dark_frames = 0;
  // Residual map: per colour and block (row-major, blocks_x × blocks_y), the mean over the
  // lit frames of the relative residual (mean − μ)/μ; blocks without an unsaturated lit frame
  // hold 0 and residual_map_frames 0.
  std::size_t blocks_x = 0, blocks_y = 0;
  std::array<std::vector<double>, kRadiometricChannels> residual_map_rel{};
  std::array<std::vector<std::size_t>, kRadiometricChannels> residual_map_frames{};
  std::vector<std::string> unidentifiable{};
  std::vector<std::string> warnings{};
  double fit_time_s = 0.0;
};

// Index of `name` in result.parameter_names, or rv::Error.
std::size_t parameter_index(const SphereFitResult& result, const std::string& name);

}  // namespace rv::calib

#pragma once
// Camera band → CIE XYZ colour correction fitted on the ColorChecker (Ceres).
//
// Models, x = (R, G, B) the measured band values divided by one common input scale:
//   linear 3×3                XYZ = M x
//   root-polynomial degree 2  XYZ = M (R, G, B, √(RG), √(GB), √(RB))ᵀ, M 3×6
//                             (G. D. Finlayson, M. Mackiewicz, A. Hurlbert, "Color
//                             correction using root-polynomial regression", IEEE Trans.
//                             Image Processing 24(5):1460–1470, 2015, eq. 5). Every term has
//                             degree 1, so scaling x by k scales XYZ by k: exposure-invariant.
//   polynomial degree 2       XYZ = M (R, G, B, R², G², B², RG, GB, RB)ᵀ (ibid. eq. 3), kept
//                             as the counter-example: its error changes with exposure.
// Objectives: least squares in XYZ, Σ_p ‖M f(x_p) − XYZ_p‖² (solved exactly by QR, then
// confirmed by Ceres), or CIEDE2000 directly, Σ_p ΔE00(Lab(M f(x_p)), Lab_p)² (Ceres,
// numeric derivatives, started from the least-squares solution).
//
// Errors: per patch ΔE*ab (CIE 15:2004 §8.3.1) and ΔE00 (CIE 142-2001, Sharma et al. 2005);
// mean, median, 95th percentile (linear interpolation between order statistics, Hyndman &
// Fan 1996 type 7) and maximum; leave-one-out: each used patch predicted by the model fitted
// on the others. Exposure check: every input halved, the prediction doubled back and
// compared with the reference; a change of the mean ΔE00 above 1e-6 marks the model
// exposure-dependent. Conditioning: the 2-norm condition number of the design matrix after
// scaling each column to unit length (Belsley, Kuh & Welsch, "Regression Diagnostics", 1980,
// §3.2: scaled condition indexes above 30 signal collinearity that degrades the estimates);
// above `condition_warning` the fit carries a warning, as it does when the training set
// has fewer patches than twice the model's terms.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "rv/calib/colour_model.hpp"
#include "rv/color/color_spaces.hpp"

namespace rv::calib {

enum class FitObjective { xyz_least_squares, ciede2000 };
std::string to_string(FitObjective objective);

struct ErrorSummary {
  double mean = 0, median = 0, p95 = 0, max = 0;
  std::size_t count = 0;
};
ErrorSummary summarise(std::vector<double> values);  // rv::Error on an empty or non-finite set

struct PatchFitError {
  std::size_t index = 0;
  bool used = false;  // in the training set
  color::Lab predicted{};
  double de_ab = 0, de_00 = 0;                     // training (or prediction, for unused patches)
  std::optional<double> loo_de_ab{}, loo_de_00{};  // leave-one-out, used patches only
};

struct FitOptions {
  ColourModelKind kind = ColourModelKind::linear3x3;
  FitObjective objective = FitObjective::xyz_least_squares;
  double condition_warning = 1000.0;
  bool leave_one_out = true;
};

struct ColourFit {
  FitOptions options{};
  ColourModel model{};
  std::vector<PatchFitError> patches{};
  ErrorSummary train_ab{}, train_00{}, loo_ab{}, loo_00{};
  double condition_number = 0.0;         // scaled design matrix (see above)
  double half_exposure_mean_de00 = 0.0;  // mean ΔE00 with every input halved
  double exposure_change_de00 = 0.0;     // that minus train_00.mean
  bool exposure_invariant = true;
  int iterations = 0;
  double initial_cost = 0, final_cost = 0;
  std::string solver_message{};
  std::vector<std::string> warnings{};
};

// measured: per patch (R, G, B) in any linear unit; reference XYZ (Y = 1 white) and the
// white for Lab; used: which patches train. rv::Error when fewer used patches than terms,
// sizes differ, or a value is not finite.
ColourFit fit_colour_model(const std::vector<std::array<double, 3>>& measured,
                           const std::vector<color::XYZ>& reference, const color::XYZ& white,
                           const std::vector<bool>& used, const FitOptions& options);

}  // namespace rv::calib

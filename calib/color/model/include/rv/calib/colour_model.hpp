#pragma once
// The camera band → CIE XYZ colour model as a calibration file holds it: what a render or a
// composite needs to apply a colour calibration, without the fitter (Ceres, OpenCV) that
// made it (issue 23). The fits are in colour_fit.hpp (rv_calib_color).
//
// Models, x = (R, G, B) the measured band values divided by one common input scale:
//   linear 3×3                XYZ = M x
//   root-polynomial degree 2  XYZ = M (R, G, B, √(RG), √(GB), √(RB))ᵀ, M 3×6
//                             (G. D. Finlayson, M. Mackiewicz, A. Hurlbert, "Color
//                             correction using root-polynomial regression", IEEE Trans.
//                             Image Processing 24(5):1460–1470, 2015, eq. 5).
//   polynomial degree 2       XYZ = M (R, G, B, R², G², B², RG, GB, RB)ᵀ (ibid. eq. 3).
// File: rv.calib.colour/1 (docs/formats/colour-calibration.md).
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/color/color_spaces.hpp"

namespace rv::calib {

inline constexpr const char* kColourSchema = "rv.calib.colour/1";

enum class ColourModelKind { linear3x3, root_polynomial2, polynomial2 };
std::string to_string(ColourModelKind kind);
std::size_t term_count(ColourModelKind kind);
std::vector<std::string> term_names(ColourModelKind kind);
// f(x); negative inputs (noise on a black patch) are clipped at 0 under the square roots.
std::vector<double> model_terms(ColourModelKind kind, const std::array<double, 3>& x);

struct ColourModel {
  ColourModelKind kind = ColourModelKind::linear3x3;
  double input_scale = 1.0;                      // x = measured / input_scale
  std::vector<std::array<double, 3>> columns{};  // M, one column of 3 per term
  // The linear XYZ least-squares model's Y row's covariance (in x's units), s² (XᵀX)⁻¹ with
  // s² the Y residuals' variance over n − 3 (the ordinary least-squares covariance, e.g.
  // Seber & Lee 2003, "Linear regression analysis", §3.3): what the composite's luminance
  // contrast inherits from the chart (issue 21). Empty for the other models and objectives.
  std::optional<std::array<std::array<double, 3>, 3>> y_row_covariance{};
  // rv::Error for a non-finite result.
  color::XYZ apply(const std::array<double, 3>& measured) const;
};

// The model's part of a `models[]` entry: model, terms, input_scale, matrix (3 rows),
// y_row_covariance (or null).
nlohmann::json colour_model_json(const ColourModel& model);

// Reads the recommended model ("models"[0] or the one named) back from a colour.json;
// rv::Error naming the file and field for anything malformed.
ColourModel read_colour_model(const std::filesystem::path& path, const std::string& name = "");

}  // namespace rv::calib

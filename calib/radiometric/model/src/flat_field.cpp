#include "rv/calib/flat_field.hpp"

#include <cmath>

#include "calibration_covariance.hpp"
#include "rv/core/error.hpp"

namespace rv::calib {
namespace {

constexpr const char* kPrefix[kRadiometricChannels] = {"r", "g", "b"};

std::size_t colour_index(int cfa_colour) {
  return cfa_colour == raw::kCfaRed ? 0U : cfa_colour == raw::kCfaGreen ? 1U : 2U;
}

}  // namespace

FlatField flat_field_from_fit(const SphereFitResult& fit) {
  FlatField flat;
  flat.width = fit.width;
  flat.height = fit.height;
  flat.cfa = fit.cfa;
  flat.relative.resize(fit.width * fit.height);
  flat.sigma.resize(fit.width * fit.height);
  std::vector<detail::CovarianceBlock> cov;
  const char* vn[5] = {"centre_x_px", "centre_y_px", "k2", "k4", "k6"};
  for (std::size_t c = 0; c < kRadiometricChannels; ++c) {
    std::vector<std::string> names;
    std::vector<double> fallback;
    for (std::size_t i = 0; i < 5; ++i) {
      names.push_back(std::string(kPrefix[c]) + ".vignetting." + vn[i]);
      fallback.push_back(fit.channels[c].vignetting_estimates[i].value
                             ? fit.channels[c].vignetting_estimates[i].sigma
                             : 0.0);
    }
    cov.emplace_back(fit, names, fallback);
  }
  for (std::size_t y = 0; y < fit.height; ++y)
    for (std::size_t x = 0; x < fit.width; ++x) {
      const std::size_t c = colour_index(raw::cfa_color_at(fit.cfa, x, y));
      const VignettingModel& v = fit.channels[c].vignetting;
      // Pixel centres at +0.5 (the fit's convention, docs/formats/radiometric-calibration.md).
      const double xc = static_cast<double>(x) + 0.5, yc = static_cast<double>(y) + 0.5;
      const double value = v.at(xc, yc);
      const std::array<double, 5> g = v.gradient(xc, yc);
      const double var = cov[c].quadratic_form(g.data());
      if (!(value > 0.0) || !std::isfinite(value) || !std::isfinite(var))
        throw Error({.field = std::string(kPrefix[c]) + ".vignetting",
                     .expected = "V > 0 and finite in the frame",
                     .got = "V(" + std::to_string(x) + ", " + std::to_string(y) +
                            ") = " + std::to_string(value)},
                    "the fitted vignetting cannot be sampled");
      flat.relative[y * fit.width + x] = static_cast<float>(value);
      flat.sigma[y * fit.width + x] = static_cast<float>(std::sqrt(std::max(0.0, var)));
    }
  return flat;
}

image::RadianceImage flat_field_to_image(const FlatField& flat, const std::string& calibration) {
  image::RadianceImage img(flat.width, flat.height,
                           {image::BandInfo{.name = "V", .unit = "1", .centre_nm = {}}});
  img.plane("V") = flat.relative;
  img.set_extra_plane("uncertainty.V", flat.sigma);
  img.metadata() = {
      {"schema", kFlatFieldSchema},
      {"cfa", std::string(raw::cfa_pattern_name(flat.cfa))},
      {"source", flat.source},
      {"resolves_prnu", flat.resolves_prnu},
      {"calibration", calibration},
      {"meaning",
       "relative illumination of each photosite (its own colour), 1 at the optical centre"}};
  return img;
}

FlatField flat_field_from_image(const image::RadianceImage& img, const std::string& file) {
  const nlohmann::json& m = img.metadata();
  if (!m.is_object() || !m.contains("schema") || m.at("schema") != kFlatFieldSchema)
    throw Error({.file = file,
                 .field = "renderview.metadata.schema",
                 .expected = kFlatFieldSchema,
                 .got = m.is_object() && m.contains("schema") ? m.at("schema").dump() : "none"},
                "not a flat-field EXR");
  if (!img.has_band("V") || !img.has_extra_plane("uncertainty.V"))
    throw Error({.file = file, .field = "V, uncertainty.V", .expected = "both channels"},
                "invalid flat-field EXR");
  FlatField flat;
  flat.width = img.width();
  flat.height = img.height();
  try {
    flat.cfa = raw::parse_cfa_pattern(m.value("cfa", std::string("?")));
  } catch (const Error&) {
    throw Error(
        {.file = file, .field = "renderview.metadata.cfa", .expected = "RGGB, BGGR, GRBG or GBRG"},
        "invalid flat-field EXR");
  }
  flat.source = m.value("source", std::string("unknown"));
  flat.resolves_prnu = m.value("resolves_prnu", false);
  flat.relative = img.plane("V");
  flat.sigma = img.extra_plane("uncertainty.V");
  for (std::size_t i = 0; i < flat.relative.size(); ++i) {
    const double v = static_cast<double>(flat.relative[i]), s = static_cast<double>(flat.sigma[i]);
    if (!(v > 0.0) || !std::isfinite(v) || !(s >= 0.0) || !std::isfinite(s))
      throw Error(
          {.file = file,
           .field = "V",
           .expected = "V > 0 and u(V) ≥ 0, finite",
           .got = "(" + std::to_string(i % flat.width) + ", " + std::to_string(i / flat.width) +
                  "): " + std::to_string(v) + " ± " + std::to_string(s)},
          "invalid flat-field value");
  }
  return flat;
}

}  // namespace rv::calib

// apply_radiometric_calibration: the model inversion and the uncertainty propagation of
// apply_calibration.hpp (equations and sources there).
#include "rv/calib/apply_calibration.hpp"

#include <array>
#include <cmath>
#include <string>

#include "calibration_covariance.hpp"
#include "rv/calib/radiometric_json.hpp"
#include "rv/core/error.hpp"

namespace rv::calib {
namespace {

constexpr const char* kPrefix[kRadiometricChannels] = {"r", "g", "b"};
constexpr std::size_t kParams = 10;  // R, B, D, β, cx, cy, k2, k4, k6, τ

std::size_t colour_index(int cfa_colour) {
  return cfa_colour == raw::kCfaRed ? 0U : cfa_colour == raw::kCfaGreen ? 1U : 2U;
}

double sigma_of(const Estimate& e) {
  return e.value ? e.sigma : 0.0;
}
double value_of(const Estimate& e) {
  return e.value.value_or(0.0);
}

// R, G1 (green on the red rows), G2 (green on the blue rows), B for the 2×2 positions
// {(0,0), (1,0), (0,1), (1,1)} (docs/formats/decoded-raw.md).
std::array<std::string, 4> position_names(raw::CfaPattern cfa) {
  const std::array<int, 4> colours = raw::cfa_block_colors(cfa);
  std::array<std::string, 4> names;
  for (std::size_t i = 0; i < 4; ++i) {
    if (colours[i] == raw::kCfaRed)
      names[i] = "R";
    else if (colours[i] == raw::kCfaBlue)
      names[i] = "B";
    else
      names[i] = colours[i ^ 1U] == raw::kCfaRed ? "G1" : "G2";
  }
  return names;
}

}  // namespace

image::RadianceImage apply_radiometric_calibration(const SphereFitResult& cal, const ApplyInput& in,
                                                   ApplySummary* summary) {
  if (in.mosaic == nullptr)
    throw Error({.file = in.name, .field = "mosaic"}, "no raw mosaic to calibrate");
  const raw::RawMosaic& m = *in.mosaic;
  m.validate();
  if (m.width != cal.width || m.height != cal.height || m.cfa != cal.cfa)
    throw Error({.file = in.name,
                 .field = "sensor",
                 .expected = std::to_string(cal.width) + " × " + std::to_string(cal.height) + " " +
                             std::string(raw::cfa_pattern_name(cal.cfa)) + " (the calibration's)",
                 .got = std::to_string(m.width) + " × " + std::to_string(m.height) + " " +
                        std::string(raw::cfa_pattern_name(m.cfa))},
                "the raw frame is not from the calibrated sensor layout");
  const bool have_mask = in.saturated != nullptr && !in.saturated->empty();
  if (have_mask && in.saturated->size() != m.pixel_count())
    throw Error({.file = in.name,
                 .field = "saturation mask",
                 .expected = std::to_string(m.pixel_count()) + " bytes"},
                "saturation mask of the wrong size");
  const FlatField* flat = in.flat_field;
  if (flat != nullptr &&
      (flat->width != m.width || flat->height != m.height || flat->cfa != m.cfa ||
       flat->relative.size() != m.pixel_count() || flat->sigma.size() != m.pixel_count()))
    throw Error(
        {.file = in.name, .field = "flat_field", .expected = "the raw frame's size and CFA"},
        "flat field does not match the raw frame");
  const double t = in.nominal_exposure_s;
  if (!(t > 0.0) || !std::isfinite(t))
    throw Error(
        {.file = in.name, .field = "exposure time", .expected = "> 0 s", .got = std::to_string(t)},
        "raw frame without an exposure time");
  std::size_t k = cal.shutter.size();
  for (std::size_t i = 0; i < cal.shutter.size(); ++i)
    if (std::abs(cal.shutter[i].nominal_s - t) <= 1e-4 * t)
      k = i;
  std::string speeds;
  for (const ShutterSpeed& s : cal.shutter)
    speeds += (speeds.empty() ? "" : ", ") + std::to_string(s.nominal_s);
  if (k == cal.shutter.size())
    throw Error({.file = in.name,
                 .field = "exposure time",
                 .expected = "a speed of the shutter table (" + speeds + " s)",
                 .got = std::to_string(t) + " s"},
                "the calibration does not cover this shutter speed");
  const Estimate& tau_e = cal.shutter[k].ratio;
  if (!tau_e.value)
    throw Error({.file = in.name,
                 .field = "shutter " + std::to_string(cal.shutter[k].nominal_s) + " s",
                 .expected = "an identified shutter ratio",
                 .got = tau_e.note},
                "the calibration does not identify this shutter speed");
  const double tau = *tau_e.value;
  const double e_s = tau * t;

  // Per colour: the parameters, and their covariance in the order of the gradient below.
  std::vector<detail::CovarianceBlock> cov;
  for (std::size_t c = 0; c < kRadiometricChannels; ++c) {
    const ChannelCalibration& ch = cal.channels[c];
    const std::string p = kPrefix[c];
    std::vector<std::string> names{
        p + ".responsivity",           p + ".black_level_dn",
        p + ".dark_current_dn_per_s",  p + ".nonlinearity",
        p + ".vignetting.centre_x_px", p + ".vignetting.centre_y_px",
        p + ".vignetting.k2",          p + ".vignetting.k4",
        p + ".vignetting.k6",          "shutter[" + std::to_string(k) + "]"};
    std::vector<double> fallback{sigma_of(ch.responsivity), sigma_of(ch.black_level_dn),
                                 sigma_of(ch.dark_current_dn_per_s), sigma_of(ch.nonlinearity)};
    for (const Estimate& v : ch.vignetting_estimates)
      fallback.push_back(sigma_of(v));
    fallback.push_back(sigma_of(tau_e));
    cov.emplace_back(cal, names, fallback);
  }

  const std::array<std::string, 4> pos = position_names(m.cfa);
  const std::size_t w2 = m.width / 2, h2 = m.height / 2;
  // Bands always in the order R, G1, G2, B; band_of[p] is the band of block position p.
  const std::array<std::string, 4> order{"R", "G1", "G2", "B"};
  std::array<std::size_t, 4> band_of{};
  std::vector<image::BandInfo> bands;
  for (std::size_t b = 0; b < 4; ++b) {
    bands.push_back({.name = order[b], .unit = kBandRadianceUnit, .centre_nm = {}});
    for (std::size_t p = 0; p < 4; ++p)
      if (pos[p] == order[b])
        band_of[p] = b;
  }
  image::RadianceImage img(w2, h2, bands);
  std::array<std::vector<float>, 4> unc, sat, inv;
  for (std::size_t i = 0; i < 4; ++i) {
    unc[i].assign(w2 * h2, 0.0f);
    sat[i].assign(w2 * h2, 0.0f);
    inv[i].assign(w2 * h2, 0.0f);
  }
  ApplySummary out{.actual_exposure_s = e_s,
                   .shutter_ratio = tau,
                   .saturated_photosites = 0,
                   .invalid_photosites = 0};
  for (std::size_t y = 0; y < m.height; ++y)
    for (std::size_t x = 0; x < m.width; ++x) {
      const std::size_t idx = m.index(x, y);
      const std::size_t p = band_of[(y % 2) * 2 + (x % 2)];
      const std::size_t o = (y / 2) * w2 + x / 2;
      // The decoder's rule when no mask is given: saturated where DN ≥ the white level.
      if (have_mask ? (*in.saturated)[idx] != 0 : m.dn[idx] >= m.white_level_dn) {
        sat[p][o] = 1.0f;
        img.saturated_mask()[o] = 1;
        ++out.saturated_photosites;
        continue;
      }
      const std::size_t c = colour_index(raw::cfa_color_at(m.cfa, x, y));
      const ChannelCalibration& ch = cal.channels[c];
      // A black level the series could not identify was held at the raws' stated one: this
      // raw's stated level is the same convention (sphere_fit.hpp).
      const double r = *ch.responsivity.value;
      const double b = ch.black_level_dn.value.value_or(static_cast<double>(m.black_level_dn));
      const double d = value_of(ch.dark_current_dn_per_s), beta = value_of(ch.nonlinearity);
      const double span = ch.saturation_span_dn;
      const double xc = static_cast<double>(x) + 0.5, yc = static_cast<double>(y) + 0.5;
      const double v = flat ? static_cast<double>(flat->relative[idx]) : ch.vignetting.at(xc, yc);
      const double yv = static_cast<double>(m.dn[idx]) - b - d * e_s;
      const double disc = 1.0 + 4.0 * beta * yv / span;
      if (!(disc > 0.0) || !(v > 0.0)) {
        inv[p][o] = 1.0f;
        img.invalid_mask()[o] = 1;
        ++out.invalid_photosites;
        continue;
      }
      const double s = 2.0 * yv / (1.0 + std::sqrt(disc));
      const double q = 1.0 + 2.0 * beta * s / span;  // ∂y/∂S
      const double denom = r * e_s * v;
      const double l = s / denom;
      // ∂L/∂θ (θ as in the covariance block); dS/dy = 1/q.
      std::array<double, kParams> g{};
      g[0] = -l / r;
      g[1] = -1.0 / (q * denom);
      g[2] = -e_s / (q * denom);
      g[3] = -s * s / (span * q * denom);
      if (!flat) {
        const std::array<double, 5> dv = ch.vignetting.gradient(xc, yc);
        for (std::size_t i = 0; i < 5; ++i)
          g[4 + i] = -l / v * dv[i];
      }
      g[9] = -d * t / (q * denom) - l / tau;
      NoiseModel noise = ch.noise;
      if (flat && flat->resolves_prnu)
        noise.prnu_rel = 0.0;
      // EMVA 1288 Release 3.1, §2.3 eq. 8 (temporal) and §8.2 (PRNU); ≥ the ADC's 1/12 DN².
      const double sp = std::max(0.0, s);
      const double var_dn =
          std::max(1.0 / 12.0, noise.read_variance_dn2 + noise.shot_dn_per_e * sp +
                                   noise.prnu_rel * noise.prnu_rel * sp * sp);
      double var_l = var_dn / (q * q * denom * denom) + cov[c].quadratic_form(g.data());
      if (flat)
        var_l += std::pow(l * static_cast<double>(flat->sigma[idx]) / v, 2);
      if (!std::isfinite(l) || !std::isfinite(var_l))
        throw Error({.file = in.name,
                     .field = "photosite (" + std::to_string(x) + ", " + std::to_string(y) + ")",
                     .expected = "a finite radiance",
                     .got = std::to_string(l)},
                    "calibrated radiance is not finite");
      img.plane(p)[o] = static_cast<float>(l);
      unc[p][o] = static_cast<float>(std::sqrt(std::max(0.0, var_l)));
    }
  for (std::size_t i = 0; i < 4; ++i) {
    img.set_extra_plane("uncertainty." + order[i], std::move(unc[i]));
    img.set_extra_plane("saturated." + order[i], std::move(sat[i]));
    img.set_extra_plane("invalid." + order[i], std::move(inv[i]));
  }
  img.metadata() = {
      {"unit", kBandRadianceUnit},
      {"source_file", in.name},
      {"exposure_nominal_s", t},
      {"exposure_actual_s", e_s},
      {"shutter_ratio", tau},
      {"vignetting", flat ? "flat-field (" + flat->source + ")" : std::string("calibration model")},
      {"saturated_photosites", out.saturated_photosites},
      {"invalid_photosites", out.invalid_photosites}};
  if (summary != nullptr)
    *summary = out;
  return img;
}

}  // namespace rv::calib

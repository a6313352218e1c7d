#include "rv/composite/error_budget.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "composite_metrics.hpp"
#include "rv/core/error.hpp"

namespace rv::composite {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The adjoint of blur_and_decimate (eye_sampling.cpp): a final-grid weight spread over its
// 2 × 2 eye pixels (INTER_AREA averages them), then the same Gaussian (symmetric; reflected
// borders make it exact only away from the edge, where the vehicle is).
std::vector<double> adjoint_weights(const std::vector<std::size_t>& region, std::size_t final_width,
                                    std::size_t eye_width, std::size_t eye_height,
                                    double sigma_px) {
  cv::Mat m(static_cast<int>(eye_height), static_cast<int>(eye_width), CV_64F, cv::Scalar(0));
  const double w = 1.0 / static_cast<double>(region.size()) / 4.0;
  for (const std::size_t p : region) {
    const int x = static_cast<int>(2 * (p % final_width)),
              y = static_cast<int>(2 * (p / final_width));
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx)
        m.at<double>(y + dy, x + dx) += w;
  }
  cv::Mat blurred;
  if (sigma_px > 0)
    cv::GaussianBlur(m, blurred, cv::Size(0, 0), sigma_px, sigma_px, cv::BORDER_REFLECT);
  else
    blurred = m;
  std::vector<double> out(eye_width * eye_height);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = blurred.at<double>(static_cast<int>(i / eye_width), static_cast<int>(i % eye_width));
  return out;
}

// A term's effect on (L_v, L_b): a covariance (render noise) or one standard deviation's shift
// (a systematic parameter); `evaluated` false when its input is unknown.
struct Term {
  double vv = 0, bb = 0, vb = 0;
  bool evaluated = true;
  static Term shift(double dv, double db) { return {dv * dv, db * db, dv * db, true}; }
  static Term unknown() { return {0, 0, 0, false}; }
  Term& operator+=(const Term& o) {
    vv += o.vv, bb += o.bb, vb += o.vb;
    return *this;
  }
};

double contrast_variance(const Term& t, double lv, double lb) {
  const double gv = 1.0 / lb, gb = -lv / (lb * lb);
  return std::max(0.0, gv * gv * t.vv + gb * gb * t.bb + 2 * gv * gb * t.vb);
}

nlohmann::json sigma_or_null(double variance, bool evaluated) {
  return evaluated && std::isfinite(variance) ? nlohmann::json(std::sqrt(std::max(0.0, variance)))
                                              : nlohmann::json(nullptr);
}

const char* const kTerms[] = {"render_noise", "atmosphere", "shadow", "lighting_calibration",
                              "photograph_calibration"};
constexpr std::size_t kTermCount = 5;

struct BandBudget {
  double lv = 0, lb = 0;
  std::array<Term, kTermCount> terms{};
};

nlohmann::json describe(const BandBudget& b, double value_v, double value_b,
                        const std::string& contrast_note = "") {
  nlohmann::json vterms = nlohmann::json::object(), bterms = nlohmann::json::object(),
                 cterms = nlohmann::json::object();
  double v_total = 0, b_total = 0, c_total = 0;
  bool complete = true;
  for (std::size_t t = 0; t < kTermCount; ++t) {
    const Term& term = b.terms[t];
    vterms[kTerms[t]] = sigma_or_null(term.vv, term.evaluated);
    bterms[kTerms[t]] = sigma_or_null(term.bb, term.evaluated);
    const double cv = term.evaluated && b.lb > 0 ? contrast_variance(term, b.lv, b.lb) : kNaN;
    cterms[kTerms[t]] = sigma_or_null(cv, term.evaluated && b.lb > 0);
    if (!term.evaluated) {
      complete = false;
      continue;
    }
    v_total += term.vv, b_total += term.bb;
    if (std::isfinite(cv))
      c_total += cv;
  }
  nlohmann::json j{
      {"vehicle_radiance", {{"value", value_v}, {"sigma", std::sqrt(v_total)}, {"terms", vterms}}},
      {"background_radiance",
       {{"value", value_b}, {"sigma", std::sqrt(b_total)}, {"terms", bterms}}},
      {"complete", complete}};
  if (value_b > 0)
    j["contrast"] = {
        {"value", (value_v - value_b) / value_b}, {"sigma", std::sqrt(c_total)}, {"terms", cterms}};
  else
    j["contrast"] = {
        {"value", nullptr}, {"sigma", nullptr}, {"note", "the background's mean radiance is zero"}};
  if (!contrast_note.empty())
    j["contrast"]["note"] = contrast_note;
  return j;
}
}  // namespace

nlohmann::json error_budget(const BudgetInputs& in) {
  if (in.background == nullptr || in.final_image == nullptr || in.final_coverage == nullptr)
    throw Error("error budget: no background or final image");
  const image::RadianceImage& bg = *in.background;
  const std::size_t ew = bg.width(), eh = bg.height(), bands = bg.band_count();
  const std::size_t fw = in.final_image->width(), fh = in.final_image->height();
  if (in.bands.size() != bands)
    throw Error("error budget: one uncertainty per band expected");
  if (in.final_coverage->size() != fw * fh || 2 * fw > ew || 2 * fh > eh)
    throw Error("error budget: the final grid is not the eye grid decimated by two");
  const ContrastRegions regions = contrast_regions(*in.final_coverage, fw, fh);
  if (!regions.defined || regions.vehicle.empty() || regions.background.empty())
    return {{"note",
             "no final pixel is half covered by the vehicle, or no background around it: no "
             "contrast to budget"}};
  const std::vector<double> a = adjoint_weights(regions.vehicle, fw, ew, eh, in.blur_sigma_px);
  const std::vector<double> b = adjoint_weights(regions.background, fw, ew, eh, in.blur_sigma_px);
  const image::RadianceImage* V = in.vehicle;
  if (V != nullptr) {
    if (!V->has_extra_plane("coverage") || !V->has_extra_plane("sigma.coverage"))
      throw Error("error budget: the render has no coverage or coverage σ plane");
    for (std::size_t k = 0; k < bands; ++k)
      if (!V->has_extra_plane("sigma." + bg.bands()[k].name) ||
          !V->has_extra_plane("covariance." + bg.bands()[k].name))
        throw Error("error budget: the render has no σ or covariance plane for band " +
                    bg.bands()[k].name);
  }
  const bool air = !in.air.transmittance.empty();
  const bool empirical = !in.empirical_ratio.empty();
  if (empirical && in.empirical_ratio.size() != bands)
    throw Error("error budget: one empirical ratio per band expected");
  const auto vehicle_pixel = [&](std::size_t x, std::size_t y) -> std::optional<std::size_t> {
    if (V == nullptr || x < in.vehicle_x0 || y < in.vehicle_y0 || x >= in.vehicle_x0 + V->width() ||
        y >= in.vehicle_y0 + V->height())
      return std::nullopt;
    return (y - in.vehicle_y0) * V->width() + (x - in.vehicle_x0);
  };
  const auto shadow_pixel = [&](std::size_t x, std::size_t y) -> std::optional<std::size_t> {
    const ShadowField* s = in.shadow;
    if (s == nullptr || x < s->x0 || y < s->y0 || x >= s->x0 + s->width || y >= s->y0 + s->height)
      return std::nullopt;
    return (y - s->y0) * s->width + (x - s->x0);
  };

  std::vector<BandBudget> budgets(bands);
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t k = 0; k < bands; ++k) {
    const std::string& name = bg.bands()[k].name;
    const BandUncertainty& u = in.bands[k];
    const double tau = air ? in.air.transmittance[k] : 1.0,
                 path = air ? in.air.path_radiance[k] : 0.0;
    BandBudget& bb = budgets[k];
    // Sums over the eye grid: the means and the derivatives of (L_v, L_b).
    double lv = 0, lb = 0, dv_tau = 0, db_tau = 0, dv_p = 0, db_p = 0, dv_r = 0, db_r = 0, dv_l = 0,
           db_l = 0;
    Term noise;
    const auto& vplane = V != nullptr ? V->plane(name) : bg.plane(k);
    for (std::size_t y = 0; y < eh; ++y)
      for (std::size_t x = 0; x < ew; ++x) {
        const std::size_t q = y * ew + x;
        const double wa = a[q], wb = b[q];
        if (wa == 0.0 && wb == 0.0)
          continue;
        const double B = bg.plane(k)[q];
        const double m =
            in.vegetation != nullptr ? std::clamp(double((*in.vegetation)[q]), 0.0, 1.0) : 0.0;
        double r = 1.0, dr = 0.0;  // the ratio and its systematic 1σ shift
        if (const auto sp = shadow_pixel(x, y)) {
          if (empirical) {
            const double shade = 1.0 - double(in.shadow->sun_visible[*sp]);
            r = 1.0 - shade * (1.0 - in.empirical_ratio[k]);
            dr = shade * u.empirical_ratio_sigma;
          } else {
            r = in.shadow->ratio[k][*sp];
            dr = -(1.0 - r) * u.shadow_relative_sigma;
          }
        }
        double alpha = 0, v = 0;
        const auto vp = vehicle_pixel(x, y);
        if (vp) {
          alpha = std::clamp(double(V->extra_plane("coverage")[*vp]), 0.0, 1.0);
          v = vplane[*vp];
        }
        const double o =
            m * B + (1 - m) * ((1 - alpha) * (r * (B - path) + path) + tau * v + alpha * path);
        lv += wa * o, lb += wb * o;
        const double d_tau = (1 - m) * v, d_p = (1 - m) * ((1 - alpha) * (1 - r) + alpha);
        const double d_r = (1 - m) * (1 - alpha) * (B - path) * dr, d_l = (1 - m) * tau * v;
        dv_tau += wa * d_tau, db_tau += wb * d_tau;
        dv_p += wa * d_p, db_p += wb * d_p;
        dv_r += wa * d_r, db_r += wb * d_r;
        dv_l += wa * d_l, db_l += wb * d_l;
        if (vp) {
          const double sv = V->extra_plane("sigma." + name)[*vp],
                       sa = V->extra_plane("sigma.coverage")[*vp];
          const double cov = V->extra_plane("covariance." + name)[*vp], c = r * (B - path);
          const double var =
              (1 - m) * (1 - m) * (tau * tau * sv * sv - 2 * tau * c * cov + c * c * sa * sa);
          noise += {wa * wa * var, wb * wb * var, wa * wb * var, true};
        }
      }
    bb.lv = lv, bb.lb = lb;
    bb.terms[0] = noise;
    // Atmosphere: (δτ, δP) with their covariance.
    Term atmosphere;
    atmosphere.vv = dv_tau * dv_tau * u.variance_transmittance +
                    dv_p * dv_p * u.variance_path_radiance + 2 * dv_tau * dv_p * u.covariance;
    atmosphere.bb = db_tau * db_tau * u.variance_transmittance +
                    db_p * db_p * u.variance_path_radiance + 2 * db_tau * db_p * u.covariance;
    atmosphere.vb = dv_tau * db_tau * u.variance_transmittance +
                    dv_p * db_p * u.variance_path_radiance +
                    (dv_tau * db_p + dv_p * db_tau) * u.covariance;
    // Without a model of the air the vehicle is rendered through none, and its error is unknown.
    bb.terms[1] = air ? atmosphere : Term::unknown();
    const bool shadow_known =
        in.shadow == nullptr ||
        std::isfinite(empirical ? u.empirical_ratio_sigma : u.shadow_relative_sigma);
    bb.terms[2] = shadow_known ? Term::shift(dv_r, db_r) : Term::unknown();
    const bool lighting_known = std::isfinite(u.lighting_relative_sigma);
    const double sl = lighting_known ? u.lighting_relative_sigma : 0.0;
    bb.terms[3] = lighting_known ? Term::shift(dv_l * sl, db_l * sl) : Term::unknown();
    // The photograph's scale multiplies everything but τ V.
    const bool photo_known = std::isfinite(u.photograph_relative_sigma);
    const double sp = photo_known ? u.photograph_relative_sigma : 0.0;
    bb.terms[4] = photo_known ? Term::shift((lv - dv_l) * sp, (lb - db_l) * sp) : Term::unknown();

    // The means as the metrics compute them (the adjoint's are equal up to the border).
    double sv = 0, sb = 0;
    for (const std::size_t p : regions.vehicle)
      sv += static_cast<double>(in.final_image->plane(k)[p]);
    for (const std::size_t p : regions.background)
      sb += static_cast<double>(in.final_image->plane(k)[p]);
    nlohmann::json j =
        describe(bb, sv / double(regions.vehicle.size()), sb / double(regions.background.size()));
    j["inputs"] = {
        {"transmittance", tau},
        {"path_radiance", path},
        {"sigma_transmittance", std::sqrt(u.variance_transmittance)},
        {"sigma_path_radiance", std::sqrt(u.variance_path_radiance)},
        {"covariance_transmittance_path_radiance", u.covariance},
        {"shadow",
         in.shadow == nullptr
             ? nlohmann::json(nullptr)
             : nlohmann::json(empirical ? "empirical: the patches' ratio σ"
                                        : "physical: the blocked sky's relative σ in the umbra")},
        {"shadow_sigma",
         in.shadow == nullptr
             ? nlohmann::json(nullptr)
             : sigma_or_null(
                   std::pow(empirical ? u.empirical_ratio_sigma : u.shadow_relative_sigma, 2),
                   shadow_known)},
        {"lighting_relative_sigma", lighting_known ? nlohmann::json(sl) : nlohmann::json(nullptr)},
        {"photograph_relative_sigma", photo_known ? nlohmann::json(sp) : nlohmann::json(nullptr)}};
    out[name] = j;
  }

  // The luminance contrast through the colour calibration's Y row.
  if (in.luminance && bands == 3) {
    const LuminanceRow& row = *in.luminance;
    BandBudget y;
    for (std::size_t k = 0; k < 3; ++k)
      y.lv += row.y[k] * budgets[k].lv, y.lb += row.y[k] * budgets[k].lb;
    for (std::size_t t = 0; t < kTermCount; ++t) {
      // Each band's σ of (L_v, L_b), taken as fully correlated across bands: the σ add.
      double sv = 0, sb = 0, rho_num = 0;
      bool evaluated = true;
      for (std::size_t k = 0; k < 3; ++k) {
        const Term& term = budgets[k].terms[t];
        evaluated = evaluated && term.evaluated;
        sv += std::abs(row.y[k]) * std::sqrt(term.vv);
        sb += std::abs(row.y[k]) * std::sqrt(term.bb);
        rho_num += std::abs(row.y[k]) *
                   (term.vv > 0 && term.bb > 0 ? term.vb / std::sqrt(term.vv * term.bb) : 0.0);
      }
      const double rho = std::clamp(
          rho_num / (std::abs(row.y[0]) + std::abs(row.y[1]) + std::abs(row.y[2])), -1.0, 1.0);
      y.terms[t] = evaluated ? Term{sv * sv, sb * sb, rho * sv * sb, true} : Term::unknown();
    }
    nlohmann::json j =
        describe(y, y.lv, y.lb,
                 "Y = the colour calibration's Y row applied to R, G, B; the terms above "
                 "take each band's error as fully correlated across the bands");
    if (row.covariance && y.lb > 0) {
      // δC_Y = Σ_k δy_k (L_v,k Y_b − Y_v L_b,k) / Y_b².
      std::array<double, 3> h{};
      for (std::size_t k = 0; k < 3; ++k)
        h[k] = (budgets[k].lv * y.lb - y.lv * budgets[k].lb) / (y.lb * y.lb);
      double var = 0;
      for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t l = 0; l < 3; ++l)
          var += h[i] * (*row.covariance)[i][l] * h[l];
      const double total = j["contrast"]["sigma"].get<double>();
      j["contrast"]["terms"]["colour_calibration"] = std::sqrt(std::max(0.0, var));
      j["contrast"]["sigma"] = std::sqrt(total * total + std::max(0.0, var));
    } else {
      j["contrast"]["terms"]["colour_calibration"] = nullptr;
      j["complete"] = false;
    }
    out["Y"] = j;
  }
  out["regions"] = {{"vehicle_pixels", regions.vehicle.size()},
                    {"background_pixels", regions.background.size()}};
  out["terms"] = {
      {"render_noise",
       "the render's σ per pixel (two stratified halves) through the composite, the blur and the "
       "decimation"},
      {"atmosphere", "τ and P at the vehicle's range with their covariance (the path model)"},
      {"shadow", "the terrain shadow ratio's systematic error"},
      {"lighting_calibration",
       "the bundle's radiometric scale: its horizontal irradiance's relative σ"},
      {"photograph_calibration",
       "the at-range camera's scale: its responsivity's and shutter ratio's relative σ"},
      {"colour_calibration", "Y only: the colour model's Y row and its covariance"},
      {"not_included",
       "a scale common to both calibrations (it cancels in a contrast); the sensor noise added to "
       "the "
       "stimulus (the contrast is measured without it)"}};
  return out;
}

}  // namespace rv::composite

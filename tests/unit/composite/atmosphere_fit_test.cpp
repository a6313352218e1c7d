// The aerial-perspective fit of issue 11: York's straight line on known truth, the path
// model, the region statistics, the refusals, and the virtual rig's at-range boards seen
// through its Koschmieder atmosphere.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "normal_deviates.hpp"
#include "rv/composite/atmosphere_fit.hpp"
#include "rv/core/error.hpp"

using namespace rv::composite;

namespace {

using Normal = rv::test::NormalDeviates;

std::vector<PairMeasurement> noisy_pairs(const std::vector<double>& near_true, double tau,
                                         double path, double sigma_near, double sigma_far,
                                         Normal& normal) {
  std::vector<PairMeasurement> pairs;
  for (std::size_t i = 0; i < near_true.size(); ++i) {
    const double far_true = tau * near_true[i] + path;
    pairs.push_back({.name = "p" + std::to_string(i),
                     .near_radiance = near_true[i] + sigma_near * normal(),
                     .near_standard_error = sigma_near,
                     .near_pixels = 100,
                     .far_radiance = far_true + sigma_far * normal(),
                     .far_standard_error = sigma_far,
                     .far_pixels = 100});
  }
  return pairs;
}

// The message of the rv::Error that `f` throws ("" when it throws none).
template <class F>
std::string error_text(F&& f) {
  try {
    f();
  } catch (const rv::Error& error) {
    return error.what();
  }
  return "";
}

bool contains(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("York: the pulls of τ and L_path on known truth are standard normal") {
  // 2000 fits of 6 pairs with known τ = 0.8, L_path = 0.02 and Gaussian errors in both
  // radiances. If York's σ are right, (fit − truth)/σ has mean 0 and standard deviation 1:
  // with N = 2000 the mean's own standard error is 1/√N = 0.022 and the standard
  // deviation's ≈ 1/√(2N) = 0.016, so ±0.08 and ±0.08 are about 4-5 of those (a real error
  // in σ of 10 % or more would fail).
  const std::vector<double> near = {0.05, 0.12, 0.2, 0.31, 0.45, 0.6};
  const double tau = 0.8, path = 0.02;
  Normal normal(11);
  const std::size_t trials = 2000;
  double sum_tau = 0.0, sum2_tau = 0.0, sum_path = 0.0, sum2_path = 0.0;
  std::size_t within_3_sigma = 0;
  for (std::size_t t = 0; t < trials; ++t) {
    const auto fit = fit_band("R", noisy_pairs(near, tau, path, 0.004, 0.004, normal), 1000.0);
    const double pull_tau = (fit.transmittance - tau) / fit.sigma_transmittance;
    const double pull_path = (fit.path_radiance - path) / fit.sigma_path_radiance;
    sum_tau += pull_tau;
    sum2_tau += pull_tau * pull_tau;
    sum_path += pull_path;
    sum2_path += pull_path * pull_path;
    if (std::abs(pull_tau) < 3.0)
      ++within_3_sigma;
  }
  const auto n = static_cast<double>(trials);
  CHECK(std::abs(sum_tau / n) < 0.08);
  CHECK(std::abs(sum_path / n) < 0.08);
  CHECK(std::sqrt(sum2_tau / n - (sum_tau / n) * (sum_tau / n)) ==
        doctest::Approx(1.0).epsilon(0.08));
  CHECK(std::sqrt(sum2_path / n - (sum_path / n) * (sum_path / n)) ==
        doctest::Approx(1.0).epsilon(0.08));
  // 99.73 % of a normal lies within 3σ: of 2000, 5.4 expected outside; 20 is far beyond.
  CHECK(trials - within_3_sigma < 20);
}

TEST_CASE("York: one noisy fit recovers τ and L_path within 3σ, with χ²/ν near 1") {
  const std::vector<double> near = {0.03, 0.08, 0.15, 0.22, 0.3, 0.41, 0.5, 0.62};
  Normal normal(3);
  const auto fit = fit_band("G", noisy_pairs(near, 0.7, 0.035, 0.003, 0.002, normal), 800.0);
  CHECK(std::abs(fit.transmittance - 0.7) < 3.0 * fit.sigma_transmittance);
  CHECK(std::abs(fit.path_radiance - 0.035) < 3.0 * fit.sigma_path_radiance);
  // ν = 6: χ²/ν has standard deviation √(2/6) = 0.58; (0, 3) excludes only ~0.2 %.
  CHECK(fit.degrees_of_freedom == 6);
  CHECK(fit.reduced_chi_square > 0.0);
  CHECK(fit.reduced_chi_square < 3.0);
  CHECK(fit.residuals.size() == near.size());
  // The model over the fitted path: β = −ln τ / Δs.
  CHECK(fit.model.extinction_per_m ==
        doctest::Approx(-std::log(fit.transmittance) / 800.0).epsilon(1e-12));
}

TEST_CASE("York: with exact x the slope and its errors are ordinary least squares") {
  // York 2004 §III: with σ_x = 0 every W_i = 1/σ_y², and eq. (13) becomes the textbook
  // weighted regression (e.g. Bevington & Robinson 2003, eqs. 6.12, 6.21). Closed forms for
  // equal σ_y: b = Sxy/Sxx, a = ȳ − b x̄, σ_b = σ/√Sxx, σ_a = σ √(1/n + x̄²/Sxx).
  const std::vector<double> x = {1.0, 2.0, 3.5, 4.0, 6.0};
  const std::vector<double> y = {2.1, 3.9, 7.2, 7.8, 12.3};
  const double sigma = 0.2;
  std::vector<YorkPoint> points;
  for (std::size_t i = 0; i < x.size(); ++i)
    points.push_back({x[i], 0.0, y[i], sigma, 0.0});
  const auto fit = york_line_fit(points);
  double xm = 0.0, ym = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    xm += x[i] / 5.0;
    ym += y[i] / 5.0;
  }
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - xm) * (x[i] - xm);
    sxy += (x[i] - xm) * (y[i] - ym);
  }
  // 1e-12: both are a handful of double operations on O(10) numbers.
  CHECK(fit.slope == doctest::Approx(sxy / sxx).epsilon(1e-12));
  CHECK(fit.intercept == doctest::Approx(ym - sxy / sxx * xm).epsilon(1e-12));
  CHECK(fit.sigma_slope == doctest::Approx(sigma / std::sqrt(sxx)).epsilon(1e-12));
  CHECK(fit.sigma_intercept ==
        doctest::Approx(sigma * std::sqrt(0.2 + xm * xm / sxx)).epsilon(1e-12));
  CHECK(fit.covariance == doctest::Approx(-xm * sigma * sigma / sxx).epsilon(1e-12));
}

TEST_CASE("York: Pearson's data with York's weights give the published line") {
  // Pearson (1901) data with York's (1966) weights, the standard test of York 2004 §IV
  // (their Table I): b = −0.480533, a = 5.47991. Quoted to 6 figures, hence 2e-6 and 2e-5.
  const std::vector<double> x = {0.0, 0.9, 1.8, 2.6, 3.3, 4.4, 5.2, 6.1, 6.5, 7.4};
  const std::vector<double> wx = {1000, 1000, 500, 800, 200, 80, 60, 20, 1.8, 1};
  const std::vector<double> y = {5.9, 5.4, 4.4, 4.6, 3.5, 3.7, 2.8, 2.8, 2.4, 1.5};
  const std::vector<double> wy = {1, 1.8, 4, 8, 20, 20, 70, 70, 100, 500};
  std::vector<YorkPoint> points;
  for (std::size_t i = 0; i < x.size(); ++i) {
    points.push_back({x[i], 1.0 / std::sqrt(wx[i]), y[i], 1.0 / std::sqrt(wy[i]), 0.0});
  }
  const auto fit = york_line_fit(points);
  CHECK(fit.slope == doctest::Approx(-0.480533).epsilon(2e-6));
  CHECK(fit.intercept == doctest::Approx(5.47991).epsilon(2e-5));
}

TEST_CASE("the fit refuses ill-conditioned, too few and non-finite pairs, naming the band") {
  const auto pair = [](double near, double far) {
    return PairMeasurement{.name = "x",
                           .near_radiance = near,
                           .near_standard_error = 0.001,
                           .near_pixels = 50,
                           .far_radiance = far,
                           .far_standard_error = 0.001,
                           .far_pixels = 50};
  };
  // Identical near radiances: no slope.
  {
    const auto text = error_text([&] {
      fit_band("B", {pair(0.1, 0.1), pair(0.1, 0.11), pair(0.1, 0.09)}, 1000.0);
    });
    CHECK(contains(text, "band 'B'"));
    CHECK(contains(text, "ill-conditioned"));
  }
  // Near radiances that differ by less than 3 standard errors: the slope is noise.
  CHECK_THROWS_WITH_AS(
      fit_band("B", {pair(0.1, 0.1), pair(0.1015, 0.11), pair(0.0985, 0.09)}, 1000.0),
      doctest::Contains("ill-conditioned"), rv::Error);
  // ... or by 1e-7 of their value: the normal equations lose every digit.
  {
    auto a = pair(1e3, 800.0), b = pair(1e3 + 1e-4, 800.0001);
    a.near_standard_error = b.near_standard_error = a.far_standard_error = b.far_standard_error =
        1e-9;
    AtmosphereFitOptions options;
    options.relative_error_floor = 0.0;
    CHECK_THROWS_WITH_AS(fit_band("B", {a, b}, 1000.0, options),
                         doctest::Contains("ill-conditioned"), rv::Error);
  }
  // One pair cannot fix two unknowns.
  {
    const auto text = error_text([&] { fit_band("G1", {pair(0.1, 0.1)}, 1000.0); });
    CHECK(contains(text, "band 'G1'"));
    CHECK(contains(text, "at least 2"));
  }
  // Non-finite radiance or error.
  CHECK_THROWS_WITH_AS(fit_band("R", {pair(0.1, 0.1), pair(std::nan(""), 0.2)}, 1000.0),
                       doctest::Contains("band 'R'"), rv::Error);
  CHECK_THROWS_AS(
      fit_band("R", {pair(0.1, 0.1), pair(0.2, std::numeric_limits<double>::infinity())}, 1000.0),
      rv::Error);
  auto negative = pair(0.2, 0.2);
  negative.far_standard_error = -1.0;
  CHECK_THROWS_AS(fit_band("R", {pair(0.1, 0.1), negative}, 1000.0), rv::Error);
  // τ out of (0, 1.2]: far brighter than near by a factor 2, or inverted.
  {
    const auto text = error_text([&] { fit_band("R", {pair(0.1, 0.2), pair(0.3, 0.6)}, 1000.0); });
    CHECK(contains(text, "band 'R'"));
    CHECK(contains(text, "transmittance"));
  }
  CHECK_THROWS_WITH_AS(fit_band("R", {pair(0.1, 0.3), pair(0.3, 0.1)}, 1000.0),
                       doctest::Contains("transmittance"), rv::Error);
  CHECK_THROWS_AS(fit_band("R", {pair(0.1, 0.1), pair(0.2, 0.2)}, 0.0), rv::Error);
  AtmosphereFitOptions bad;
  bad.relative_error_floor = std::nan("");
  CHECK_THROWS_WITH_AS(fit_band("R", {pair(0.1, 0.1), pair(0.2, 0.2)}, 1000.0, bad),
                       doctest::Contains("options"), rv::Error);
}

TEST_CASE("τ = 1 within its error: no extinction resolved, and the model still applies") {
  // Far = near exactly (a very clear, short path): τ = 1, L_path = 0. L_h = L_path/(1 − τ)
  // is 0/0, so it is not reported; the model applies (M4.1') in its q → 0 limit.
  std::vector<PairMeasurement> pairs;
  for (const double l : {0.1, 0.2, 0.4}) {
    pairs.push_back({.name = "p",
                     .near_radiance = l,
                     .near_standard_error = 0.002,
                     .far_radiance = l,
                     .far_standard_error = 0.002});
  }
  const auto fit = fit_band("R", pairs, 500.0);
  CHECK(fit.transmittance == doctest::Approx(1.0).epsilon(1e-12));
  CHECK_FALSE(fit.model.extinction_resolved);
  CHECK(fit.model.horizon_radiance == 0.0);
  const PathModel model("test", {fit.model});
  const auto out = model.apply(0.3, "R", 2000.0, 0.0);
  CHECK(out.radiance == doctest::Approx(0.3).epsilon(1e-9));
  CHECK(std::isfinite(out.sigma));
  CHECK(out.sigma > 0.0);
  const auto json = model.to_json();
  CHECK(json["bands"][0]["horizon_radiance_w_m2_sr_nm"].is_null());
}

TEST_CASE("the path model: Koschmieder's form, its limits and its uncertainty") {
  const double v = 15000.0, lh = 0.08;
  const auto model = koschmieder_path_model(v, 0.0, {{"R", lh, 0.0}, {"B", 0.12, 0.0}});
  const BandPathModel& r = model.band("R");
  // β = 3.912 / V exactly, L_h given back.
  CHECK(r.extinction_per_m == doctest::Approx(3.912 / v).epsilon(1e-12));
  CHECK(r.extinction_resolved);
  CHECK(r.horizon_radiance == doctest::Approx(lh).epsilon(1e-12));
  for (const double s : {0.0, 10.0, 1200.0, 40000.0}) {
    CAPTURE(s);
    const double tau = std::exp(-3.912 * s / v);
    // (M4.1) to rounding.
    CHECK(model.apply(0.3, "R", s).radiance ==
          doctest::Approx(0.3 * tau + lh * (1.0 - tau)).epsilon(1e-12));
  }
  CHECK(model.apply(0.3, "R", 0.0).radiance == doctest::Approx(0.3).epsilon(1e-15));
  // At infinite range only the horizon is left.
  CHECK(model.apply(0.3, "R", 1e7).radiance == doctest::Approx(lh).epsilon(1e-12));
  // σ_L₀ alone passes through τ(s).
  CHECK(model.apply(0.3, "R", v, 0.01).sigma ==
        doctest::Approx(0.01 * std::exp(-3.912)).epsilon(1e-12));

  // The propagated σ against finite differences of L(s; V, L_h): σ_V = 1500 m, σ_Lh = 0.004.
  const double sv = 1500.0, sl = 0.004, s = 3000.0, l0 = 0.25;
  const auto uncertain = koschmieder_path_model(v, sv, {{"R", lh, sl}});
  const auto l = [&](double vis, double h) {
    const double tau = std::exp(-3.912 * s / vis);
    return l0 * tau + h * (1.0 - tau);
  };
  const double dv = (l(v + 1.0, lh) - l(v - 1.0, lh)) / 2.0;
  const double dh = (l(v, lh + 1e-6) - l(v, lh - 1e-6)) / 2e-6;
  const double expected = std::sqrt(dv * dv * sv * sv + dh * dh * sl * sl);
  // 1e-6: the central differences' truncation error (∝ step²) is far below that.
  CHECK(uncertain.apply(l0, "R", s).sigma == doctest::Approx(expected).epsilon(1e-6));

  CHECK_THROWS_WITH_AS(model.band("G"), doctest::Contains("R, B"), rv::Error);
  CHECK_THROWS_AS(model.apply(std::nan(""), "R", 100.0), rv::Error);
  CHECK_THROWS_AS(model.apply(0.3, "R", -1.0), rv::Error);
  CHECK_THROWS_AS(model.apply(0.3, "R", std::numeric_limits<double>::infinity()), rv::Error);
  CHECK_THROWS_WITH_AS(koschmieder_path_model(0.0, 0.0, {{"R", lh, 0.0}}),
                       doctest::Contains("visibility_m"), rv::Error);
  CHECK_THROWS_AS(koschmieder_path_model(v, 0.0, {}), rv::Error);
  CHECK_THROWS_AS(koschmieder_path_model(v, 0.0, {{"R", std::nan(""), 0.0}}), rv::Error);
  CHECK_THROWS_AS(koschmieder_path_model(v, 0.0, {{"R", lh, 0.0}, {"R", lh, 0.0}}), rv::Error);
}

TEST_CASE("the path model from a fit reproduces the fitted line and extrapolates by (M4.1)") {
  // A noise-free line over Δs = 1000 m: τ = 0.8, L_path = 0.03, so β = −ln 0.8 / 1000 and
  // L_h = 0.15. Putting an object of zero-range radiance L₀ at s must give
  // L₀ e^{−βs} + L_h (1 − e^{−βs}); at s = Δs that is τ L₀ + L_path.
  std::vector<PairMeasurement> pairs;
  for (const double l : {0.05, 0.2, 0.35}) {
    pairs.push_back({.name = "p",
                     .near_radiance = l,
                     .near_standard_error = 1e-4,
                     .far_radiance = 0.8 * l + 0.03,
                     .far_standard_error = 1e-4});
  }
  const auto fit = fit_band("R", pairs, 1000.0);
  CHECK(fit.model.horizon_radiance == doctest::Approx(0.15).epsilon(1e-9));
  const PathModel model("fit", {fit.model});
  const double beta = -std::log(0.8) / 1000.0;
  for (const double s : {0.0, 500.0, 1000.0, 2500.0}) {
    CAPTURE(s);
    const double tau = std::exp(-beta * s);
    // 1e-9: the fit of exact points is exact to rounding (York's iteration stops at 1e-14).
    CHECK(model.apply(0.4, "R", s).radiance ==
          doctest::Approx(0.4 * tau + 0.15 * (1.0 - tau)).epsilon(1e-9));
  }
}

TEST_CASE("region statistics skip masked pixels and name a bad region") {
  rv::image::RadianceImage image(8, 6, {{.name = "R"}, {.name = "G"}});
  auto& r = image.plane("R");
  for (std::size_t i = 0; i < r.size(); ++i)
    r[i] = static_cast<float>(i % 8);  // value = x
  // In [2, 6) × [1, 4): x = 2..5 in three rows. Mask two pixels at x = 5 (saturated, invalid).
  image.saturated_mask()[image.index(5, 1)] = 1;
  image.invalid_mask()[image.index(5, 2)] = 1;
  const auto stats = region_statistics(image, "R", {2, 1, 6, 4}, "test");
  // Left: x = 2, 3, 4 three times each, 5 once: n = 10, mean 3.2.
  CHECK(stats.valid_pixels == 10);
  CHECK(stats.mean == doctest::Approx(3.2).epsilon(1e-12));
  // Σ(x − 3.2)² = 3(1.44 + 0.04 + 0.64) + 3.24 = 9.6; s = √(9.6/9).
  CHECK(stats.standard_deviation == doctest::Approx(std::sqrt(9.6 / 9.0)).epsilon(1e-12));
  CHECK(stats.standard_error ==
        doctest::Approx(std::sqrt(9.6 / 9.0) / std::sqrt(10.0)).epsilon(1e-12));
  CHECK_THROWS_WITH_AS(region_statistics(image, "R", {2, 1, 9, 4}, "gravel (far)"),
                       doctest::Contains("region 'gravel (far)'"), rv::Error);
  CHECK_THROWS_WITH_AS(region_statistics(image, "R", {3, 3, 3, 4}, "empty"),
                       doctest::Contains("region 'empty'"), rv::Error);
  CHECK_THROWS_WITH_AS(region_statistics(image, "R", {5, 1, 6, 4}, "masked"),
                       doctest::Contains("too few valid pixels"), rv::Error);
  CHECK_THROWS_AS(region_statistics(image, "B", {0, 0, 4, 4}, "band"), rv::Error);
  // A NaN pixel counts as not valid (RadianceImage::is_valid), so it cannot leak.
  r[image.index(2, 1)] = std::nanf("");
  CHECK(region_statistics(image, "R", {2, 1, 6, 4}, "test").valid_pixels == 9);
}

TEST_CASE("feature pairs must share one near and one far range") {
  const FeaturePair a{.name = "a",
                      .near_region = {},
                      .near_range_m = 100.0,
                      .far_region = {},
                      .far_range_m = 1000.0};
  FeaturePair b = a;
  b.name = "b";
  b.near_range_m = 103.0;
  const auto [near, far] = common_ranges(std::vector<FeaturePair>{a, b}, 0.05);
  CHECK(near == doctest::Approx(101.5));
  CHECK(far == doctest::Approx(1000.0));
  b.far_range_m = 1200.0;  // 9 % from the mean far range
  CHECK_THROWS_WITH_AS(common_ranges(std::vector<FeaturePair>{a, b}, 0.05),
                       doctest::Contains("pair 'a'"), rv::Error);
  b.far_range_m = 50.0;  // far before near
  CHECK_THROWS_WITH_AS(common_ranges(std::vector<FeaturePair>{a, b}, 0.05),
                       doctest::Contains("pair 'b'"), rv::Error);
}

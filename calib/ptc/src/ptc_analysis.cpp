#include "rv/calib/ptc_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <numeric>
#include <string>

#include "rv/core/error.hpp"

namespace rv::calib {
namespace {

constexpr double kQuantisationVarianceDn2 = 1.0 / 12.0;  // EMVA 1288 §2.2, uniform ADC error
constexpr double kMaxDn = 4294967296.0;                  // 2³²: a 32-bit ADC's range
constexpr double kMaxExposureS = 86400.0;
constexpr double kMaxPhotons = 1e15;
// A slope needs signals that differ: the largest at least this many times the smallest.
constexpr double kMinSignalSpan = 2.0;
// A step with more than this fraction of its photosites at the clip level is saturated.
constexpr double kSaturatedStepFraction = 0.5;

void check_fraction(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0 || value > 1.0)
    throw Error({.field = field, .expected = "a fraction in (0, 1]", .got = std::to_string(value)},
                "invalid photon-transfer option");
}

void check_point(const PtcPoint& p, std::size_t i, const std::string& channel) {
  const std::string at = "channel " + channel + " point " + std::to_string(i) + ": ";
  const auto bad = [&](const char* field, double value, const char* expected) {
    throw Error({.field = field, .expected = expected, .got = std::to_string(value)},
                at + "invalid photon-transfer statistic");
  };
  // Bounds a real sensor cannot pass (a 32-bit ADC, a day-long exposure, 10¹⁵ photons per
  // photosite): they keep every square and sum in the fits finite, so that values such as
  // 1e300 are refused here by name rather than inside the solver.
  const auto out = [](double v, double lo, double hi) {
    return !std::isfinite(v) || v < lo || v > hi;
  };
  if (out(p.exposure_s, 0.0, kMaxExposureS))
    bad("exposure_s", p.exposure_s, "in [0, 86400] s");
  if (p.photons_per_pixel && out(*p.photons_per_pixel, 0.0, kMaxPhotons))
    bad("photons_per_pixel", *p.photons_per_pixel, "a count in [0, 1e15]");
  if (out(p.mean_dn, -kMaxDn, kMaxDn))
    bad("mean_dn", p.mean_dn, "finite, |μ| ≤ 2³² DN");
  if (out(p.dark_mean_dn, -kMaxDn, kMaxDn))
    bad("dark_mean_dn", p.dark_mean_dn, "finite, |μ| ≤ 2³² DN");
  if (out(p.variance_dn2, 0.0, kMaxDn * kMaxDn))
    bad("variance_dn2", p.variance_dn2, "in [0, 2⁶⁴] DN²");
  if (out(p.dark_variance_dn2, 0.0, kMaxDn * kMaxDn))
    bad("dark_variance_dn2", p.dark_variance_dn2, "in [0, 2⁶⁴] DN²");
  if (!std::isfinite(p.saturated_fraction) || p.saturated_fraction < 0.0 ||
      p.saturated_fraction > 1.0)
    bad("saturated_fraction", p.saturated_fraction, "in [0, 1]");
}

PtcEstimate absent(std::string why) {
  return {.value = std::nullopt, .sigma = std::nullopt, .note = std::move(why)};
}

// `sigma` absent: the value is read off the data (one step, a range) and has no estimate.
PtcEstimate present(double value, std::optional<double> sigma, std::string note = {}) {
  if (!std::isfinite(value) || (sigma && !std::isfinite(*sigma)))
    throw Error({.expected = "finite",
                 .got = std::to_string(value) + " ± " + std::to_string(sigma.value_or(0.0))},
                "photon-transfer estimate is not finite (" + note + ")");
  return {.value = value, .sigma = sigma, .note = std::move(note)};
}

std::optional<double> relative(const PtcEstimate& e) {
  if (!e.sigma)
    return std::nullopt;
  return *e.sigma / std::abs(*e.value);
}

// scale · √(Σ terms²), absent when any term is: an uncertainty is only as known as its parts.
std::optional<double> scaled_hypot(double scale,
                                   std::initializer_list<std::optional<double>> terms) {
  double sum = 0.0;
  for (const std::optional<double>& t : terms) {
    if (!t)
      return std::nullopt;
    sum += *t * *t;
  }
  return std::abs(scale) * std::sqrt(sum);
}

// Whether the positive values span at least kMinSignalSpan (a slope through them is
// determined); "A–B" names the range for the message.
bool spans(const std::vector<double>& v) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (double x : v)
    if (x > 0.0) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  return hi > 0.0 && hi >= kMinSignalSpan * lo;
}

std::string range_text(const std::vector<double>& v) {
  if (v.empty())
    return "none";
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g–%.6g", *lo, *hi);
  return buffer;
}

void sort_points(ChannelPtcResult& r, const PtcOptions& o) {
  auto& p = r.points;
  const bool all_photons = !p.empty() && std::all_of(p.begin(), p.end(), [](const PtcPoint& q) {
    return q.photons_per_pixel.has_value();
  });
  bool several_times = false;
  for (const PtcPoint& q : p)
    several_times =
        several_times || std::abs(q.exposure_s - p.front().exposure_s) > 1e-9 * q.exposure_s;
  several_times = several_times && o.exposure_time_is_irradiation;
  r.irradiation_measure = all_photons ? "photons_per_pixel" : several_times ? "exposure_s" : "";
  const auto key = [&](const PtcPoint& q) {
    return all_photons ? *q.photons_per_pixel : several_times ? q.exposure_s : 0.0;
  };
  std::stable_sort(p.begin(), p.end(), [&](const PtcPoint& a, const PtcPoint& b) {
    // Equal keys: by mean; equal means (the clip plateau): the larger variance first, since
    // past saturation the variance only falls.
    if (key(a) != key(b))
      return key(a) < key(b);
    if (a.mean_dn != b.mean_dn)
      return a.mean_dn < b.mean_dn;
    return a.variance_dn2 > b.variance_dn2;
  });
}

// §6.6: the saturation point is where the variance reaches its maximum; if the maximum is the
// last step, the series never passed it.
void find_saturation(ChannelPtcResult& r) {
  if (r.points.size() < 2) {
    r.saturation_note = "one illumination step: no variance maximum to find";
    return;
  }
  std::size_t best = 0;
  for (std::size_t i = 1; i < r.points.size(); ++i)
    if (r.points[i].variance_dn2 > r.points[best].variance_dn2)
      best = i;
  if (best + 1 == r.points.size()) {
    r.saturation_note = "the variance still rises at the brightest step: saturation not reached";
    return;
  }
  r.saturation_index = best;
  r.saturation_note = "variance maximum (EMVA 1288 §6.6)";
}

double signal(const PtcPoint& p) {
  return p.mean_dn - p.dark_mean_dn;
}

void fit_gain(ChannelPtcResult& r, const PtcOptions& o) {
  const std::size_t last = r.saturation_index.value_or(r.points.empty() ? 0 : r.points.size() - 1);
  const double limit = r.saturation_index
                           ? o.gain_fit_max_fraction * signal(r.points[*r.saturation_index])
                           : std::numeric_limits<double>::infinity();
  if (!r.saturation_index && !r.points.empty())
    r.warnings.push_back(
        "saturation not reached: K is fitted over every step (EMVA 1288 §6.6 "
        "fits up to 70 % of saturation)");
  const std::size_t saturated_steps = static_cast<std::size_t>(std::count_if(
      r.points.begin(), r.points.end(),
      [](const PtcPoint& p) { return p.saturated_fraction > kSaturatedStepFraction; }));
  if (!r.points.empty() && saturated_steps == r.points.size()) {
    r.system_gain_dn_per_e = absent(
        "every step is saturated (" + std::to_string(saturated_steps) + " of " +
        std::to_string(r.points.size()) +
        " steps have more than half their photosites at the clip level): shorten the exposures "
        "or dim the source so that the series starts well below saturation");
    r.warnings.push_back("all " + std::to_string(saturated_steps) +
                         " steps are saturated: no photon transfer to fit");
    return;
  }
  std::vector<double> x, y;
  for (std::size_t i = 0; i < r.points.size() && i <= last; ++i) {
    if (signal(r.points[i]) > limit)
      continue;
    r.gain_fit_points.push_back(i);
    x.push_back(signal(r.points[i]));
    y.push_back(r.points[i].variance_dn2 - r.points[i].dark_variance_dn2);
  }
  const bool spread = std::any_of(x.begin(), x.end(), [](double v) { return v != 0.0; });
  if (x.size() < o.min_fit_points || !spread) {
    r.system_gain_dn_per_e =
        absent(std::to_string(x.size()) +
               " step(s) in the fit range (first step to 70 % of saturation); "
               "the slope of variance against mean needs at least " +
               std::to_string(o.min_fit_points) + " with a signal above the dark level");
    return;
  }
  // Photon transfer makes the variance grow with the signal; steps at one signal (a constant
  // mean, whatever their variances) cannot give a slope, only a ratio that means nothing.
  if (!spans(x)) {
    r.system_gain_dn_per_e =
        absent("the signal μ_y − μ_y.dark does not vary over the fit range (" + range_text(x) +
               " DN in " + std::to_string(x.size()) +
               " steps): K is the slope of the variance against the signal and needs "
               "signals that differ by at least a factor of 2");
    r.warnings.push_back("the signal does not vary between steps (" + range_text(x) +
                         " DN): check that the exposure or the source level changed");
    return;
  }
  r.gain_fit = fit_line(x, y, {}, true, "channel " + r.channel + " K fit");
  if (r.gain_fit->slope <= 0.0) {
    r.system_gain_dn_per_e = absent("the fitted slope of variance against mean is not positive (" +
                                    std::to_string(r.gain_fit->slope) + " DN/e)");
    return;
  }
  // The χ²-scaled covariance assumes equal scatter at every step, but a pair variance from n
  // photosites scatters by σ²_y √(2/(n − 1)) (Gaussian sample variance), growing with the
  // signal. With pixel counts known, that sampling error propagated through the slope,
  // Σ x_i² Var(y_i) / (Σ x_i²)², is computed too and the larger of the two is reported.
  double sigma = r.gain_fit->slope_sigma;  // the larger of the two below
  std::string how =
      std::to_string(x.size()) + " steps, through the origin; σ from the χ²-scaled covariance";
  double sxx = 0.0, propagated = 0.0;
  bool counts = true;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const PtcPoint& p = r.points[r.gain_fit_points[k]];
    counts = counts && p.pixel_count > 1;
    if (!counts)
      break;
    const double se = p.variance_dn2 * std::sqrt(2.0 / static_cast<double>(p.pixel_count - 1));
    sxx += x[k] * x[k];
    propagated += x[k] * x[k] * se * se;
  }
  if (counts && sxx > 0.0 && std::sqrt(propagated) / sxx > sigma) {
    sigma = std::sqrt(propagated) / sxx;
    how = std::to_string(x.size()) +
          " steps, through the origin; σ from the pair variances' sampling error";
  }
  r.system_gain_dn_per_e = present(r.gain_fit->slope, sigma, how);
}

void dark_noise(ChannelPtcResult& r, const PtcOptions& o) {
  // One dark sample per exposure time (the series repeats it for every bright step).
  struct Dark {
    double t, variance;
    std::size_t pixels;
    int count;
  };
  std::vector<Dark> darks;
  for (const PtcPoint& p : r.points) {
    if (p.dark_interpolated)
      continue;
    auto it = std::find_if(darks.begin(), darks.end(), [&](const Dark& d) {
      return std::abs(d.t - p.exposure_s) <= 1e-9 * p.exposure_s;
    });
    if (it == darks.end())
      darks.push_back({p.exposure_s, p.dark_variance_dn2, p.pixel_count, 1});
    else if (it->variance != p.dark_variance_dn2) {
      it->variance = (it->variance * it->count + p.dark_variance_dn2) / (it->count + 1);
      ++it->count;
    }
  }
  if (darks.empty() && !r.points.empty())  // every dark was interpolated: use them all
    for (const PtcPoint& p : r.points)
      darks.push_back({p.exposure_s, p.dark_variance_dn2, p.pixel_count, 1});
  if (darks.empty()) {
    r.temporal_dark_noise_dn = absent("no dark statistics");
    r.temporal_dark_noise_e = absent("no dark statistics");
    return;
  }
  std::sort(darks.begin(), darks.end(), [](const Dark& a, const Dark& b) { return a.t < b.t; });
  double variance = 0.0;
  std::optional<double> variance_sigma;
  std::string how;
  if (darks.size() >= 3) {
    std::vector<double> t, v;
    for (const Dark& d : darks) {
      t.push_back(d.t);
      v.push_back(d.variance);
    }
    r.dark_fit = fit_line(t, v, {}, false, "channel " + r.channel + " dark variance fit");
    variance = r.dark_fit->intercept;
    variance_sigma = r.dark_fit->intercept_sigma;
    how = "σ²_y.dark extrapolated to t = 0 from " + std::to_string(darks.size()) +
          " dark exposure times";
  } else {
    variance = darks.front().variance;
    // Sample variance of n Gaussian differences: relative standard error √(2/(n − 1)).
    const std::size_t n = darks.front().pixels;
    if (n > 1)
      variance_sigma = variance * std::sqrt(2.0 / static_cast<double>(n - 1));
    how = "dark pair at the shortest exposure time" +
          std::string(n > 1 ? "" : " (uncertainty not estimated: pixel count unknown)");
  }
  if (variance < o.quantisation_floor_dn2) {
    r.warnings.push_back(
        "σ²_y.dark = " + std::to_string(variance) +
        " DN² is below 0.24 DN²: quantisation-limited, replaced by 0.24 DN² (EMVA 1288 §6.6)");
    variance = o.quantisation_floor_dn2;
    how += ", floored at 0.24 DN²";
  }
  const double sigma_dn = std::sqrt(variance);
  r.temporal_dark_noise_dn =
      present(sigma_dn, scaled_hypot(1.0 / (2.0 * sigma_dn), {variance_sigma}), how);
  if (!r.system_gain_dn_per_e.value) {
    r.temporal_dark_noise_e = absent("needs the system gain K, which is unidentifiable");
    return;
  }
  const double k = *r.system_gain_dn_per_e.value;
  const double net = variance - kQuantisationVarianceDn2;  // > 0: the floor 0.24 > 1/12
  const double sigma_e = std::sqrt(net) / k;
  const double d_variance = 1.0 / (2.0 * k * std::sqrt(net));
  const std::optional<double> variance_term =
      variance_sigma ? std::optional<double>(d_variance * *variance_sigma) : std::nullopt;
  const std::optional<double> sigma =
      scaled_hypot(1.0, {variance_term, scaled_hypot(sigma_e, {relative(r.system_gain_dn_per_e)})});
  r.temporal_dark_noise_e = present(sigma_e, sigma, "√(σ²_y.dark − 1/12 DN²) / K");
}

void saturation_and_responsivity(ChannelPtcResult& r) {
  const bool photons = r.irradiation_measure == "photons_per_pixel";
  const bool have_k = r.system_gain_dn_per_e.value.has_value();
  // Responsivity over the K fit range (§6.7).
  if (!photons) {
    const std::string why = "no photon counts given: R and η need the irradiation in photons";
    r.responsivity_dn_per_photon = absent(why);
    r.quantum_efficiency = absent(why);
  } else {
    std::vector<double> x, y;
    for (std::size_t i : r.gain_fit_points) {
      x.push_back(*r.points[i].photons_per_pixel);
      y.push_back(signal(r.points[i]));
    }
    if (x.size() < 3) {
      r.responsivity_dn_per_photon =
          absent(std::to_string(x.size()) + " step(s) in the fit range: R needs at least 3");
    } else if (!spans(x) || !spans(y)) {
      r.responsivity_dn_per_photon =
          absent("the " +
                 std::string(spans(x) ? "signal (" + range_text(y) + " DN)"
                                      : "photon count (" + range_text(x) + ")") +
                 " does not vary over the fit range: R is a slope and needs values that differ by "
                 "at least a factor of 2");
    } else {
      r.responsivity_fit = fit_line(x, y, {}, true, "channel " + r.channel + " responsivity fit");
      r.responsivity_dn_per_photon =
          present(r.responsivity_fit->slope, r.responsivity_fit->slope_sigma,
                  "through the origin, K fit range");
    }
    if (!r.responsivity_dn_per_photon.value || !have_k) {
      r.quantum_efficiency =
          absent(have_k ? "needs R, which is unidentifiable" : "needs K, which is unidentifiable");
    } else {
      const double eta = *r.responsivity_dn_per_photon.value / *r.system_gain_dn_per_e.value;
      const std::optional<double> sigma = scaled_hypot(
          eta, {relative(r.responsivity_dn_per_photon), relative(r.system_gain_dn_per_e)});
      // η > 1 is impossible (one photon frees at most one electron in the visible): beyond
      // its uncertainty it says the photon counts or K are wrong, not a number to report.
      if (eta - 3.0 * sigma.value_or(0.0) > 1.0) {
        char text[96];
        std::snprintf(text, sizeof text, "%.4g", eta);
        r.quantum_efficiency =
            absent("R / K = " + std::string(text) +
                   " exceeds 1, which no sensor can: the photon counts or K are wrong");
        r.warnings.push_back("the quantum efficiency R / K = " + std::string(text) +
                             " exceeds 1: check the photon counts (μ_p) against the gain");
      } else {
        r.quantum_efficiency = present(eta, sigma, "R / K");
      }
    }
  }
  if (!r.saturation_index) {
    r.saturation_signal_dn = absent(r.saturation_note);
    r.saturation_capacity_e = absent(r.saturation_note);
    r.saturation_capacity_photons = absent(r.saturation_note);
    return;
  }
  const PtcPoint& sat = r.points[*r.saturation_index];
  // Read off one step (the variance maximum): no uncertainty is estimated, so none is given.
  r.saturation_signal_dn =
      present(signal(sat), std::nullopt, "μ_y − μ_y.dark at the variance maximum");
  if (photons)
    r.saturation_capacity_photons =
        present(*sat.photons_per_pixel, std::nullopt, "μ_p at the variance maximum");
  else
    r.saturation_capacity_photons = absent("no photon counts given");
  if (!have_k) {
    r.saturation_capacity_e = absent("needs K, which is unidentifiable");
  } else if (photons && r.quantum_efficiency.value) {
    const double e = *r.quantum_efficiency.value * *sat.photons_per_pixel;
    r.saturation_capacity_e =
        present(e, scaled_hypot(e, {relative(r.quantum_efficiency)}), "η μ_p.sat (EMVA 1288 §2.4)");
  } else {
    const double e = signal(sat) / *r.system_gain_dn_per_e.value;
    r.saturation_capacity_e =
        present(e, scaled_hypot(e, {relative(r.system_gain_dn_per_e)}), "(μ_y.sat − μ_y.dark) / K");
  }
}

std::string options_note(const PtcOptions& o) {
  return o.exposure_time_is_irradiation
             ? "all steps share one exposure time and no photon counts are given: no irradiation "
               "to fit against"
             : "no photon counts and the source level varies: no irradiation to fit against";
}

// §6.8: a line minimising the relative deviations between 5 % and 95 % of saturation.
void linearity(ChannelPtcResult& r, const PtcOptions& o) {
  r.linearity_deviation_pct.assign(r.points.size(), std::nullopt);
  std::string why;
  if (r.irradiation_measure.empty())
    why = options_note(o);
  else if (!r.saturation_index)
    why = "the range 5 %–95 % of saturation needs the saturation point: " + r.saturation_note;
  if (why.empty()) {
    const double sat = signal(r.points[*r.saturation_index]);
    std::vector<double> x, y, w;
    for (std::size_t i = 0; i <= *r.saturation_index; ++i) {
      const double s = signal(r.points[i]);
      if (s < o.linearity_min_fraction * sat || s > o.linearity_max_fraction * sat || s <= 0.0)
        continue;
      r.linearity_fit_points.push_back(i);
      x.push_back(r.irradiation_measure == "photons_per_pixel" ? *r.points[i].photons_per_pixel
                                                               : r.points[i].exposure_s);
      y.push_back(s);
      w.push_back(1.0 / s);  // residual (y − fit) / y: the relative deviation
    }
    const bool spread =
        !x.empty() && *std::max_element(x.begin(), x.end()) > *std::min_element(x.begin(), x.end());
    if (x.size() < o.min_fit_points || !spread) {
      why = std::to_string(x.size()) +
            " step(s) between 5 % and 95 % of saturation: the linearity fit needs at least " +
            std::to_string(o.min_fit_points);
    } else {
      r.linearity_fit = fit_line(x, y, w, false, "channel " + r.channel + " linearity fit");
      double lo = std::numeric_limits<double>::infinity();
      double hi = -lo;
      for (std::size_t k = 0; k < x.size(); ++k) {
        const double fit = r.linearity_fit->slope * x[k] + r.linearity_fit->intercept;
        if (fit <= 0.0)
          continue;
        const double dev = 100.0 * (y[k] - fit) / fit;
        r.linearity_deviation_pct[r.linearity_fit_points[k]] = dev;
        lo = std::min(lo, dev);
        hi = std::max(hi, dev);
      }
      if (!std::isfinite(lo)) {
        why = "the linearity fit is not positive in its range";
      } else {
        const std::string note =
            std::to_string(x.size()) + " steps against " + r.irradiation_measure;
        // The extremes of the deviations (§6.8): statistics of the data, not estimates.
        r.linearity_error_min_pct = present(lo, std::nullopt, note);
        r.linearity_error_max_pct = present(hi, std::nullopt, note);
        return;
      }
    }
  }
  r.linearity_error_min_pct = absent(why);
  r.linearity_error_max_pct = absent(why);
}

}  // namespace

void PtcOptions::validate() const {
  check_fraction(gain_fit_max_fraction, "gain_fit_max_fraction");
  check_fraction(linearity_min_fraction, "linearity_min_fraction");
  check_fraction(linearity_max_fraction, "linearity_max_fraction");
  if (linearity_min_fraction >= linearity_max_fraction)
    throw Error({.field = "linearity_min_fraction",
                 .expected = "below linearity_max_fraction",
                 .got = std::to_string(linearity_min_fraction)},
                "invalid photon-transfer option");
  if (!std::isfinite(quantisation_floor_dn2) || quantisation_floor_dn2 <= kQuantisationVarianceDn2)
    throw Error({.field = "quantisation_floor_dn2",
                 .expected = "> 1/12 DN²",
                 .got = std::to_string(quantisation_floor_dn2)},
                "invalid photon-transfer option");
  if (min_fit_points < 3)
    throw Error(
        {.field = "min_fit_points", .expected = "≥ 3", .got = std::to_string(min_fit_points)},
        "invalid photon-transfer option");
}

ChannelPtcResult analyse_ptc_channel(const PtcChannelSeries& series, const PtcOptions& options) {
  options.validate();
  ChannelPtcResult r;
  r.channel = series.channel;
  r.points = series.points;
  for (std::size_t i = 0; i < r.points.size(); ++i)
    check_point(r.points[i], i, r.channel);
  if (series.floor_pixels > 0)
    r.warnings.push_back(std::to_string(series.floor_pixels) +
                         " photosite readings at DN 0: the offset clips the dark signal, which "
                         "biases the dark statistics");
  sort_points(r, options);
  find_saturation(r);
  fit_gain(r, options);
  dark_noise(r, options);
  saturation_and_responsivity(r);
  linearity(r, options);
  r.dsnu_e = absent("no spatial statistics (needs a stack of dark frames)");
  r.prnu_pct = absent("no spatial statistics (needs a stack of bright frames)");
  return r;
}

void add_nonuniformity(ChannelPtcResult& r, const SpatialChannelStats& bright,
                       const SpatialChannelStats& dark) {
  if (bright.frame_count < 2 || dark.frame_count < 2)
    throw Error(
        {.field = "frame_count",
         .expected = "≥ 2 frames in each stack",
         .got = std::to_string(bright.frame_count) + ", " + std::to_string(dark.frame_count)},
        "spatial statistics need stacks");
  // §8.2: the spatial variance of the average of L frames still holds σ²_y.stack / L.
  const double s2_dark =
      dark.spatial_variance_dn2 - dark.stack_temporal_variance_dn2 / dark.frame_count;
  const double s2_bright =
      bright.spatial_variance_dn2 - bright.stack_temporal_variance_dn2 / bright.frame_count;
  // Relative SE of a sample variance over n photosites, √(2/(n − 1)) (Gaussian approximation).
  const auto se = [](const SpatialChannelStats& s) {
    return s.spatial_variance_dn2 *
           std::sqrt(2.0 / static_cast<double>(std::max<std::size_t>(s.used_pixels, 2) - 1));
  };
  if (s2_dark <= 0.0) {
    r.dsnu_e =
        absent("the dark spatial variance is not above its temporal part: DSNU not resolved");
  } else if (!r.system_gain_dn_per_e.value) {
    r.dsnu_e = absent("needs K, which is unidentifiable");
  } else {
    const double k = *r.system_gain_dn_per_e.value;
    const double dsnu = std::sqrt(s2_dark) / k;
    r.dsnu_e = present(
        dsnu, scaled_hypot(dsnu, {se(dark) / (2.0 * s2_dark), relative(r.system_gain_dn_per_e)}),
        "s_y.dark / K (EMVA 1288 §8.3)");
  }
  const double net = s2_bright - std::max(s2_dark, 0.0);
  const double signal_dn = bright.mean_dn - dark.mean_dn;
  if (net <= 0.0 || signal_dn <= 0.0) {
    r.prnu_pct =
        absent(signal_dn <= 0.0
                   ? "the bright stack is not above the dark level"
                   : "the bright spatial variance is not above the dark one: PRNU not resolved");
  } else {
    const double prnu = 100.0 * std::sqrt(net) / signal_dn;
    r.prnu_pct = present(prnu, prnu * std::hypot(se(bright), se(dark)) / (2.0 * net),
                         "√(s²_y − s²_y.dark) / (μ_y − μ_y.dark) (EMVA 1288 §8.3)");
  }
}

}  // namespace rv::calib

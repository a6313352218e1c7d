#include "rv/color/delta_e.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "rv/core/angles.hpp"
#include "rv/core/error.hpp"

namespace rv::color {
namespace {

void require_finite(const char* function, const char* name, double value) {
  if (!std::isfinite(value)) {
    std::ostringstream out;
    out << "rv::color::" << function << ": input " << name << " is not finite (" << value << ")";
    throw Error(out.str());
  }
}

void require_finite(const char* function, const Lab& lab, const char* which) {
  const std::string prefix(which);
  require_finite(function, (prefix + ".L").c_str(), lab.L);
  require_finite(function, (prefix + ".a").c_str(), lab.a);
  require_finite(function, (prefix + ".b").c_str(), lab.b);
}

void require_positive_factor(const char* name, double value) {
  require_finite("delta_e_ciede2000", name, value);
  if (!(value > 0.0)) {
    std::ostringstream out;
    out << "rv::color::delta_e_ciede2000: parametric factor " << name << " must be > 0, got "
        << value;
    throw Error(out.str());
  }
}

// sqrt(C^7 / (C^7 + 25^7)), the chroma weight inside G and R_C, written as
// 1 / sqrt(1 + (25/C)^7) so that C^7 cannot overflow for large chroma.
double chroma_weight(double chroma) {
  if (chroma == 0.0)
    return 0.0;
  const double r = 25.0 / chroma;
  const double r2 = r * r;
  return 1.0 / std::sqrt(1.0 + r2 * r2 * r2 * r);
}

// Hue angle in degrees in [0, 360) (Sharma et al. 2005, step 1, h'_i): atan2(b, a') with the
// convention h' = 0 when a' = b = 0 (zero chroma), where atan2 itself would depend on the
// signs of the zeros.
double hue_degrees(double b, double a_prime) {
  if (b == 0.0 && a_prime == 0.0)
    return 0.0;
  double h = std::atan2(b, a_prime) * kDegreesPerRadian;
  if (h < 0.0)
    h += 360.0;
  if (h >= 360.0)
    h -= 360.0;  // -tiny + 360 rounds to 360
  return h;
}

}  // namespace

DeltaEMetric parse_delta_e_metric(std::string_view name, std::string_view field) {
  if (name == "cie76")
    return DeltaEMetric::cie76;
  if (name == "ciede2000")
    return DeltaEMetric::ciede2000;
  ErrorContext context;
  context.field = std::string(field);
  context.expected = "one of cie76, ciede2000";
  context.got = "'" + std::string(name) + "'";
  throw Error(std::move(context), "unknown colour-difference metric");
}

std::string_view delta_e_metric_name(DeltaEMetric metric) {
  switch (metric) {
    case DeltaEMetric::cie76:
      return "cie76";
    case DeltaEMetric::ciede2000:
      return "ciede2000";
  }
  return "unknown";
}

double delta_e_cie76(const Lab& lab1, const Lab& lab2) {
  require_finite("delta_e_cie76", lab1, "lab1");
  require_finite("delta_e_cie76", lab2, "lab2");
  // CIE 15:2004 section 8.3.1: Delta E*ab = sqrt(dL*^2 + da*^2 + db*^2).
  return std::hypot(lab2.L - lab1.L, lab2.a - lab1.a, lab2.b - lab1.b);
}

double delta_e_ciede2000(const Lab& lab1, const Lab& lab2, double kL, double kC, double kH) {
  require_finite("delta_e_ciede2000", lab1, "lab1");
  require_finite("delta_e_ciede2000", lab2, "lab2");
  require_positive_factor("kL", kL);
  require_positive_factor("kC", kC);
  require_positive_factor("kH", kH);

  // Step 1: C*_i, mean C*, G, a'_i, C'_i, h'_i.
  const double c1 = std::hypot(lab1.a, lab1.b);
  const double c2 = std::hypot(lab2.a, lab2.b);
  const double g = 0.5 * (1.0 - chroma_weight(0.5 * (c1 + c2)));
  const double a1p = (1.0 + g) * lab1.a;
  const double a2p = (1.0 + g) * lab2.a;
  const double c1p = std::hypot(a1p, lab1.b);
  const double c2p = std::hypot(a2p, lab2.b);
  const double h1p = hue_degrees(lab1.b, a1p);
  const double h2p = hue_degrees(lab2.b, a2p);

  // Step 2: dL', dC', dh' (0 if either chroma is zero, else the hue step in (-180, 180]),
  // dH' = 2 sqrt(C'1 C'2) sin(dh'/2).
  const double delta_lp = lab2.L - lab1.L;
  const double delta_cp = c2p - c1p;
  const double chroma_product = c1p * c2p;
  double delta_hp = 0.0;
  if (chroma_product != 0.0) {
    delta_hp = h2p - h1p;
    if (delta_hp > 180.0) {
      delta_hp -= 360.0;
    } else if (delta_hp < -180.0) {
      delta_hp += 360.0;
    }
  }
  const double delta_big_hp =
      2.0 * std::sqrt(chroma_product) * std::sin(0.5 * delta_hp * kRadiansPerDegree);

  // Step 3: means, weighting functions, rotation term.
  const double l_mean = 0.5 * (lab1.L + lab2.L);
  const double c_mean_p = 0.5 * (c1p + c2p);
  // Mean hue: h1' + h2' if a chroma is zero (no division by 2: the other hue is 0 then);
  // the plain mean if the hues are within 180 degrees; otherwise the mean of the hues taken
  // the short way round, shifted by +-360/2 to stay in [0, 360).
  double h_mean_p = h1p + h2p;
  if (chroma_product != 0.0) {
    if (std::abs(h1p - h2p) <= 180.0) {
      h_mean_p = 0.5 * (h1p + h2p);
    } else if (h1p + h2p < 360.0) {
      h_mean_p = 0.5 * (h1p + h2p + 360.0);
    } else {
      h_mean_p = 0.5 * (h1p + h2p - 360.0);
    }
  }
  const double t = 1.0 - 0.17 * std::cos((h_mean_p - 30.0) * kRadiansPerDegree) +
                   0.24 * std::cos(2.0 * h_mean_p * kRadiansPerDegree) +
                   0.32 * std::cos((3.0 * h_mean_p + 6.0) * kRadiansPerDegree) -
                   0.20 * std::cos((4.0 * h_mean_p - 63.0) * kRadiansPerDegree);
  const double hue_offset = (h_mean_p - 275.0) / 25.0;
  const double delta_theta = 30.0 * std::exp(-hue_offset * hue_offset);  // degrees
  const double r_c = 2.0 * chroma_weight(c_mean_p);
  const double l_offset_2 = (l_mean - 50.0) * (l_mean - 50.0);
  const double s_l = 1.0 + 0.015 * l_offset_2 / std::sqrt(20.0 + l_offset_2);
  const double s_c = 1.0 + 0.045 * c_mean_p;
  const double s_h = 1.0 + 0.015 * c_mean_p * t;
  const double r_t = -std::sin(2.0 * delta_theta * kRadiansPerDegree) * r_c;

  const double l_term = delta_lp / (kL * s_l);
  const double c_term = delta_cp / (kC * s_c);
  const double h_term = delta_big_hp / (kH * s_h);
  const double sum = l_term * l_term + c_term * c_term + h_term * h_term + r_t * c_term * h_term;
  // |R_T| < 2, so the quadratic form is >= 0; the max only guards against rounding.
  const double result = std::sqrt(std::max(sum, 0.0));
  if (!std::isfinite(result)) {
    std::ostringstream out;
    out << "rv::color::delta_e_ciede2000: result is not finite (" << result
        << "): the inputs are out of range";
    throw Error(out.str());
  }
  return result;
}

double delta_e(DeltaEMetric metric, const Lab& lab1, const Lab& lab2) {
  switch (metric) {
    case DeltaEMetric::cie76:
      return delta_e_cie76(lab1, lab2);
    case DeltaEMetric::ciede2000:
      return delta_e_ciede2000(lab1, lab2);
  }
  throw Error("rv::color::delta_e: unknown metric");
}

}  // namespace rv::color

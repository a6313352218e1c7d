#pragma once
// The best straight line y = a + b x through points with errors in both coordinates
// (York, Evensen, López Martínez & De Basabe Delgado 2004, "Unified equations for the slope,
// intercept, and standard errors of the best straight line", Am. J. Phys. 72, 367–375).
// The aerial-perspective fit uses it because both the near and the far radiance of a feature
// pair are measured, each with its own standard error; ordinary least squares would bias the
// slope (the transmittance) towards zero by the near radiances' scatter (regression dilution).
#include <cstddef>
#include <span>
#include <vector>

namespace rv::composite {

struct YorkPoint {
  double x = 0.0;
  double sigma_x = 0.0;  // standard error of x, ≥ 0
  double y = 0.0;
  double sigma_y = 0.0;      // standard error of y, ≥ 0
  double correlation = 0.0;  // r_i between the errors of x and y, in [−1, 1]
};

struct YorkLineFit {
  double intercept = 0.0;              // a
  double slope = 0.0;                  // b
  double sigma_intercept = 0.0;        // York 2004 eq. (13b)
  double sigma_slope = 0.0;            // York 2004 eq. (13a)
  double covariance = 0.0;             // cov(a, b) = −x̄ σ_b² (York 2004, §III)
  double chi_square = 0.0;             // S = Σ W_i (y_i − b x_i − a)², York 2004 eq. (2)
  std::size_t degrees_of_freedom = 0;  // n − 2
  double reduced_chi_square = 0.0;     // S / (n − 2); 0 when n = 2
  std::vector<double> residuals;       // y_i − a − b x_i
  std::vector<double> weights;         // W_i, York 2004 eq. (3): 1 / var(y_i − b x_i)
  std::size_t iterations = 0;
};

// Iterates York 2004 §III steps 1–8 from the ordinary least-squares slope until the slope
// changes by less than 1e-14 of itself (at most 200 iterations). Needs ≥ 2 points, finite
// values, and for every point σ_y² + b² σ_x² > 0 at the slopes visited; rv::Error otherwise
// (also when the x values do not differ or the iteration does not converge).
YorkLineFit york_line_fit(std::span<const YorkPoint> points);

}  // namespace rv::composite

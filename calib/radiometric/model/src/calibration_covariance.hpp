#pragma once
// A sub-block of a calibration's parameter covariance, for propagation (GUM, JCGM 100:2008,
// §5.2.2 eq. 13: u² = Σ_ij g_i g_j C_ij). Parameters are looked up by name in
// SphereFitResult::parameter_names; a parameter the covariance lacks contributes its
// estimate's σ² on the diagonal (`fallback_sigma`), 0 when it was held fixed.
#include <cstddef>
#include <string>
#include <vector>

#include "rv/calib/radiometric_calibration.hpp"

namespace rv::calib::detail {

class CovarianceBlock {
 public:
  CovarianceBlock(const SphereFitResult& fit, const std::vector<std::string>& names,
                  const std::vector<double>& fallback_sigma);
  std::size_t size() const noexcept { return n_; }
  // gᵀ C g for a gradient of size() values.
  double quadratic_form(const double* gradient) const noexcept {
    double sum = 0.0;
    for (std::size_t i = 0; i < n_; ++i) {
      double row = 0.0;
      for (std::size_t j = 0; j < n_; ++j)
        row += c_[i * n_ + j] * gradient[j];
      sum += gradient[i] * row;
    }
    return sum;
  }

 private:
  std::size_t n_ = 0;
  std::vector<double> c_{};
};

}  // namespace rv::calib::detail

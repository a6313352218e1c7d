#include "calibration_covariance.hpp"

namespace rv::calib::detail {

CovarianceBlock::CovarianceBlock(const SphereFitResult& fit, const std::vector<std::string>& names,
                                 const std::vector<double>& fallback_sigma)
    : n_(names.size()), c_(names.size() * names.size(), 0.0) {
  const std::size_t total = fit.parameter_names.size();
  std::vector<std::size_t> index(n_, total);
  for (std::size_t i = 0; i < n_; ++i)
    for (std::size_t k = 0; k < total; ++k)
      if (fit.parameter_names[k] == names[i])
        index[i] = k;
  const bool have = fit.covariance.size() == total * total;
  for (std::size_t i = 0; i < n_; ++i) {
    if (!have || index[i] == total) {
      c_[i * n_ + i] = fallback_sigma[i] * fallback_sigma[i];
      continue;
    }
    for (std::size_t j = 0; j < n_; ++j)
      if (index[j] != total)
        c_[i * n_ + j] = fit.covariance[index[i] * total + index[j]];
  }
}

}  // namespace rv::calib::detail

#pragma once
// Cost functors of the sphere fit (private). Residuals are dimensionless: (mean − μ) / σ.
#include <ceres/ceres.h>

#include "rv/calib/vignetting_model.hpp"

namespace rv::calib::detail {

// A lit block. Parameter blocks:
//   level [B (DN), D (DN/s)], gain [r: R = R0 r], nonlin [β], vign [cx_n, cy_n, k2, k4, k6]
//   with cx = x_ref + h cx_n (likewise y), tau [τ_k].
// μ = B + D τ t + S (1 + β S / W),  S = R0 L t · r · τ · V(x, y)   (sphere_fit.hpp)
struct LitResidual {
  double scale_dn;  // R0 L t: the signal for r = τ = V = 1, DN
  double t_s, x_px, y_px, position_variance_px2, x_ref_px, y_ref_px, h_px, span_dn, mean_dn,
      inv_sigma;
  template <typename T>
  bool operator()(const T* level, const T* gain, const T* nonlin, const T* vign, const T* tau,
                  T* residual) const {
    const T cx = T(x_ref_px) + T(h_px) * vign[0];
    const T cy = T(y_ref_px) + T(h_px) * vign[1];
    const T v = VignettingModel::block_mean(T(x_px), T(y_px), cx, cy, vign[2], vign[3], vign[4],
                                            h_px, position_variance_px2);
    const T s = T(scale_dn) * gain[0] * tau[0] * v;
    const T mu = level[0] + level[1] * tau[0] * T(t_s) + s * (T(1.0) + nonlin[0] * s / T(span_dn));
    residual[0] = (T(mean_dn) - mu) * T(inv_sigma);
    return true;
  }
  static ceres::CostFunction* Create(const LitResidual& r) {
    return new ceres::AutoDiffCostFunction<LitResidual, 1, 2, 1, 1, 5, 1>(new LitResidual(r));
  }
};

// The same residual with analytic derivatives (autodiff Jets are slow in Debug builds; the
// test checks these against numeric differentiation with ceres::GradientChecker).
class LitCost : public ceres::SizedCostFunction<1, 2, 1, 1, 5, 1> {
 public:
  explicit LitCost(const LitResidual& r) : r_(r) {}
  bool Evaluate(double const* const* p, double* residual, double** jacobians) const override {
    const double* level = p[0];
    const double gain = p[1][0], beta = p[2][0], tau = p[4][0];
    const double* vign = p[3];
    const double cx = r_.x_ref_px + r_.h_px * vign[0], cy = r_.y_ref_px + r_.h_px * vign[1];
    const double dx = (r_.x_px - cx) / r_.h_px, dy = (r_.y_px - cy) / r_.h_px;
    const double s = dx * dx + dy * dy;
    const double q = 2.0 * r_.position_variance_px2 / (r_.h_px * r_.h_px);
    const double k2 = vign[2], k4 = vign[3], k6 = vign[4];
    const double v =
        1.0 + s * (k2 + s * (k4 + s * k6)) + q * (k2 + 4.0 * k4 * s + 9.0 * k6 * s * s);
    const double a = r_.scale_dn;
    const double signal = a * gain * tau * v;
    const double mu =
        level[0] + level[1] * tau * r_.t_s + signal * (1.0 + beta * signal / r_.span_dn);
    residual[0] = (r_.mean_dn - mu) * r_.inv_sigma;
    if (jacobians == nullptr)
      return true;
    const double w = -r_.inv_sigma;
    const double dmu_ds = 1.0 + 2.0 * beta * signal / r_.span_dn;
    if (jacobians[0]) {
      jacobians[0][0] = w;
      jacobians[0][1] = w * tau * r_.t_s;
    }
    if (jacobians[1])
      jacobians[1][0] = w * dmu_ds * a * tau * v;
    if (jacobians[2])
      jacobians[2][0] = w * signal * signal / r_.span_dn;
    if (jacobians[3]) {
      const double f = w * dmu_ds * a * gain * tau;
      const double dv_ds = k2 + 2.0 * k4 * s + 3.0 * k6 * s * s + q * (4.0 * k4 + 18.0 * k6 * s);
      jacobians[3][0] = f * dv_ds * (-2.0 * dx);
      jacobians[3][1] = f * dv_ds * (-2.0 * dy);
      jacobians[3][2] = f * (s + q);
      jacobians[3][3] = f * (s * s + 4.0 * q * s);
      jacobians[3][4] = f * (s * s * s + 9.0 * q * s * s);
    }
    if (jacobians[4])
      jacobians[4][0] = w * (level[1] * r_.t_s + dmu_ds * a * gain * v);
    return true;
  }

 private:
  LitResidual r_;
};

class DarkCost : public ceres::SizedCostFunction<1, 2, 1> {
 public:
  DarkCost(double t_s, double mean_dn, double inv_sigma)
      : t_s_(t_s), mean_dn_(mean_dn), inv_sigma_(inv_sigma) {}
  bool Evaluate(double const* const* p, double* residual, double** jacobians) const override {
    const double* level = p[0];
    const double tau = p[1][0];
    residual[0] = (mean_dn_ - (level[0] + level[1] * tau * t_s_)) * inv_sigma_;
    if (jacobians == nullptr)
      return true;
    if (jacobians[0]) {
      jacobians[0][0] = -inv_sigma_;
      jacobians[0][1] = -inv_sigma_ * tau * t_s_;
    }
    if (jacobians[1])
      jacobians[1][0] = -inv_sigma_ * level[1] * t_s_;
    return true;
  }

 private:
  double t_s_, mean_dn_, inv_sigma_;
};

// A dark block: μ = B + D τ t. Parameter blocks: level [B, D], tau [τ_k].
struct DarkResidual {
  double t_s, mean_dn, inv_sigma;
  template <typename T>
  bool operator()(const T* level, const T* tau, T* residual) const {
    residual[0] = (T(mean_dn) - (level[0] + level[1] * tau[0] * T(t_s))) * T(inv_sigma);
    return true;
  }
  static ceres::CostFunction* Create(const DarkResidual& r) {
    return new ceres::AutoDiffCostFunction<DarkResidual, 1, 2, 1>(new DarkResidual(r));
  }
};

}  // namespace rv::calib::detail

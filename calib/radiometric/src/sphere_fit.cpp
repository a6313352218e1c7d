#include "rv/calib/sphere_fit.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "rv/core/error.hpp"
#include "sphere_covariance.hpp"
#include "sphere_residuals.hpp"
#include "variance_model.hpp"

namespace rv::calib {
namespace {

constexpr const char* kChannelNames[kRadiometricChannels] = {"r", "g", "b"};

struct ChannelParameters {
  std::array<double, 2> level{};  // B, D
  double gain = 1.0;              // r
  double nonlin = 0.0;            // β
  std::array<double, 5> vign{};   // cx_n, cy_n, k2, k4, k6
  double r0 = 1.0;                // R = r0 · gain
  NoiseModel noise{};
};

class TraceCallback : public ceres::IterationCallback {
 public:
  explicit TraceCallback(std::vector<FitIteration>& trace) : trace_(trace) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    trace_.push_back({.iteration = s.iteration,
                      .cost = s.cost,
                      .time_s = s.cumulative_time_in_seconds,
                      .step_norm = s.step_norm});
    return ceres::SOLVER_CONTINUE;
  }

 private:
  std::vector<FitIteration>& trace_;
};

double median(std::vector<double> v) {
  if (v.empty())
    return 0.0;
  const auto mid = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

std::size_t speed_index(const std::vector<double>& speeds, double t) {
  for (std::size_t k = 0; k < speeds.size(); ++k)
    if (std::abs(speeds[k] - t) <= 1e-6 * t)
      return k;
  return speeds.size();
}

}  // namespace

void SphereFitOptions::validate() const {
  if (block_px != 0 && (block_px < 2 || block_px % 2 != 0))
    throw Error({.field = "block_px",
                 .expected = "0 (automatic) or an even size ≥ 2",
                 .got = std::to_string(block_px)},
                "invalid sphere-fit option");
  if (!(loss_scale > 0.0) || !std::isfinite(loss_scale))
    throw Error({.field = "loss_scale", .expected = "> 0", .got = std::to_string(loss_scale)},
                "invalid sphere-fit option");
  if (max_iterations < 1)
    throw Error(
        {.field = "max_iterations", .expected = "≥ 1", .got = std::to_string(max_iterations)},
        "invalid sphere-fit option");
}

SphereFitResult fit_sphere(
    const std::vector<SphereFrame>& frames,
    const std::vector<std::array<double, kRadiometricChannels>>& band_radiance,
    const SphereFitOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  options.validate();
  if (frames.empty())
    throw Error({.field = "series", .expected = "raw frames"}, "empty sphere series");
  for (const auto& settings : band_radiance)
    for (const double l : settings)
      if (!(l > 0.0) || !std::isfinite(l))
        throw Error(
            {.field = "band radiance", .expected = "> 0 and finite", .got = std::to_string(l)},
            "invalid source band radiance");
  const raw::RawMosaic& first = frames.front().mosaic;
  std::size_t block_px = options.block_px;
  if (block_px == 0) {
    block_px = 16;
    while ((first.width / block_px) * (first.height / block_px) > 2000)
      block_px += 2;
  }
  const BlockTable table = block_means(frames, block_px);

  SphereFitResult result;
  result.width = table.width;
  result.height = table.height;
  result.block_px = block_px;
  result.cfa = first.cfa;
  result.white_level_dn = first.white_level_dn;
  result.frames = frames.size();

  // Shutter speeds, ascending; the lit ones.
  std::vector<double> speeds;
  for (const SphereFrame& f : frames) {
    if (!(f.nominal_exposure_s > 0.0) || !std::isfinite(f.nominal_exposure_s))
      throw Error({.file = f.name,
                   .field = "exposure time",
                   .expected = "> 0 s",
                   .got = std::to_string(f.nominal_exposure_s)},
                  "frame without an exposure time");
    if (f.setting >= static_cast<int>(band_radiance.size()))
      throw Error({.file = f.name,
                   .field = "setting",
                   .expected = "< " + std::to_string(band_radiance.size())},
                  "frame names an unknown source setting");
    if (speed_index(speeds, f.nominal_exposure_s) == speeds.size())
      speeds.push_back(f.nominal_exposure_s);
    if (f.setting < 0)
      ++result.dark_frames;
  }
  std::sort(speeds.begin(), speeds.end());
  std::vector<std::size_t> frame_speed(frames.size());
  for (std::size_t f = 0; f < frames.size(); ++f)
    frame_speed[f] = speed_index(speeds, frames[f].nominal_exposure_s);
  std::vector<bool> speed_lit(speeds.size(), false), speed_dark(speeds.size(), false);
  for (const BlockMean& b : table.blocks) {
    (frames[b.frame].setting >= 0 ? speed_lit : speed_dark)[frame_speed[b.frame]] = true;
  }
  std::size_t gauge = speeds.size();
  for (std::size_t k = speeds.size(); k-- > 0;)
    if (speed_lit[k]) {
      gauge = k;
      break;
    }
  if (gauge == speeds.size())
    throw Error(
        {.field = "series", .expected = "lit frames with unsaturated blocks"},
        "no usable lit block in the sphere series (every lit block saturated, or no lit frame)");
  std::size_t dark_speeds = 0;
  for (std::size_t k = 0; k < speeds.size(); ++k)
    dark_speeds += speed_dark[k] ? 1U : 0U;
  // The non-linearity is identified by the certificate's ratio between settings seen at
  // the same exposure time. Within one setting every speed's free actual time absorbs any
  // dependence of DN on signal (only the vignetting's spread of signal would separate them,
  // so σ would balloon instead of saying so): with no speed seen at two settings, it is held
  // at 0 (linear) and named unidentifiable.
  std::vector<std::vector<int>> settings_at_speed(speeds.size());
  for (const BlockMean& b : table.blocks) {
    const int setting = frames[b.frame].setting;
    auto& seen = settings_at_speed[frame_speed[b.frame]];
    if (setting >= 0 && std::find(seen.begin(), seen.end(), setting) == seen.end())
      seen.push_back(setting);
  }
  // The black level is identified by dark frames, or by one exposure time seen at two source
  // settings (the certificate's ratio between them fixes the offset). Otherwise (one level,
  // or one setting at several speeds with free actual times) only the vignetting's spread of
  // signal would separate it from the responsivity: a rank-deficient fit whose pseudo-inverse
  // σ is tiny and whose value is wrong. It is held at the raws' stated black level and named.
  // A quadratic non-linearity needs three known signal levels at one speed: three settings,
  // or two settings and the black level from dark frames.
  std::size_t most_settings_at_a_speed = 0;
  for (const auto& seen : settings_at_speed)
    most_settings_at_a_speed = std::max(most_settings_at_a_speed, seen.size());
  const bool fit_dark = dark_speeds >= 2;
  const bool fit_black = dark_speeds >= 1 || most_settings_at_a_speed >= 2;
  const bool fit_nonlinearity =
      most_settings_at_a_speed >= 3 || (most_settings_at_a_speed >= 2 && dark_speeds >= 1);
  if (speeds.size() == 1)
    result.unidentifiable.push_back("shutter table: the series has one exposure time only");
  if (!fit_black)
    result.unidentifiable.push_back(
        "black level: no dark frames and no exposure time seen at two source settings; held at the "
        "raws' stated "
        "black level (" +
        std::to_string(first.black_level_dn) +
        " DN), so the responsivity and vignetting are conditional on it");
  if (!fit_dark)
    result.unidentifiable.push_back(
        dark_speeds == 0 ? "dark current: no dark frames (the black level absorbs the dark signal)"
                         : "dark current: dark frames at one exposure time only (not separable "
                           "from the black level)");
  if (!fit_nonlinearity)
    result.unidentifiable.push_back(most_settings_at_a_speed >= 2
                                        ? "non-linearity: two source settings at one exposure time "
                                          "and no dark frames (three signal levels are "
                                          "needed with the black level free); held at 0 (linear)"
                                        : "non-linearity: no exposure time seen at two source "
                                          "settings (the shutter table absorbs it); "
                                          "held at 0 (linear)");
  for (std::size_t k = gauge + 1; k < speeds.size(); ++k)
    result.unidentifiable.push_back("shutter speed " + std::to_string(speeds[k]) +
                                    " s: no unsaturated lit block (longer than the gauge speed)");
  for (std::size_t k = 0; k < gauge; ++k)
    if (!speed_lit[k])
      result.unidentifiable.push_back("shutter speed " + std::to_string(speeds[k]) +
                                      " s: no unsaturated lit block");

  // Starting values and the noise model, per channel.
  const double h =
      0.5 * std::hypot(static_cast<double>(table.width), static_cast<double>(table.height));
  const double x_ref = 0.5 * static_cast<double>(table.width);
  const double y_ref = 0.5 * static_cast<double>(table.height);
  std::array<ChannelParameters, kRadiometricChannels> p{};
  for (int c = 0; c < kRadiometricChannels; ++c) {
    auto& cp = p[static_cast<std::size_t>(c)];
    std::vector<double> dark_means;
    for (const BlockMean& b : table.blocks)
      if (b.channel == c && frames[b.frame].setting < 0)
        dark_means.push_back(b.mean_dn);
    cp.level[0] =
        dark_means.empty() ? static_cast<double>(first.black_level_dn) : median(dark_means);
    std::vector<double> signal, variance, ratio;
    for (const BlockMean& b : table.blocks) {
      if (b.channel != c)
        continue;
      const double s = b.mean_dn - cp.level[0];
      signal.push_back(s);
      variance.push_back(b.variance_dn2);
      const SphereFrame& f = frames[b.frame];
      if (f.setting >= 0 && s > 0.0)
        ratio.push_back(
            s / (band_radiance[static_cast<std::size_t>(f.setting)][static_cast<std::size_t>(c)] *
                 f.nominal_exposure_s));
    }
    cp.noise = detail::fit_variance_model(signal, variance);
    cp.r0 = median(ratio);
    if (!(cp.r0 > 0.0) || !std::isfinite(cp.r0))
      throw Error({.field = std::string("channel ") + kChannelNames[c],
                   .expected = "unsaturated lit blocks above the black level"},
                  "no usable lit signal (every lit block saturated or at black)");
  }

  // The problem.
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  std::unique_ptr<ceres::LossFunction> loss;
  if (options.loss == SphereFitOptions::Loss::huber)
    loss = std::make_unique<ceres::HuberLoss>(options.loss_scale);
  if (options.loss == SphereFitOptions::Loss::cauchy)
    loss = std::make_unique<ceres::CauchyLoss>(options.loss_scale);
  std::vector<double> tau(speeds.size(), 1.0);
  std::vector<ceres::ResidualBlockId> ids;
  std::vector<std::size_t> cluster_of;
  std::vector<std::size_t> residual_block;  // index into table.blocks
  for (std::size_t i = 0; i < table.blocks.size(); ++i) {
    const BlockMean& b = table.blocks[i];
    const SphereFrame& f = frames[b.frame];
    auto& cp = p[static_cast<std::size_t>(b.channel)];
    const std::size_t k = frame_speed[b.frame];
    const double inv_sigma =
        1.0 / std::sqrt(detail::predicted_variance_dn2(cp.noise, b.mean_dn - cp.level[0]) /
                        static_cast<double>(b.pixels));
    ceres::ResidualBlockId id = nullptr;
    if (f.setting < 0) {
      id =
          problem.AddResidualBlock(new detail::DarkCost(f.nominal_exposure_s, b.mean_dn, inv_sigma),
                                   loss.get(), cp.level.data(), &tau[k]);
    } else {
      const double l =
          band_radiance[static_cast<std::size_t>(f.setting)][static_cast<std::size_t>(b.channel)];
      id = problem.AddResidualBlock(
          new detail::LitCost({cp.r0 * l * f.nominal_exposure_s, f.nominal_exposure_s, b.x_px,
                               b.y_px, b.position_variance_px2, x_ref, y_ref, h,
                               result.white_level_dn - cp.level[0], b.mean_dn, inv_sigma}),
          loss.get(), cp.level.data(), &cp.gain, &cp.nonlin, cp.vign.data(), &tau[k]);
    }
    ids.push_back(id);
    cluster_of.push_back(static_cast<std::size_t>(b.channel) * table.blocks_per_frame + b.block);
    residual_block.push_back(i);
  }
  result.residuals = ids.size();

  // Gauges and unidentifiable parameters: held constant, never reported as numbers.
  for (std::size_t k = 0; k < speeds.size(); ++k)
    if (k >= gauge || !speed_lit[k])
      problem.SetParameterBlockConstant(&tau[k]);
  for (auto& cp : p) {
    if (!fit_black) {
      cp.level = {static_cast<double>(first.black_level_dn), 0.0};
      problem.SetParameterBlockConstant(cp.level.data());
    } else if (!fit_dark) {
      cp.level[1] = 0.0;
      problem.SetManifold(cp.level.data(), new ceres::SubsetManifold(2, {1}));
    }
    if (!fit_nonlinearity)
      problem.SetParameterBlockConstant(&cp.nonlin);
    if (!options.fit_vignetting_centre)
      problem.SetManifold(cp.vign.data(), new ceres::SubsetManifold(5, {0, 1}));
  }

  ceres::Solver::Options solver;
  solver.max_num_iterations = options.max_iterations;
  solver.num_threads = std::max(1, options.threads);
  solver.logging_type = ceres::SILENT;
  solver.function_tolerance = 1e-12;
  solver.parameter_tolerance = 1e-12;
  solver.linear_solver_type = ceres::DENSE_QR;
  if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)) {
    solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    solver.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  } else if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE)) {
    solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    solver.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  }
  TraceCallback callback(result.trace);
  solver.callbacks.push_back(&callback);
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  result.solver_message = summary.message;
  if (!summary.IsSolutionUsable())
    throw Error({.field = "sphere fit", .expected = "a converged fit", .got = summary.message},
                "the sphere fit failed");

  // Free parameter blocks, in a fixed order, with their physical names and scales.
  std::vector<double*> blocks;
  std::vector<std::string> names;
  std::vector<double> scale;  // physical = scale × internal (+ offset, irrelevant here)
  std::vector<bool> is_free;
  const auto add_block = [&](double* block, std::vector<std::string> block_names,
                             std::vector<double> block_scale, std::vector<bool> free) {
    if (problem.IsParameterBlockConstant(block))
      return;
    blocks.push_back(block);
    for (std::size_t i = 0; i < block_names.size(); ++i) {
      names.push_back(block_names[i]);
      scale.push_back(block_scale[i]);
      is_free.push_back(free[i]);
    }
  };
  for (int c = 0; c < kRadiometricChannels; ++c) {
    auto& cp = p[static_cast<std::size_t>(c)];
    const std::string n = kChannelNames[c];
    add_block(cp.level.data(), {n + ".black_level_dn", n + ".dark_current_dn_per_s"}, {1.0, 1.0},
              {true, fit_dark});
    add_block(&cp.gain, {n + ".responsivity"}, {cp.r0}, {true});
    add_block(&cp.nonlin, {n + ".nonlinearity"}, {1.0}, {true});
    const bool centre = options.fit_vignetting_centre;
    add_block(cp.vign.data(),
              {n + ".vignetting.centre_x_px", n + ".vignetting.centre_y_px", n + ".vignetting.k2",
               n + ".vignetting.k4", n + ".vignetting.k6"},
              {h, h, 1.0, 1.0, 1.0}, {centre, centre, true, true, true});
  }
  for (std::size_t k = 0; k < speeds.size(); ++k)
    add_block(&tau[k], {"shutter[" + std::to_string(k) + "]"}, {1.0}, {true});
  const std::size_t n_params = names.size();
  std::size_t free_count = 0;
  for (const bool f : is_free)
    free_count += f ? 1U : 0U;
  result.parameters = free_count;
  if (result.residuals <= free_count)
    throw Error({.field = "sphere fit",
                 .expected = "more usable blocks than parameters",
                 .got = std::to_string(result.residuals) + " blocks, " +
                        std::to_string(free_count) + " parameters"},
                "too few unsaturated blocks to fit and estimate uncertainties");
  result.reduced_chi_square =
      2.0 * summary.final_cost / static_cast<double>(result.residuals - free_count);
  const detail::CovarianceOutcome cov = detail::parameter_covariance(
      problem, blocks, ids, cluster_of, kRadiometricChannels * table.blocks_per_frame,
      result.reduced_chi_square);
  result.covariance_method =
      cov.method + "; reported σ = max(model × reduced chi-square, block-clustered sandwich)";
  if (cov.rank_deficient)
    result.warnings.push_back(
        "the normal matrix is rank-deficient: some free parameters are not identified by this "
        "series; their uncertainties are pseudo-inverse values");
  // Reported covariance: the larger of the two per parameter, correlations from the sandwich.
  result.covariance.assign(n_params * n_params, 0.0);
  std::vector<double> sd_model(n_params), sd_cluster(n_params), sd(n_params);
  for (std::size_t i = 0; i < n_params; ++i) {
    sd_model[i] = std::sqrt(std::max(0.0, cov.model[i * n_params + i])) * scale[i];
    sd_cluster[i] = std::sqrt(std::max(0.0, cov.cluster[i * n_params + i])) * scale[i];
    sd[i] = std::max(sd_model[i], sd_cluster[i]);
  }
  for (std::size_t i = 0; i < n_params; ++i)
    for (std::size_t j = 0; j < n_params; ++j) {
      const double ci = std::sqrt(std::max(0.0, cov.cluster[i * n_params + i]));
      const double cj = std::sqrt(std::max(0.0, cov.cluster[j * n_params + j]));
      const double rho =
          (ci > 0.0 && cj > 0.0) ? cov.cluster[i * n_params + j] / (ci * cj) : (i == j ? 1.0 : 0.0);
      result.covariance[i * n_params + j] = (is_free[i] && is_free[j]) ? rho * sd[i] * sd[j] : 0.0;
    }
  result.parameter_names = names;
  const auto estimate = [&](const std::string& name, double value) {
    Estimate e;
    for (std::size_t i = 0; i < n_params; ++i) {
      if (names[i] != name)
        continue;
      if (!is_free[i])
        break;
      e.value = value;
      e.sigma = sd[i];
      e.sigma_model = sd_model[i];
      e.sigma_cluster = sd_cluster[i];
      return e;
    }
    e.note = "not fitted (see unidentifiable)";
    return e;
  };

  for (int c = 0; c < kRadiometricChannels; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    auto& cp = p[cu];
    ChannelCalibration& out = result.channels[cu];
    const std::string n = kChannelNames[c];
    out.channel = n;
    out.responsivity = estimate(n + ".responsivity", cp.r0 * cp.gain);
    out.black_level_dn = estimate(n + ".black_level_dn", cp.level[0]);
    out.dark_current_dn_per_s = estimate(n + ".dark_current_dn_per_s", cp.level[1]);
    out.nonlinearity = estimate(n + ".nonlinearity", cp.nonlin);
    out.saturation_span_dn = result.white_level_dn - p[cu].level[0];
    out.vignetting = {.centre_x_px = x_ref + h * cp.vign[0],
                      .centre_y_px = y_ref + h * cp.vign[1],
                      .k2 = cp.vign[2],
                      .k4 = cp.vign[3],
                      .k6 = cp.vign[4],
                      .norm_radius_px = h};
    const std::array<double, 5> v{out.vignetting.centre_x_px, out.vignetting.centre_y_px,
                                  cp.vign[2], cp.vign[3], cp.vign[4]};
    const char* vn[5] = {"centre_x_px", "centre_y_px", "k2", "k4", "k6"};
    for (std::size_t i = 0; i < 5; ++i)
      out.vignetting_estimates[i] = estimate(n + ".vignetting." + vn[i], v[i]);
    out.noise = cp.noise;
    for (const auto& setting : band_radiance)
      out.band_radiance.push_back(setting[cu]);
    out.blocks_saturated = table.saturated_blocks[cu];
  }
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    ShutterSpeed s{.nominal_s = speeds[k], .ratio = {}};
    if (k == gauge) {
      s.ratio.value = 1.0;
      s.ratio.note = "gauge: the longest speed with unsaturated lit blocks";
    } else {
      s.ratio = estimate("shutter[" + std::to_string(k) + "]", tau[k]);
    }
    result.shutter.push_back(s);
  }

  // Residual statistics.
  ceres::Problem::EvaluateOptions evaluate;
  evaluate.residual_blocks = ids;
  evaluate.apply_loss_function = false;
  std::vector<double> residuals;
  double cost = 0.0;
  problem.Evaluate(evaluate, &cost, &residuals, nullptr, nullptr);
  std::array<double, 3> sum_rel2{};
  std::array<std::size_t, 3> lit{};
  result.blocks_x = table.width / block_px;
  result.blocks_y = table.height / block_px;
  for (std::size_t c = 0; c < 3; ++c) {
    result.residual_map_rel[c].assign(table.blocks_per_frame, 0.0);
    result.residual_map_frames[c].assign(table.blocks_per_frame, 0);
  }
  for (std::size_t r = 0; r < residuals.size(); ++r) {
    const BlockMean& b = table.blocks[residual_block[r]];
    auto& out = result.channels[static_cast<std::size_t>(b.channel)];
    ++out.blocks_used;
    if (std::abs(residuals[r]) > options.loss_scale)
      ++out.blocks_downweighted;
    if (frames[b.frame].setting >= 0) {
      const auto& cp = p[static_cast<std::size_t>(b.channel)];
      const double sigma =
          std::sqrt(detail::predicted_variance_dn2(cp.noise, b.mean_dn - cp.level[0]) /
                    static_cast<double>(b.pixels));
      const double signal = std::max(1.0, b.mean_dn - cp.level[0]);
      sum_rel2[static_cast<std::size_t>(b.channel)] += std::pow(residuals[r] * sigma / signal, 2);
      result.residual_map_rel[static_cast<std::size_t>(b.channel)][b.block] +=
          residuals[r] * sigma / signal;
      ++result.residual_map_frames[static_cast<std::size_t>(b.channel)][b.block];
      ++lit[static_cast<std::size_t>(b.channel)];
    }
  }
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < table.blocks_per_frame; ++i)
      if (result.residual_map_frames[c][i] > 0)
        result.residual_map_rel[c][i] /= static_cast<double>(result.residual_map_frames[c][i]);
  for (std::size_t c = 0; c < 3; ++c)
    result.channels[c].rms_residual_rel =
        lit[c] ? std::sqrt(sum_rel2[c] / static_cast<double>(lit[c])) : 0.0;
  result.fit_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace rv::calib

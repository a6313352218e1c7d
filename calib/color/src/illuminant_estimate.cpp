#include "rv/calib/illuminant_estimate.hpp"

#include <cmath>
#include <numbers>

#include <spdlog/fmt/fmt.h>

#include "rv/core/error.hpp"

namespace rv::calib {

IlluminantEstimate estimate_illuminant(const std::vector<PatchSample>& samples,
                                       const CheckerReference& reference,
                                       double consistency_warning_rel) {
  constexpr std::size_t kWhite = 18;  // patches 19–24 (1-based): white … black
  IlluminantEstimate out;
  std::array<double, 3> lc{}, cc{};
  std::array<std::vector<double>, 3> per_patch;
  for (std::size_t p = kWhite; p < 24 && p < samples.size(); ++p) {
    if (!samples[p].usable())
      continue;
    ++out.neutral_patches_used;
    for (std::size_t k = 0; k < 3; ++k) {
      const double c = reference.camera[p][k];
      if (!(c > 0))
        throw Error("illuminant estimate: a neutral patch has no reference response");
      lc[k] += samples[p].mean[k] * c;
      cc[k] += c * c;
      per_patch[k].push_back(std::numbers::pi * samples[p].mean[k] / c);
      if (p == kWhite) {
        if (!out.from_white)
          out.from_white.emplace();
        (*out.from_white)[k] = per_patch[k].back();
      }
    }
  }
  if (out.neutral_patches_used < 2) {
    throw Error({.field = "neutral patches",
                 .expected = "at least two usable (white … black)",
                 .got = std::to_string(out.neutral_patches_used)},
                "cannot estimate the illuminant at the chart");
  }
  for (std::size_t k = 0; k < 3; ++k) {
    out.from_ramp[k] = std::numbers::pi * lc[k] / cc[k];
    double mean = 0, var = 0;
    for (const double e : per_patch[k])
      mean += e / static_cast<double>(per_patch[k].size());
    for (const double e : per_patch[k])
      var += (e - mean) * (e - mean) / static_cast<double>(per_patch[k].size() - 1);
    out.ramp_spread_rel[k] = mean != 0 ? std::sqrt(var) / std::abs(mean) : 0.0;
    if (out.from_white && out.from_ramp[k] != 0) {
      if (!out.white_vs_ramp_rel)
        out.white_vs_ramp_rel.emplace();
      (*out.white_vs_ramp_rel)[k] = (*out.from_white)[k] / out.from_ramp[k] - 1.0;
    }
    if (out.ramp_spread_rel[k] > consistency_warning_rel) {
      out.warnings.push_back(fmt::format(
          "band {}: the grey ramp's illuminant estimates spread by {:.1f} % (> {:.1f} %): "
          "flare, an offset or a non-linear response",
          "RGB"[k], 100 * out.ramp_spread_rel[k], 100 * consistency_warning_rel));
    }
  }
  const auto& a = reference.band_illuminant;
  if (a[0] > 0 && a[1] > 0 && a[2] > 0 && out.from_ramp[1] != 0) {
    out.red_green_ratio_vs_assumed = (out.from_ramp[0] / out.from_ramp[1]) / (a[0] / a[1]);
    out.blue_green_ratio_vs_assumed = (out.from_ramp[2] / out.from_ramp[1]) / (a[2] / a[1]);
  }
  for (const double r : {out.red_green_ratio_vs_assumed, out.blue_green_ratio_vs_assumed}) {
    if (!std::isfinite(r))
      throw Error("illuminant estimate: non-finite colour ratio");
  }
  return out;
}

}  // namespace rv::calib

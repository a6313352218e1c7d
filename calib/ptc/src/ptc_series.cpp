#include "rv/calib/ptc_series.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rv/core/error.hpp"

namespace rv::calib {
namespace {

void check_record(const PairRecord& record, const std::string& field) {
  if (!std::isfinite(record.exposure_s) || record.exposure_s <= 0.0) {
    throw Error({.field = field + ".exposure_s",
                 .expected = "a finite time > 0 s",
                 .got = std::to_string(record.exposure_s)},
                "invalid exposure time");
  }
  if (record.photons_per_pixel &&
      (!std::isfinite(*record.photons_per_pixel) || *record.photons_per_pixel < 0.0)) {
    throw Error({.field = field + ".photons_per_pixel",
                 .expected = "a finite count ≥ 0",
                 .got = std::to_string(*record.photons_per_pixel)},
                "invalid photon count");
  }
}

bool same_time(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(a, b);
}

struct DarkSample {
  double exposure_s;
  PairChannelStats stats;
};

}  // namespace

std::vector<PtcChannelSeries> build_ptc_series(const std::vector<PairRecord>& bright,
                                               const std::vector<PairRecord>& dark) {
  if (bright.empty() || dark.empty()) {
    throw Error({.field = bright.empty() ? "bright" : "dark",
                 .expected = "at least one pair",
                 .got = "none"},
                "a photon-transfer series needs bright and dark pairs");
  }
  for (std::size_t i = 0; i < bright.size(); ++i)
    check_record(bright[i], "bright[" + std::to_string(i) + "]");
  for (std::size_t i = 0; i < dark.size(); ++i)
    check_record(dark[i], "dark[" + std::to_string(i) + "]");

  std::vector<PtcChannelSeries> series(kPtcChannelCount);
  for (int c = 0; c < kPtcChannelCount; ++c) {
    const auto ci = static_cast<std::size_t>(c);
    PtcChannelSeries& out = series[ci];
    out.channel = std::string(ptc_channel_name(c));
    // Darks of this channel sorted by time; repeated times averaged.
    std::vector<DarkSample> darks;
    for (const PairRecord& record : dark) {
      darks.push_back({record.exposure_s, record.stats[ci]});
      out.floor_pixels += record.stats[ci].floor_pixels;
    }
    std::sort(darks.begin(), darks.end(),
              [](const DarkSample& a, const DarkSample& b) { return a.exposure_s < b.exposure_s; });
    std::vector<DarkSample> merged;
    std::vector<int> counts;
    for (const DarkSample& d : darks) {
      if (!merged.empty() && same_time(merged.back().exposure_s, d.exposure_s)) {
        const double k = counts.back();
        merged.back().stats.mean_dn = (merged.back().stats.mean_dn * k + d.stats.mean_dn) / (k + 1);
        merged.back().stats.variance_dn2 =
            (merged.back().stats.variance_dn2 * k + d.stats.variance_dn2) / (k + 1);
        ++counts.back();
      } else {
        merged.push_back(d);
        counts.push_back(1);
      }
    }
    for (std::size_t i = 0; i < bright.size(); ++i) {
      const PairRecord& record = bright[i];
      const PairChannelStats& s = record.stats[ci];
      out.floor_pixels += s.floor_pixels;
      PtcPoint point;
      point.exposure_s = record.exposure_s;
      point.photons_per_pixel = record.photons_per_pixel;
      point.mean_dn = s.mean_dn;
      point.variance_dn2 = s.variance_dn2;
      point.saturated_fraction = s.saturated_fraction();
      point.pixel_count = s.used_pixels;
      const double t = record.exposure_s;
      const auto upper = std::find_if(merged.begin(), merged.end(), [t](const DarkSample& d) {
        return d.exposure_s >= t || same_time(d.exposure_s, t);
      });
      if (merged.size() == 1) {
        point.dark_mean_dn = merged.front().stats.mean_dn;
        point.dark_variance_dn2 = merged.front().stats.variance_dn2;
        point.dark_interpolated = !same_time(merged.front().exposure_s, t);
      } else if (upper != merged.end() && same_time(upper->exposure_s, t)) {
        point.dark_mean_dn = upper->stats.mean_dn;
        point.dark_variance_dn2 = upper->stats.variance_dn2;
      } else if (upper == merged.begin() || upper == merged.end()) {
        throw Error({.field = "bright[" + std::to_string(i) + "].exposure_s",
                     .expected = "a time within the dark pairs' range " +
                                 std::to_string(merged.front().exposure_s) + " … " +
                                 std::to_string(merged.back().exposure_s) + " s",
                     .got = std::to_string(t)},
                    "no dark pair to subtract (dark statistics are not extrapolated)");
      } else {
        // §3.1: the dark signal and its variance are linear in the exposure time.
        const DarkSample& hi = *upper;
        const DarkSample& lo = *(upper - 1);
        const double w = (t - lo.exposure_s) / (hi.exposure_s - lo.exposure_s);
        point.dark_mean_dn = lo.stats.mean_dn + w * (hi.stats.mean_dn - lo.stats.mean_dn);
        point.dark_variance_dn2 =
            lo.stats.variance_dn2 + w * (hi.stats.variance_dn2 - lo.stats.variance_dn2);
        point.dark_interpolated = true;
      }
      out.points.push_back(point);
    }
  }
  return series;
}

}  // namespace rv::calib

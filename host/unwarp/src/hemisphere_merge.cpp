#include "rv/unwarp/hemisphere_merge.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rv/core/angles.hpp"
#include "rv/core/error.hpp"
#include "rv/sphere/sphere_map.hpp"
#include "rv/unwarp/resample.hpp"
#include "rv/unwarp/unwarp_map.hpp"

namespace rv::unwarp {
namespace {

bool measured(const image::RadianceImage& m, std::size_t p) {
  return sphere::provenance_at(m, p) == sphere::Provenance::measured;
}

}  // namespace

image::RadianceImage merge_hemispheres(const image::RadianceImage& sky, const std::string& sky_name,
                                       const image::RadianceImage& ground,
                                       const std::string& ground_name, const MergeOptions& options,
                                       MergeSummary* summary) {
  const sphere::LatLongGrid grid = sphere::check_sphere_map(sky, sky_name);
  const sphere::LatLongGrid grid_g = sphere::check_sphere_map(ground, ground_name);
  if (grid.width() != grid_g.width())
    throw Error({.file = ground_name,
                 .field = "size",
                 .expected = std::to_string(grid.width()) + " x " + std::to_string(grid.height()) +
                             " as " + sky_name,
                 .got = std::to_string(grid_g.width()) + " x " + std::to_string(grid_g.height())},
                "hemispheres on different grids");
  if (sky.band_names() != ground.band_names())
    throw Error({.file = ground_name, .field = "bands", .expected = "the bands of " + sky_name},
                "hemispheres with different bands");
  if (!(options.seam_half_width_deg > 0.0 && options.seam_half_width_deg <= 15.0))
    throw Error({.field = "seam_half_width_deg",
                 .expected = "0 < seam half-width <= 15 degrees",
                 .got = std::to_string(options.seam_half_width_deg)},
                "invalid merge option");
  if (!(options.overlap_report_deg >= 0.0))
    throw Error({.field = "overlap_report_deg",
                 .expected = ">= 0",
                 .got = std::to_string(options.overlap_report_deg)},
                "invalid merge option");
  std::vector<image::BandInfo> bands = sky.bands();
  image::RadianceImage out = sphere::make_sphere_map(grid, bands);
  const std::size_t nb = bands.size(), cols = grid.width();
  std::vector<float> category(grid.pixel_count(), static_cast<float>(MapCategory::beyond_rim));
  const bool sky_has_cat = sky.has_extra_plane(kCategoryPlane),
             ground_has_cat = ground.has_extra_plane(kCategoryPlane);
  MergeSummary s;
  // Planes looked up once (by name they are map lookups).
  std::vector<const float*> sky_l(nb), ground_l(nb), sky_u(nb), ground_u(nb);
  std::vector<float*> out_l(nb), out_u(nb);
  for (std::size_t k = 0; k < nb; ++k) {
    const std::string u = std::string(sphere::kUncertaintyPrefix) + bands[k].name;
    sky_l[k] = sky.plane(k).data();
    ground_l[k] = ground.plane(bands[k].name).data();
    sky_u[k] = sky.extra_plane(u).data();
    ground_u[k] = ground.extra_plane(u).data();
    out_l[k] = out.plane(k).data();
    out_u[k] = out.extra_plane(u).data();
  }
  const float* sky_cat = sky_has_cat ? sky.extra_plane(kCategoryPlane).data() : nullptr;
  const float* ground_cat = ground_has_cat ? ground.extra_plane(kCategoryPlane).data() : nullptr;
  std::vector<double> diff_sum(nb, 0.0), diff_sum2(nb, 0.0);
  std::vector<std::size_t> diff_n(nb, 0);
  const double delta = options.seam_half_width_deg;
  for (std::size_t y = 0; y < grid.height(); ++y) {
    const double e_deg = grid.elevation_rad(y) / kRadiansPerDegree;
    const double w_sky_nominal = std::clamp((e_deg + delta) / (2.0 * delta), 0.0, 1.0);
    for (std::size_t x = 0; x < cols; ++x) {
      const std::size_t p = y * cols + x;
      const bool a = measured(sky, p), b = measured(ground, p);
      const bool sat_a = sky.is_saturated(p), sat_b = ground.is_saturated(p);
      double w = w_sky_nominal;
      if (a && !b && !sat_b)
        w = 1.0;
      else if (b && !a && !sat_a)
        w = 0.0;
      const bool need_a = w > 0.0, need_b = w < 1.0;
      // The governing map's category for what is not measured.
      const float* gov_cat = e_deg >= 0.0 ? sky_cat : ground_cat;
      category[p] = gov_cat ? gov_cat[p] : static_cast<float>(MapCategory::beyond_rim);
      if ((need_a && sat_a) || (need_b && sat_b)) {
        out.saturated_mask()[p] = 1;
        ++s.saturated;
        continue;
      }
      if ((need_a && !a) || (need_b && !b)) {
        ++s.unseen;
        continue;
      }
      category[p] = static_cast<float>(MapCategory::measured);
      for (std::size_t k = 0; k < nb; ++k) {
        const double la = need_a ? static_cast<double>(sky_l[k][p]) : 0.0;
        const double lb = need_b ? static_cast<double>(ground_l[k][p]) : 0.0;
        const double ua = need_a ? static_cast<double>(sky_u[k][p]) : 0.0;
        const double ub = need_b ? static_cast<double>(ground_u[k][p]) : 0.0;
        out_l[k][p] = static_cast<float>(w * la + (1.0 - w) * lb);
        out_u[k][p] = static_cast<float>(w * ua + (1.0 - w) * ub);
      }
      sphere::set_pixel(out, p, sphere::Provenance::measured);
      if (w == 1.0)
        ++s.from_sky;
      else if (w == 0.0)
        ++s.from_ground;
      else
        ++s.blended;
      if (a && b && e_deg >= 0.0 && e_deg <= options.overlap_report_deg)
        for (std::size_t k = 0; k < nb; ++k) {
          const double la = static_cast<double>(sky_l[k][p]),
                       lb = static_cast<double>(ground_l[k][p]);
          const double mean = 0.5 * (la + lb);
          if (mean > 0.0) {
            const double d = (la - lb) / mean;
            diff_sum[k] += d;
            diff_sum2[k] += d * d;
            ++diff_n[k];
          }
        }
    }
  }
  out.set_extra_plane(kCategoryPlane, std::move(category));
  for (std::size_t k = 0; k < nb; ++k) {
    SeamAgreement a{.band = bands[k].name, .pixels = diff_n[k]};
    if (diff_n[k] > 0) {
      a.mean_relative_difference = diff_sum[k] / static_cast<double>(diff_n[k]);
      a.rms_relative_difference = std::sqrt(diff_sum2[k] / static_cast<double>(diff_n[k]));
    }
    s.agreement.push_back(a);
  }
  out.metadata()["merge"] = {
      {"sky", sky_name},
      {"ground", ground_name},
      {"seam_half_width_deg", delta},
      {"seam", "linear cross-fade in elevation between +/- seam_half_width_deg"}};
  if (summary)
    *summary = s;
  return out;
}

}  // namespace rv::unwarp

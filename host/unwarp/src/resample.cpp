#include "rv/unwarp/resample.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "rv/core/error.hpp"
#include "rv/core/parallel_for.hpp"
#include "rv/sphere/sphere_map.hpp"

namespace rv::unwarp {
namespace {

constexpr std::uint8_t kSaturated = 1, kInvalid = 2;

struct Channel {
  const float* value = nullptr;
  const float* sigma = nullptr;
  std::vector<std::uint8_t> flags;  // kSaturated | kInvalid per input pixel
  ChannelSampling sampling;
  std::size_t output = 0;  // index of the output band
};

// Bilinear taps of channel position (X, Y); false when a tap would leave the plane.
struct Taps {
  std::size_t index[4];
  float weight[4];
};
inline bool taps_at(double u, double v, const ChannelSampling& s, std::size_t w, std::size_t h,
                    Taps& t) {
  const double x = (u - s.offset_u_px) / s.scale, y = (v - s.offset_v_px) / s.scale;
  const double fx0 = std::floor(x), fy0 = std::floor(y);
  if (!(fx0 >= 0.0 && fy0 >= 0.0 && fx0 + 1.0 < static_cast<double>(w) &&
        fy0 + 1.0 < static_cast<double>(h)))
    return false;
  const auto x0 = static_cast<std::size_t>(fx0), y0 = static_cast<std::size_t>(fy0);
  const auto ax = static_cast<float>(x - fx0), ay = static_cast<float>(y - fy0);
  const std::size_t i = y0 * w + x0;
  t.index[0] = i;
  t.index[1] = i + 1;
  t.index[2] = i + w;
  t.index[3] = i + w + 1;
  t.weight[0] = (1.0F - ax) * (1.0F - ay);
  t.weight[1] = ax * (1.0F - ay);
  t.weight[2] = (1.0F - ax) * ay;
  t.weight[3] = ax * ay;
  return true;
}

// The core's parallel-for over rows; `threads` 0 means one, as the callers have always had it.
template <class F>
void parallel_rows(std::size_t rows, unsigned threads, F&& body) {
  parallel_for(rows, std::max(1U, threads), std::forward<F>(body));
}

std::array<std::size_t, 2> cfa_position(const std::string& pattern, char colour, int which) {
  // pattern: 4 letters row by row (e.g. "GBRG": row 0 = G B, row 1 = R G).
  int seen = 0;
  for (std::size_t i = 0; i < 4; ++i)
    if (pattern[i] == colour && seen++ == which)
      return {i % 2, i / 2};
  return {0, 0};
}

}  // namespace

std::vector<ChannelSampling> channel_sampling_of(const image::RadianceImage& img,
                                                 const std::string& name) {
  std::vector<ChannelSampling> out;
  const bool cfa =
      img.has_band("R") && img.has_band("G1") && img.has_band("G2") && img.has_band("B");
  if (!cfa) {
    for (const auto& b : img.bands())
      out.push_back({.channel = b.name, .output_band = b.name, .scale = 1.0});
    return out;
  }
  const auto& meta = img.metadata();
  const std::string pattern = meta.contains("raw") && meta["raw"].is_object() &&
                                      meta["raw"].contains("cfa") && meta["raw"]["cfa"].is_string()
                                  ? meta["raw"]["cfa"].get<std::string>()
                                  : std::string();
  if (!(pattern == "RGGB" || pattern == "BGGR" || pattern == "GRBG" || pattern == "GBRG"))
    throw Error({.file = name,
                 .field = "renderview.metadata.raw.cfa",
                 .expected = "RGGB, BGGR, GRBG or GBRG (the radiance EXR of apply-calib)",
                 .got = pattern.empty() ? "missing" : pattern},
                "cannot place the CFA channels on the frame");
  const auto r = cfa_position(pattern, 'R', 0), b = cfa_position(pattern, 'B', 0);
  // G1 is the green on the red rows, G2 the green on the blue rows.
  const auto g_a = cfa_position(pattern, 'G', 0), g_b = cfa_position(pattern, 'G', 1);
  const auto g1 = g_a[1] == r[1] ? g_a : g_b, g2 = g_a[1] == r[1] ? g_b : g_a;
  const auto add = [&](const char* ch, const char* band, std::array<std::size_t, 2> p) {
    out.push_back({.channel = ch,
                   .output_band = band,
                   .scale = 2.0,
                   .offset_u_px = static_cast<double>(p[0]),
                   .offset_v_px = static_cast<double>(p[1])});
  };
  add("R", "R", r);
  add("G1", "G", g1);
  add("G2", "G", g2);
  add("B", "B", b);
  return out;
}

image::RadianceImage resample_hemisphere(const UnwarpMap& map, const image::RadianceImage& img,
                                         const std::vector<ChannelSampling>& sampling,
                                         const std::vector<MirrorReflectance>& reflectance,
                                         const std::string& name, unsigned threads,
                                         ResampleSummary* summary) {
  const auto start = std::chrono::steady_clock::now();
  img.check_layout();
  if (sampling.empty())
    throw Error({.file = name, .field = "bands", .expected = "at least one band"},
                "nothing to unwarp");
  const std::size_t w = img.width(), h = img.height();
  // The image must cover the map's frame.
  const double scale = sampling.front().scale;
  if (std::lround(scale * static_cast<double>(w)) != map.frame_width_px ||
      std::lround(scale * static_cast<double>(h)) != map.frame_height_px)
    throw Error(
        {.file = name,
         .field = "size",
         .expected = "the mirror calibration's frame " + std::to_string(map.frame_width_px) +
                     " x " + std::to_string(map.frame_height_px) + " (at " + std::to_string(scale) +
                     " px per pixel)",
         .got = std::to_string(w) + " x " + std::to_string(h)},
        "image does not match the mirror calibration");

  // Output bands in the order they first appear, with the first channel's band information.
  std::vector<image::BandInfo> bands;
  std::vector<Channel> channels;
  for (const ChannelSampling& s : sampling) {
    Channel c;
    c.sampling = s;
    c.value = img.plane(s.channel).data();
    const std::string u = std::string(sphere::kUncertaintyPrefix) + s.channel;
    if (!img.has_extra_plane(u))
      throw Error({.file = name, .field = u, .expected = "an uncertainty plane per band"},
                  "radiance image without uncertainties");
    c.sigma = img.extra_plane(u).data();
    c.flags.assign(w * h, 0);
    const auto flag_plane = [&](const std::string& plane, std::uint8_t bit) {
      if (img.has_extra_plane(plane)) {
        const auto& p = img.extra_plane(plane);
        for (std::size_t i = 0; i < p.size(); ++i)
          if (p[i] != 0.0F)
            c.flags[i] |= bit;
      }
    };
    flag_plane("saturated." + s.channel, kSaturated);
    flag_plane("invalid." + s.channel, kInvalid);
    if (!img.has_extra_plane("saturated." + s.channel))  // a 1:1 image: the image's masks
      for (std::size_t i = 0; i < w * h; ++i)
        c.flags[i] |= static_cast<std::uint8_t>((img.saturated_mask()[i] ? kSaturated : 0) |
                                                (img.invalid_mask()[i] ? kInvalid : 0));
    auto it = std::find_if(bands.begin(), bands.end(),
                           [&](const auto& b) { return b.name == s.output_band; });
    if (it == bands.end()) {
      image::BandInfo info = img.band(s.channel);
      info.name = s.output_band;
      bands.push_back(info);
      c.output = bands.size() - 1;
    } else {
      c.output = static_cast<std::size_t>(it - bands.begin());
    }
    channels.push_back(std::move(c));
  }
  std::vector<double> channel_share(bands.size(), 0.0);
  for (const Channel& c : channels)
    channel_share[c.output] += 1.0;

  image::RadianceImage out = sphere::make_sphere_map(map.grid, bands);
  std::vector<float*> value(bands.size()), sigma(bands.size());
  for (std::size_t k = 0; k < bands.size(); ++k) {
    value[k] = out.plane(k).data();
    sigma[k] = out.extra_plane(std::string(sphere::kUncertaintyPrefix) + bands[k].name).data();
  }
  std::vector<float> category(map.category.begin(), map.category.end());
  auto& provenance = out.extra_plane(sphere::kProvenancePlane);
  auto& saturated = out.saturated_mask();
  auto& invalid = out.invalid_mask();
  const std::size_t cols = map.grid.width(), ns = map.samples_per_pixel();
  if (!(reflectance.size() == 1 || reflectance.size() == bands.size()))
    throw Error({.field = "mirror_reflectance",
                 .expected = "one value or one per band (" + std::to_string(bands.size()) + ")",
                 .got = std::to_string(reflectance.size()) + " values"},
                "mirror reflectances do not match the bands");
  const auto reflectance_of = [&](std::size_t k) -> const MirrorReflectance& {
    return reflectance.size() == 1 ? reflectance.front() : reflectance[k];
  };
  std::vector<std::size_t> measured_rows(map.grid.height(), 0),
      saturated_rows(map.grid.height(), 0), invalid_rows(map.grid.height(), 0);

  parallel_rows(map.grid.height(), threads, [&](std::size_t y) {
    std::vector<double> sum(bands.size()), sum_sigma(bands.size());
    for (std::size_t x = 0; x < cols; ++x) {
      const std::size_t p = y * cols + x;
      if (map.category[p] != static_cast<std::uint8_t>(MapCategory::measured))
        continue;
      std::fill(sum.begin(), sum.end(), 0.0);
      std::fill(sum_sigma.begin(), sum_sigma.end(), 0.0);
      std::uint8_t flags = 0;
      for (const Channel& c : channels) {
        double s = 0, ss = 0;
        for (std::size_t k = 0; k < ns; ++k) {
          Taps t;
          if (!taps_at(map.sample_u_px[p * ns + k], map.sample_v_px[p * ns + k], c.sampling, w, h,
                       t)) {
            flags |= kInvalid;
            continue;
          }
          for (int q = 0; q < 4; ++q) {
            if (t.weight[q] <= 0.0F)
              continue;
            flags |= c.flags[t.index[q]];
            s += static_cast<double>(t.weight[q]) * static_cast<double>(c.value[t.index[q]]);
            ss += static_cast<double>(t.weight[q]) * static_cast<double>(c.sigma[t.index[q]]);
          }
        }
        sum[c.output] += s;
        sum_sigma[c.output] += ss;
      }
      if (flags & kInvalid) {
        ++invalid_rows[y];
        continue;  // provenance stays invalid
      }
      if (flags & kSaturated) {
        saturated[p] = 1;
        ++saturated_rows[y];
        continue;
      }
      const double factor = fresnel_angle_factor(static_cast<double>(map.incidence_rad[p]));
      for (std::size_t k = 0; k < bands.size(); ++k) {
        const MirrorReflectance& mr = reflectance_of(k);
        const double r = mr.r0 * factor, rel2 = mr.r0_rel_sigma * mr.r0_rel_sigma;
        const double n = channel_share[k] * static_cast<double>(ns);
        const double l = sum[k] / n / r, u = sum_sigma[k] / n / r;
        value[k][p] = static_cast<float>(l);
        sigma[k][p] = static_cast<float>(std::sqrt(u * u + l * l * rel2));
      }
      provenance[p] = static_cast<float>(sphere::Provenance::measured);
      invalid[p] = 0;
      ++measured_rows[y];
    }
  });
  out.set_extra_plane(kCategoryPlane, std::move(category));
  ResampleSummary s;
  for (std::size_t y = 0; y < map.grid.height(); ++y) {
    s.measured += measured_rows[y];
    s.saturated += saturated_rows[y];
    s.invalid_input += invalid_rows[y];
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (summary)
    *summary = s;
  return out;
}

void remap_plane(const UnwarpMap& map, const float* plane, std::size_t w, std::size_t h,
                 const ChannelSampling& sampling, float* out, unsigned threads) {
  const std::size_t cols = map.grid.width(), ns = map.samples_per_pixel();
  parallel_rows(map.grid.height(), threads, [&](std::size_t y) {
    for (std::size_t x = 0; x < cols; ++x) {
      const std::size_t p = y * cols + x;
      float v = 0.0F;
      Taps t;
      if (map.category[p] == static_cast<std::uint8_t>(MapCategory::measured) &&
          taps_at(map.sample_u_px[p * ns], map.sample_v_px[p * ns], sampling, w, h, t))
        v = t.weight[0] * plane[t.index[0]] + t.weight[1] * plane[t.index[1]] +
            t.weight[2] * plane[t.index[2]] + t.weight[3] * plane[t.index[3]];
      out[p] = v;
    }
  });
}

}  // namespace rv::unwarp

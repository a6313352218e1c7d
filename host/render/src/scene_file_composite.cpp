#include "scene_file_composite.hpp"

#include <string>
#include <vector>

namespace rv::render {
namespace {
namespace fs = std::filesystem;

PixelRect read_rect(const TomlTable& t, std::string_view key) {
  const auto v = t.required<std::vector<double>>(key);
  if (v.size() != 4)
    t.fail(key, "bad rectangle", "[x0, y0, x1, y1] in at-range.exr pixels",
           std::to_string(v.size()) + " numbers");
  if (!(v[2] > v[0] && v[3] > v[1]) || v[0] < 0 || v[1] < 0)
    t.fail(key, "empty or negative rectangle", "0 ≤ x0 < x1 and 0 ≤ y0 < y1");
  return {v[0], v[1], v[2], v[3]};
}

std::vector<FeaturePairSpec> read_pairs(const TomlTable& atmosphere) {
  std::vector<FeaturePairSpec> pairs;
  for (const TomlTable& p : atmosphere.array_of_tables("pairs")) {
    FeaturePairSpec f;
    f.name = p.optional<std::string>("name", "pair " + std::to_string(pairs.size() + 1));
    f.near = read_rect(p, "near");
    f.far = read_rect(p, "far");
    f.near_range_m = p.required_double("near_range_m", NumberRange::positive(1e6, "m"));
    f.far_range_m = p.required_double("far_range_m", NumberRange::positive(1e6, "m"));
    if (!(f.far_range_m > f.near_range_m))
      p.fail("far_range_m", "the far feature is not farther", "far_range_m > near_range_m");
    pairs.push_back(std::move(f));
  }
  return pairs;
}

}  // namespace

CompositeSpec read_composite(const TomlTable& t, const fs::path& base) {
  CompositeSpec c;
  c.camera_azimuth_deg =
      t.required_double("camera_azimuth_deg", NumberRange::closed(-360, 360, "deg"));
  c.camera_depression_deg =
      t.required_double("camera_depression_deg", NumberRange::closed(-45, 45, "deg"));
  c.camera_height_m = t.required_double("camera_height_m", NumberRange::positive(1000, "m"));
  const auto pixel = t.optional<std::vector<double>>("pixel");
  c.latitude_deg = t.optional_double("latitude_deg", NumberRange::closed(-90, 90, "deg"));
  c.longitude_deg = t.optional_double("longitude_deg", NumberRange::closed(-180, 180, "deg"));
  if (pixel && (c.latitude_deg || c.longitude_deg))
    t.fail("latitude_deg", "the vehicle placed twice",
           "either pixel + range_m or latitude_deg + longitude_deg");
  if (pixel) {
    if (pixel->size() != 2)
      t.fail("pixel", "bad pixel", "[x, y] in at-range.exr pixels");
    c.pixel_x = (*pixel)[0];
    c.pixel_y = (*pixel)[1];
    c.range_m = t.required_double("range_m", NumberRange::positive(1e5, "m"));
  } else if (c.latitude_deg || c.longitude_deg) {
    if (!c.latitude_deg)
      t.fail("latitude_deg", "half a position", "latitude_deg with longitude_deg");
    if (!c.longitude_deg)
      t.fail("longitude_deg", "half a position", "longitude_deg with latitude_deg");
    t.forbid("range_m", "the geodesic from the rig gives the range");
  } else {
    t.fail("pixel", "the vehicle has no place",
           "pixel = [x, y] with range_m, or latitude_deg and longitude_deg");
  }
  c.depression_m = t.optional_double("depression_m", 0.0, NumberRange::closed(0, 100, "m"));
  c.eye_px_per_deg =
      t.optional_double("eye_px_per_deg", 240.0, NumberRange::closed(10, 10000, "px/deg"));
  c.blur_sigma_px = t.optional_double("blur_sigma_px", 0.6, NumberRange::closed(0, 10, "px"));
  c.noise = t.optional<bool>("noise", true);
  c.noise_seed = static_cast<std::uint64_t>(t.optional_int("noise_seed", 1, 0, 1'000'000'000));
  if (const auto mask = t.optional<std::string>("vegetation_mask")) {
    const fs::path p(*mask);
    c.vegetation_mask = p.is_absolute() ? p : base / p;
  }
  if (const auto shadow = t.optional_table("shadow")) {
    c.shadow =
        shadow->optional_choice("method", "physical", {"physical", "empirical"}) == "empirical"
            ? ShadowMethod::empirical
            : ShadowMethod::physical;
    if (shadow->contains("shadowed_patch"))
      c.shadowed_patch = read_rect(*shadow, "shadowed_patch");
    if (shadow->contains("lit_patch"))
      c.lit_patch = read_rect(*shadow, "lit_patch");
    if (c.shadowed_patch.has_value() != c.lit_patch.has_value())
      shadow->fail(c.shadowed_patch ? "lit_patch" : "shadowed_patch", "half an empirical shadow",
                   "both shadowed_patch and lit_patch (the same terrain in and out of shadow)");
    if (c.shadow == ShadowMethod::empirical && !c.shadowed_patch)
      shadow->fail("method", "the empirical shadow needs its patches",
                   "shadowed_patch and lit_patch");
    c.shadow_sky_samples =
        static_cast<std::size_t>(shadow->optional_int("sky_samples", 256, 16, 65536));
    c.shadow_sun_samples =
        static_cast<std::size_t>(shadow->optional_int("sun_samples", 16, 1, 4096));
  }
  if (const auto atmosphere = t.optional_table("atmosphere")) {
    c.pairs = read_pairs(*atmosphere);
    c.visibility_m = atmosphere->optional_double("visibility_m", NumberRange::positive(1e7, "m"));
    if (c.pairs.size() == 1)
      atmosphere->fail("pairs", "one pair cannot fit τ and the path radiance",
                       "at least two [[composite.atmosphere.pairs]]");
  }
  return c;
}

}  // namespace rv::render

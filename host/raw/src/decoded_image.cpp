#include "rv/raw/decoded_image.hpp"

#include <array>
#include <string>

#include "rv/core/error.hpp"

namespace rv::raw {
namespace {

// One CFA position of the 2x2 block: its place, its channel name and its black level.
struct Position {
  std::size_t x = 0;
  std::size_t y = 0;
  std::string name{};
  float black = 0;
};

// R, G1 (green on the red rows), G2 (green on the blue rows), B.
std::array<Position, 4> positions(const DecodedRaw& raw) {
  const auto colors = cfa_block_colors(raw.mosaic.cfa);
  std::size_t red = 0;
  std::size_t blue = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    if (colors[i] == kCfaRed)
      red = i;
    if (colors[i] == kCfaBlue)
      blue = i;
  }
  // The green on the red row is the other photosite of that row: index red ^ 1.
  const std::array<std::size_t, 4> order = {red, red ^ 1U, blue ^ 1U, blue};
  const std::array<const char*, 4> names = {"R", "G1", "G2", "B"};
  std::array<Position, 4> out;
  for (std::size_t k = 0; k < 4; ++k) {
    const std::size_t i = order[k];
    out[k] = {i % 2, i / 2, names[k], static_cast<float>(raw.metadata.black_level_dn[i])};
  }
  return out;
}

image::BandInfo dn_band(std::string name) {
  return {.name = std::move(name), .unit = std::string(kDnUnit), .centre_nm = std::nullopt};
}

nlohmann::json base_metadata(const DecodedRaw& raw, DecodeLayout layout,
                             const std::string& source_file, const std::array<Position, 4>& pos) {
  nlohmann::json channels = nlohmann::json::array();
  for (const auto& p : pos) {
    channels.push_back({{"name", p.name},
                        {"cfa_x", p.x},
                        {"cfa_y", p.y},
                        {"black_level_dn", static_cast<double>(p.black)}});
  }
  return {{"source_file", source_file},
          {"layout", std::string(decode_layout_name(layout))},
          {"unit", "DN, black-subtracted"},
          {"raw", raw_metadata_to_json(raw.metadata)},
          {"channels", channels}};
}

// Half-resolution image: band k from the positions `sources[k]` (averaged).
image::RadianceImage binned(const DecodedRaw& raw, const std::array<Position, 4>& pos,
                            const std::vector<std::vector<std::size_t>>& sources,
                            const std::vector<std::string>& names, bool per_channel_masks) {
  const RawMosaic& m = raw.mosaic;
  const std::size_t w = m.width / 2;
  const std::size_t h = m.height / 2;
  std::vector<image::BandInfo> bands;
  for (const auto& name : names)
    bands.push_back(dn_band(name));
  image::RadianceImage img(w, h, bands);
  img.saturated_mask().assign(w * h, 0);
  img.invalid_mask().assign(w * h, 0);
  std::array<std::vector<float>*, 4> masks{};
  if (per_channel_masks) {
    for (std::size_t k = 0; k < 4; ++k) {
      img.set_extra_plane("saturated." + pos[k].name);
      masks[k] = &img.extra_plane("saturated." + pos[k].name);
    }
  }
  for (std::size_t b = 0; b < sources.size(); ++b) {
    std::vector<float>& plane = img.plane(b);
    const float scale = 1.0F / static_cast<float>(sources[b].size());
    for (std::size_t y = 0; y < h; ++y) {
      for (std::size_t x = 0; x < w; ++x) {
        float sum = 0;
        for (const std::size_t k : sources[b]) {
          const std::size_t i = m.index(2 * x + pos[k].x, 2 * y + pos[k].y);
          sum += static_cast<float>(m.dn[i]) - pos[k].black;
        }
        plane[y * w + x] = sum * scale;
      }
    }
  }
  for (std::size_t y = 0; y < h; ++y) {
    for (std::size_t x = 0; x < w; ++x) {
      std::uint8_t any = 0;
      for (std::size_t k = 0; k < 4; ++k) {
        const auto s =
            static_cast<std::uint8_t>(raw.saturated(m.index(2 * x + pos[k].x, 2 * y + pos[k].y)));
        any = static_cast<std::uint8_t>(any | s);
        if (masks[k] != nullptr)
          (*masks[k])[y * w + x] = static_cast<float>(s);
      }
      img.saturated_mask()[y * w + x] = any;
    }
  }
  return img;
}

// Bilinear CFA interpolation (Ramanath, Snyder, Bilbro & Sander 2002, "Demosaicking methods
// for Bayer color arrays", J. Electronic Imaging 11(3), section 2.2): each missing colour is
// the mean of the photosites of that colour in the 3x3 neighbourhood (2 or 4 of them in a
// Bayer mosaic; fewer at the border). A pixel is saturated when any photosite used is.
image::RadianceImage demosaiced(const DecodedRaw& raw) {
  const RawMosaic& m = raw.mosaic;
  const std::size_t w = m.width;
  const std::size_t h = m.height;
  image::RadianceImage img(w, h, {dn_band("R"), dn_band("G"), dn_band("B")});
  img.saturated_mask().assign(w * h, 0);
  img.invalid_mask().assign(w * h, 0);
  std::array<float, 4> black{};
  for (std::size_t i = 0; i < 4; ++i)
    black[i] = static_cast<float>(raw.metadata.black_level_dn[i]);
  std::array<std::vector<float>*, 3> planes = {&img.plane(0), &img.plane(1), &img.plane(2)};
  for (std::size_t y = 0; y < h; ++y) {
    for (std::size_t x = 0; x < w; ++x) {
      std::array<float, 3> sum{};
      std::array<int, 3> count{};
      std::uint8_t saturated = 0;
      const int colour_here = cfa_color_at(m.cfa, x, y);
      for (std::size_t yy = (y == 0 ? 0 : y - 1); yy <= std::min(h - 1, y + 1); ++yy) {
        for (std::size_t xx = (x == 0 ? 0 : x - 1); xx <= std::min(w - 1, x + 1); ++xx) {
          const int colour = cfa_color_at(m.cfa, xx, yy);
          // The photosite's own colour comes from the photosite alone.
          if (colour == colour_here && (xx != x || yy != y))
            continue;
          const std::size_t i = m.index(xx, yy);
          const auto c = static_cast<std::size_t>(colour);
          sum[c] += static_cast<float>(m.dn[i]) - black[(yy % 2) * 2 + xx % 2];
          ++count[c];
          saturated =
              static_cast<std::uint8_t>(saturated | static_cast<std::uint8_t>(raw.saturated(i)));
        }
      }
      const std::size_t out = y * w + x;
      for (std::size_t c = 0; c < 3; ++c) {
        (*planes[c])[out] = count[c] > 0 ? sum[c] / static_cast<float>(count[c]) : 0.0F;
      }
      img.saturated_mask()[out] = saturated;
    }
  }
  return img;
}

}  // namespace

DecodeLayout parse_decode_layout(std::string_view name) {
  if (name == "planes")
    return DecodeLayout::planes;
  if (name == "superpixel")
    return DecodeLayout::superpixel;
  if (name == "demosaic")
    return DecodeLayout::demosaic;
  throw Error({.field = "layout",
               .expected = "one of planes, superpixel, demosaic",
               .got = "'" + std::string(name) + "'"},
              "unknown layout");
}

std::string_view decode_layout_name(DecodeLayout layout) noexcept {
  switch (layout) {
    case DecodeLayout::planes:
      return "planes";
    case DecodeLayout::superpixel:
      return "superpixel";
    case DecodeLayout::demosaic:
      return "demosaic";
  }
  return "planes";  // unreachable
}

image::RadianceImage decoded_raw_to_image(const DecodedRaw& raw, DecodeLayout layout,
                                          const std::string& source_file) {
  const auto pos = positions(raw);
  image::RadianceImage img;
  switch (layout) {
    case DecodeLayout::planes:
      img = binned(raw, pos, {{0}, {1}, {2}, {3}}, {"R", "G1", "G2", "B"}, true);
      break;
    case DecodeLayout::superpixel:
      img = binned(raw, pos, {{0}, {1, 2}, {3}}, {"R", "G", "B"}, false);
      break;
    case DecodeLayout::demosaic:
      img = demosaiced(raw);
      break;
  }
  img.metadata() = base_metadata(raw, layout, source_file, pos);
  return img;
}

std::vector<CfaChannelStatistics> cfa_channel_statistics(const DecodedRaw& raw) {
  const RawMosaic& m = raw.mosaic;
  std::vector<CfaChannelStatistics> out;
  for (const auto& p : positions(raw)) {
    CfaChannelStatistics s{.name = p.name, .cfa_x = p.x, .cfa_y = p.y};
    double sum = 0;
    for (std::size_t y = p.y; y < m.height; y += 2) {
      for (std::size_t x = p.x; x < m.width; x += 2) {
        const std::size_t i = m.index(x, y);
        ++s.photosites;
        if (raw.saturated(i)) {
          ++s.saturated;
        } else {
          sum += static_cast<double>(m.dn[i]) - static_cast<double>(p.black);
        }
      }
    }
    const std::size_t unsaturated = s.photosites - s.saturated;
    s.mean_black_subtracted_dn = unsaturated > 0 ? sum / static_cast<double>(unsaturated) : 0.0;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace rv::raw

#include "rv/image/radiance_image.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace rv::image {
namespace {

std::string join_names(const std::vector<std::string>& names) {
  if (names.empty())
    return "none";
  std::string out;
  for (const auto& name : names) {
    if (!out.empty())
      out += ", ";
    out += name;
  }
  return out;
}

bool starts_with_mask_prefix(std::string_view name) {
  return name.starts_with("mask.");
}

std::vector<float> sized_plane(std::vector<float> plane, std::size_t pixels) {
  if (plane.empty())
    plane.assign(pixels, 0.0F);
  return plane;
}

[[noreturn]] void throw_no_such_plane(
    std::string_view name, const std::map<std::string, std::vector<float>, std::less<>>& planes) {
  std::vector<std::string> names;
  for (const auto& entry : planes)
    names.push_back(entry.first);
  throw Error({.field = std::string(name),
               .expected = "one of the image's extra planes: " + join_names(names)},
              "no such plane");
}

ErrorContext with_field(ErrorContext context, std::string field) {
  context.field = context.field.empty() ? std::move(field) : context.field + "." + field;
  return context;
}

}  // namespace

nlohmann::json band_to_json(const BandInfo& band) {
  nlohmann::json out = {{"name", band.name}, {"unit", band.unit}};
  if (band.centre_nm)
    out["centre_nm"] = *band.centre_nm;
  return out;
}

BandInfo band_from_json(const nlohmann::json& value, const ErrorContext& context) {
  if (!value.is_object()) {
    throw Error({.file = context.file,
                 .field = context.field,
                 .expected = "an object {name, unit, centre_nm}",
                 .got = value.dump()},
                "bad band description");
  }
  BandInfo band;
  for (const auto& [key, item] : value.items()) {
    if (key == "name" && item.is_string()) {
      band.name = item.get<std::string>();
    } else if (key == "unit" && item.is_string()) {
      band.unit = item.get<std::string>();
    } else if (key == "centre_nm" && (item.is_number() || item.is_null())) {
      if (item.is_number())
        band.centre_nm = item.get<double>();
    } else if (key == "name" || key == "unit" || key == "centre_nm") {
      throw Error({.file = context.file,
                   .field = with_field(context, key).field,
                   .expected = key == "centre_nm" ? "a number" : "a string",
                   .got = item.dump()},
                  "bad band description");
    } else {
      throw Error({.file = context.file,
                   .field = with_field(context, key).field,
                   .expected = "one of name, unit, centre_nm"},
                  "unknown key in band description");
    }
  }
  if (band.name.empty()) {
    throw Error({.file = context.file,
                 .field = with_field(context, "name").field,
                 .expected = "a non-empty band name"},
                "band without a name");
  }
  if (!value.contains("unit")) {
    throw Error({.file = context.file,
                 .field = with_field(context, "unit").field,
                 .expected = "a unit such as \"" + std::string(kSpectralRadianceUnit) + "\""},
                "band '" + band.name + "' has no unit");
  }
  return band;
}

RadianceImage::RadianceImage(std::size_t width, std::size_t height, std::vector<BandInfo> bands)
    : width_(width), height_(height), saturated_(width * height, 0), invalid_(width * height, 0) {
  for (auto& band : bands)
    add_band(std::move(band));
}

std::vector<std::string> RadianceImage::band_names() const {
  std::vector<std::string> names;
  names.reserve(bands_.size());
  for (const auto& band : bands_)
    names.push_back(band.name);
  return names;
}

bool RadianceImage::has_band(std::string_view name) const noexcept {
  for (const auto& band : bands_) {
    if (band.name == name)
      return true;
  }
  return false;
}

std::size_t RadianceImage::band_index(std::string_view name) const {
  for (std::size_t i = 0; i < bands_.size(); ++i) {
    if (bands_[i].name == name)
      return i;
  }
  throw Error({.field = std::string(name),
               .expected = "one of the image's bands: " + join_names(band_names())},
              "no such band");
}

void RadianceImage::add_band(BandInfo band, std::vector<float> plane) {
  bands_.push_back(std::move(band));
  planes_.push_back(sized_plane(std::move(plane), pixel_count()));
}

float RadianceImage::at(std::size_t x, std::size_t y, std::string_view band) const {
  const auto& data = plane(band);
  if (x >= width_ || y >= height_ || index(x, y) >= data.size()) {
    throw Error(
        {.field = std::string(band),
         .expected = "x < " + std::to_string(width_) + " and y < " + std::to_string(height_),
         .got = "(" + std::to_string(x) + ", " + std::to_string(y) + ")"},
        "pixel out of range");
  }
  return data[index(x, y)];
}

float& RadianceImage::at(std::size_t x, std::size_t y, std::string_view band) {
  const auto& self = *this;
  (void)self.at(x, y, band);  // the same checks as the const overload
  return plane(band)[index(x, y)];
}

bool RadianceImage::has_extra_plane(std::string_view name) const noexcept {
  return extra_planes_.find(name) != extra_planes_.end();
}

void RadianceImage::set_extra_plane(std::string name, std::vector<float> plane) {
  extra_planes_[std::move(name)] = sized_plane(std::move(plane), pixel_count());
}

std::vector<float>& RadianceImage::extra_plane(std::string_view name) {
  const auto it = extra_planes_.find(name);
  if (it == extra_planes_.end())
    throw_no_such_plane(name, extra_planes_);
  return it->second;
}

const std::vector<float>& RadianceImage::extra_plane(std::string_view name) const {
  const auto it = extra_planes_.find(name);
  if (it == extra_planes_.end())
    throw_no_such_plane(name, extra_planes_);
  return it->second;
}

std::size_t RadianceImage::saturated_count() const noexcept {
  std::size_t count = 0;
  for (const auto value : saturated_)
    count += value != 0 ? 1U : 0U;
  return count;
}

std::size_t RadianceImage::invalid_count() const noexcept {
  std::size_t count = 0;
  for (const auto value : invalid_)
    count += value != 0 ? 1U : 0U;
  return count;
}

void RadianceImage::check_layout() const {
  const std::string size = std::to_string(pixel_count()) + " values (" + std::to_string(width_) +
                           " x " + std::to_string(height_) + ")";
  if (width_ == 0 || height_ == 0) {
    throw Error({.expected = "a non-empty image",
                 .got = std::to_string(width_) + " x " + std::to_string(height_)},
                "image has no pixels");
  }
  if (bands_.empty())
    throw Error({.expected = "at least one band"}, "image has no bands");
  if (planes_.size() != bands_.size()) {
    throw Error("image holds " + std::to_string(planes_.size()) + " planes for " +
                std::to_string(bands_.size()) + " bands");
  }
  std::set<std::string, std::less<>> names;
  for (std::size_t i = 0; i < bands_.size(); ++i) {
    const auto& name = bands_[i].name;
    if (name.empty())
      throw Error({.expected = "a non-empty band name"}, "band without a name");
    if (starts_with_mask_prefix(name)) {
      throw Error({.field = name, .expected = "a band name not starting with 'mask.'"},
                  "reserved band name");
    }
    if (!names.insert(name).second)
      throw Error({.field = name}, "band named twice");
    if (planes_[i].size() != pixel_count()) {
      throw Error({.field = name, .expected = size, .got = std::to_string(planes_[i].size())},
                  "band plane has the wrong size");
    }
  }
  for (const auto& [name, data] : extra_planes_) {
    if (name.empty() || starts_with_mask_prefix(name) || names.contains(name)) {
      throw Error(
          {.field = name, .expected = "a non-empty name not starting with 'mask.' and not a band"},
          "bad extra plane name");
    }
    if (data.size() != pixel_count()) {
      throw Error({.field = name, .expected = size, .got = std::to_string(data.size())},
                  "extra plane has the wrong size");
    }
  }
  const std::pair<const char*, const std::vector<std::uint8_t>*> masks[] = {
      {"mask.saturated", &saturated_}, {"mask.invalid", &invalid_}};
  for (const auto& [name, mask] : masks) {
    if (mask->size() != pixel_count()) {
      throw Error({.field = name, .expected = size, .got = std::to_string(mask->size())},
                  "mask has the wrong size");
    }
    for (const auto value : *mask) {
      if (value > 1) {
        throw Error({.field = name, .expected = "0 or 1", .got = std::to_string(value)},
                    "bad mask value");
      }
    }
  }
}

void RadianceImage::validate() const {
  check_layout();
  const auto check_finite = [this](const std::string& name, const std::vector<float>& data) {
    for (std::size_t i = 0; i < data.size(); ++i) {
      if (!std::isfinite(data[i]) && invalid_[i] == 0) {
        throw Error({.field = name,
                     .expected = "a finite value or the pixel masked invalid",
                     .got = std::to_string(data[i])},
                    "non-finite value at (" + std::to_string(i % width_) + ", " +
                        std::to_string(i / width_) + ")");
      }
    }
  };
  for (std::size_t i = 0; i < bands_.size(); ++i)
    check_finite(bands_[i].name, planes_[i]);
  for (const auto& [name, data] : extra_planes_)
    check_finite(name, data);
}

bool RadianceImage::is_valid(std::size_t pixel, std::size_t band_index) const {
  return !is_invalid(pixel) && !is_saturated(pixel) &&
         std::isfinite(planes_.at(band_index).at(pixel));
}

BandStatistics RadianceImage::statistics(std::string_view band) const {
  const std::size_t b = band_index(band);
  const auto& data = planes_[b];
  BandStatistics stats;
  double sum = 0.0;
  double lowest = 0.0;
  double highest = 0.0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (!is_valid(i, b))
      continue;
    const double value = static_cast<double>(data[i]);
    if (stats.valid_pixels == 0) {
      lowest = highest = value;
    } else {
      lowest = std::min(lowest, value);
      highest = std::max(highest, value);
    }
    sum += value;
    ++stats.valid_pixels;
  }
  if (stats.valid_pixels > 0) {
    stats.min = lowest;
    stats.max = highest;
    stats.mean = sum / static_cast<double>(stats.valid_pixels);
  }
  return stats;
}

}  // namespace rv::image

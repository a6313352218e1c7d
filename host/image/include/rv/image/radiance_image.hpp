#pragma once
// A calibrated radiance image: one float plane per band (band-averaged spectral radiance,
// see DESIGN.md "Physics conventions"), optional extra float planes (standard uncertainty
// per band, provenance codes, ...), a saturated mask and an invalid mask, and free-form
// JSON metadata. Planes are row-major, index = y * width + x, (0, 0) at the top left.
//
// The class does not keep its planes consistent by force: plane() hands out the vector so
// that stages can fill it in place. check_layout() (sizes, names) and validate() (layout
// plus finite values) say when something went wrong; the writers call check_layout().
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/core/error.hpp"

namespace rv::image {

// Unit of band-averaged spectral radiance, the default for every band.
inline constexpr std::string_view kSpectralRadianceUnit = "W m-2 sr-1 nm-1";
// Unit given to channels of an EXR file written by another tool.
inline constexpr std::string_view kUnknownUnit = "unknown";

struct BandInfo {
  std::string name{};  // channel name, e.g. "R" or "b550"
  std::string unit = std::string(kSpectralRadianceUnit);
  std::optional<double> centre_nm{};  // nominal centre wavelength, if known

  bool operator==(const BandInfo&) const = default;
};

// {"name": ..., "unit": ..., "centre_nm": ...} ("centre_nm" left out when unknown).
nlohmann::json band_to_json(const BandInfo& band);
// Reads one band back; `context` (file, field) names where the JSON came from in errors.
BandInfo band_from_json(const nlohmann::json& value, const ErrorContext& context);

// Statistics of one band over its valid pixels (see RadianceImage::is_valid).
struct BandStatistics {
  std::size_t valid_pixels = 0;
  std::optional<double> min{};  // empty when no pixel is valid
  std::optional<double> mean{};
  std::optional<double> max{};
};

class RadianceImage {
 public:
  RadianceImage() = default;
  // Zero-filled planes for each band, clear masks, metadata an empty JSON object.
  RadianceImage(std::size_t width, std::size_t height, std::vector<BandInfo> bands);

  std::size_t width() const noexcept { return width_; }
  std::size_t height() const noexcept { return height_; }
  std::size_t pixel_count() const noexcept { return width_ * height_; }
  // Row-major index of pixel (x, y); no bounds check.
  std::size_t index(std::size_t x, std::size_t y) const noexcept { return y * width_ + x; }

  // Bands, in the order they were given.
  const std::vector<BandInfo>& bands() const noexcept { return bands_; }
  std::size_t band_count() const noexcept { return bands_.size(); }
  std::vector<std::string> band_names() const;
  bool has_band(std::string_view name) const noexcept;
  // Position of `name` in bands(); rv::Error naming the band and the available ones.
  std::size_t band_index(std::string_view name) const;
  const BandInfo& band(std::string_view name) const { return bands_[band_index(name)]; }
  // Appends a band with its plane (zero-filled when `plane` is empty).
  void add_band(BandInfo band, std::vector<float> plane = {});

  std::vector<float>& plane(std::string_view band) { return planes_[band_index(band)]; }
  const std::vector<float>& plane(std::string_view band) const { return planes_[band_index(band)]; }
  std::vector<float>& plane(std::size_t band_index) { return planes_.at(band_index); }
  const std::vector<float>& plane(std::size_t band_index) const { return planes_.at(band_index); }

  // Pixel (x, y) of `band`; rv::Error when out of range or the band is unknown.
  float at(std::size_t x, std::size_t y, std::string_view band) const;
  float& at(std::size_t x, std::size_t y, std::string_view band);

  // Extra planes, e.g. "uncertainty.R" or "provenance", ordered by name. Their names must
  // not clash with a band or start with "mask." (checked by check_layout()).
  const std::map<std::string, std::vector<float>, std::less<>>& extra_planes() const noexcept {
    return extra_planes_;
  }
  bool has_extra_plane(std::string_view name) const noexcept;
  // Sets (or replaces) a plane; an empty `plane` is zero-filled.
  void set_extra_plane(std::string name, std::vector<float> plane = {});
  // rv::Error naming the plane and the available ones when it does not exist.
  std::vector<float>& extra_plane(std::string_view name);
  const std::vector<float>& extra_plane(std::string_view name) const;

  // Masks, one byte per pixel, 1 = set. A pixel may be both saturated and invalid.
  std::vector<std::uint8_t>& saturated_mask() noexcept { return saturated_; }
  const std::vector<std::uint8_t>& saturated_mask() const noexcept { return saturated_; }
  std::vector<std::uint8_t>& invalid_mask() noexcept { return invalid_; }
  const std::vector<std::uint8_t>& invalid_mask() const noexcept { return invalid_; }
  bool is_saturated(std::size_t pixel) const { return saturated_.at(pixel) != 0; }
  bool is_invalid(std::size_t pixel) const { return invalid_.at(pixel) != 0; }
  std::size_t saturated_count() const noexcept;
  std::size_t invalid_count() const noexcept;

  nlohmann::json& metadata() noexcept { return metadata_; }
  const nlohmann::json& metadata() const noexcept { return metadata_; }

  // Sizes and names: width and height non-zero, every plane and mask width*height long,
  // band names non-empty and unique, extra plane names free of clashes, masks 0 or 1.
  // rv::Error naming the first offending band, plane or mask.
  void check_layout() const;
  // check_layout() and then every band and extra plane finite at each pixel not masked
  // invalid; rv::Error naming the first non-finite value's plane and (x, y).
  void validate() const;

  // A pixel counts in statistics and previews when it is neither invalid nor saturated
  // (a saturated value is only a lower bound) and the band value there is finite.
  bool is_valid(std::size_t pixel, std::size_t band_index) const;
  BandStatistics statistics(std::string_view band) const;

 private:
  std::size_t width_ = 0;
  std::size_t height_ = 0;
  std::vector<BandInfo> bands_;
  std::vector<std::vector<float>> planes_;
  std::map<std::string, std::vector<float>, std::less<>> extra_planes_;
  std::vector<std::uint8_t> saturated_;
  std::vector<std::uint8_t> invalid_;
  nlohmann::json metadata_ = nlohmann::json::object();
};

}  // namespace rv::image

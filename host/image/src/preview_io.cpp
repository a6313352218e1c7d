#include "rv/image/preview_io.hpp"

#include "rv/color/color_spaces.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>

#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"

namespace rv::image {
namespace {

namespace fs = std::filesystem;

constexpr double kPercentile = 0.99;  // of valid pixels, mapped to kPercentileDisplay
constexpr double kPercentileDisplay = 0.9;
constexpr std::size_t kMaxPercentileSamples = std::size_t{1} << 22;  // values, for speed
constexpr double kFullScale = 65535.0;

std::string lower_extension(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

// The nearest-rank 99th percentile of the finite valid values of `bands` (evenly sampled
// when there are many), or nothing when no pixel is valid.
std::optional<double> valid_percentile(const RadianceImage& image,
                                       const std::vector<std::size_t>& bands) {
  const std::size_t pixels = image.pixel_count();
  const std::size_t step = std::max<std::size_t>(1, pixels * bands.size() / kMaxPercentileSamples);
  std::vector<float> values;
  for (std::size_t i = 0; i < pixels; i += step) {
    for (const auto band : bands) {
      if (image.is_valid(i, band))
        values.push_back(image.plane(band)[i]);
    }
  }
  if (values.empty())
    return std::nullopt;
  const auto rank =
      static_cast<std::size_t>(std::ceil(kPercentile * static_cast<double>(values.size())));
  const auto nth = values.begin() + static_cast<std::ptrdiff_t>(std::max<std::size_t>(rank, 1) - 1);
  std::nth_element(values.begin(), nth, values.end());
  return static_cast<double>(*nth);
}

std::uint16_t encode(float radiance, double exposure, PreviewEncoding encoding) {
  if (std::isnan(radiance))
    return 0;
  double value = static_cast<double>(radiance) * exposure;
  value = std::clamp(value, 0.0, 1.0);  // +inf clamps to 1, -inf to 0
  if (encoding == PreviewEncoding::srgb)
    value = color::srgb_encode(value);  // finite: clamped above
  return static_cast<std::uint16_t>(std::lround(value * kFullScale));
}

}  // namespace

std::vector<std::string> preview_bands(const RadianceImage& image, const PreviewOptions& options) {
  if (!options.bands.empty()) {
    if (options.bands.size() != 1 && options.bands.size() != 3) {
      throw Error({.field = "bands",
                   .expected = "one band (grey) or three (red, green, blue)",
                   .got = std::to_string(options.bands.size()) + " bands"},
                  "bad preview bands");
    }
    for (const auto& name : options.bands)
      (void)image.band_index(name);  // names the band
    return options.bands;
  }
  if (image.has_band("R") && image.has_band("G") && image.has_band("B"))
    return {"R", "G", "B"};
  // A CFA frame's planes (decoded raws, at-range.exr): the first green for green.
  if (image.has_band("R") && image.has_band("G1") && image.has_band("B"))
    return {"R", "G1", "B"};
  auto names = image.band_names();
  if (names.size() == 1)
    return names;
  if (names.size() == 3) {
    auto bands = image.bands();
    const bool all_centres = std::all_of(bands.begin(), bands.end(),
                                         [](const BandInfo& band) { return band.centre_nm; });
    if (all_centres) {
      std::stable_sort(bands.begin(), bands.end(), [](const BandInfo& a, const BandInfo& b) {
        return *a.centre_nm > *b.centre_nm;
      });
    }
    return {bands[0].name, bands[1].name, bands[2].name};
  }
  std::string available;
  for (const auto& name : names)
    available += (available.empty() ? "" : ", ") + name;
  throw Error({.field = "bands", .expected = "one or three bands chosen from: " + available},
              "cannot choose preview bands by default");
}

PreviewResult write_preview(const fs::path& path, const RadianceImage& image,
                            const PreviewOptions& options) {
  const std::string file = path.string();
  const std::string extension = lower_extension(path);
  if (extension != ".png" && extension != ".tif" && extension != ".tiff") {
    throw Error({.file = file,
                 .expected = "a .png, .tif or .tiff file name",
                 .got = "'" + path.extension().string() + "'"},
                "unsupported preview format");
  }
  try {
    image.check_layout();
    PreviewResult result;
    result.bands = preview_bands(image, options);
    std::vector<std::size_t> bands;
    for (const auto& name : result.bands)
      bands.push_back(image.band_index(name));

    if (options.exposure) {
      if (!std::isfinite(*options.exposure) || *options.exposure <= 0.0) {
        throw Error({.field = "exposure",
                     .expected = "a finite number > 0",
                     .got = std::to_string(*options.exposure)},
                    "bad preview exposure");
      }
      result.exposure = *options.exposure;
    } else {
      result.automatic_exposure = true;
      const auto percentile = valid_percentile(image, bands);
      // An image without a valid positive pixel keeps exposure 1 (it shows black).
      result.exposure = percentile && *percentile > 0.0 ? kPercentileDisplay / *percentile : 1.0;
    }

    const int rows = static_cast<int>(image.height());
    const int cols = static_cast<int>(image.width());
    const int channels = static_cast<int>(bands.size());
    cv::Mat picture(rows, cols, CV_16UC(channels));
    for (int y = 0; y < rows; ++y) {
      auto* row = picture.ptr<std::uint16_t>(y);
      for (int x = 0; x < cols; ++x) {
        const std::size_t pixel =
            image.index(static_cast<std::size_t>(x), static_cast<std::size_t>(y));
        for (int c = 0; c < channels; ++c) {
          // OpenCV stores colour as B, G, R: channel c shows band (channels - 1 - c).
          const std::size_t band = bands[static_cast<std::size_t>(channels - 1 - c)];
          std::uint16_t value = encode(image.plane(band)[pixel], result.exposure, options.encoding);
          if (image.is_saturated(pixel))
            value = std::numeric_limits<std::uint16_t>::max();
          if (image.is_invalid(pixel))
            value = 0;
          row[static_cast<std::size_t>(x * channels + c)] = value;
        }
      }
    }

    AtomicFile output(path);
    if (!cv::imwrite(output.temp_path().string(), picture)) {
      throw Error({.file = file}, "cannot write preview image");
    }
    output.commit();
    return result;
  } catch (const Error& error) {
    if (!error.context().file.empty())
      throw;
    ErrorContext context = error.context();
    context.file = file;
    throw Error(std::move(context), error.description());
  } catch (const std::exception& error) {  // cv::Exception
    throw Error({.file = file}, std::string("cannot write preview image: ") + error.what());
  }
}

}  // namespace rv::image

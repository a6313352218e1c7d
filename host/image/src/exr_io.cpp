#include "rv/image/exr_io.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <ImfTestFile.h>
#include <ImfThreading.h>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <exception>
#include <string>
#include <thread>
#include <utility>

#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/core/parallel_for.hpp"

namespace rv::image {
namespace {

namespace fs = std::filesystem;

// Header facts plus what reading the pixels needs.
struct ParsedHeader {
  ExrHeaderInfo info;
  Imath::Box2i data_window;
};

// Re-throws an error raised without a file (e.g. by RadianceImage) with `file` attached.
[[noreturn]] void rethrow_with_file(const Error& error, const fs::path& file) {
  if (!error.context().file.empty())
    throw error;
  ErrorContext context = error.context();
  context.file = file.string();
  throw Error(std::move(context), error.description());
}

// Runs `action`, turning OpenEXR (Iex) and other library exceptions into rv::Error.
template <class Action>
auto guarded(const fs::path& file, const char* what, Action&& action) {
  try {
    return action();
  } catch (const Error& error) {
    rethrow_with_file(error, file);
  } catch (const std::exception& error) {
    throw Error({.file = file.string()}, std::string(what) + ": " + error.what());
  }
}

std::string pixel_type_name(Imf::PixelType type) {
  switch (type) {
    case Imf::UINT:
      return "UINT";
    case Imf::HALF:
      return "HALF";
    case Imf::FLOAT:
      return "FLOAT";
    default:
      return "unknown type";
  }
}

void require_channel(const Imf::ChannelList& channels, const std::string& file,
                     const std::string& name, Imf::PixelType type, const std::string& why) {
  const Imf::Channel* channel = channels.findChannel(name);
  if (channel == nullptr) {
    throw Error({.file = file,
                 .field = name,
                 .expected = "a " + pixel_type_name(type) + " channel (" + why + ")"},
                "missing channel");
  }
  if (channel->type != type) {
    throw Error({.file = file,
                 .field = name,
                 .expected = "a " + pixel_type_name(type) + " channel (" + why + ")",
                 .got = pixel_type_name(channel->type)},
                "channel has the wrong pixel type");
  }
}

const std::string* string_attribute(const Imf::Header& header, const std::string& file,
                                    std::string_view name, bool required) {
  const std::string key(name);
  if (const auto* attribute = header.findTypedAttribute<Imf::StringAttribute>(key)) {
    return &attribute->value();
  }
  if (header.find(key) != header.end() || required) {
    throw Error(
        {.file = file, .field = key, .expected = "a string attribute holding JSON"},
        header.find(key) != header.end() ? "attribute has the wrong type" : "missing attribute");
  }
  return nullptr;
}

nlohmann::json parse_attribute_json(const std::string& text, const std::string& file,
                                    std::string_view name) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    throw Error({.file = file, .field = std::string(name), .expected = "valid JSON"},
                std::string("attribute is not valid JSON: ") + error.what());
  }
}

// Fills `parsed.info` for a file written by RenderView (format version present).
void describe_renderview(const Imf::Header& header, const std::string& file, int version,
                         ExrHeaderInfo& info) {
  if (version != kExrFormatVersion) {
    throw Error({.file = file,
                 .field = std::string(kFormatVersionAttribute),
                 .expected = "format version " + std::to_string(kExrFormatVersion),
                 .got = std::to_string(version)},
                "unsupported RenderView EXR format version");
  }
  info.format_version = version;
  const auto bands_json = parse_attribute_json(
      *string_attribute(header, file, kBandsAttribute, true), file, kBandsAttribute);
  if (!bands_json.is_array() || bands_json.empty()) {
    throw Error({.file = file,
                 .field = std::string(kBandsAttribute),
                 .expected = "a non-empty JSON list of bands",
                 .got = bands_json.dump()},
                "bad band list");
  }
  for (std::size_t i = 0; i < bands_json.size(); ++i) {
    const ErrorContext where{.file = file,
                             .field = std::string(kBandsAttribute) + "[" + std::to_string(i) + "]"};
    info.bands.push_back(band_from_json(bands_json[i], where));
  }
  info.metadata = parse_attribute_json(*string_attribute(header, file, kMetadataAttribute, true),
                                       file, kMetadataAttribute);

  const auto& channels = header.channels();
  for (const auto& band : info.bands) {
    require_channel(channels, file, band.name, Imf::FLOAT,
                    "band listed in " + std::string(kBandsAttribute));
  }
  require_channel(channels, file, std::string(kSaturatedMaskChannel), Imf::UINT, "mask");
  require_channel(channels, file, std::string(kInvalidMaskChannel), Imf::UINT, "mask");
  info.has_masks = true;
  for (auto it = channels.begin(); it != channels.end(); ++it) {
    const std::string name = it.name();
    bool is_band = false;
    for (const auto& band : info.bands)
      is_band = is_band || band.name == name;
    if (!is_band && name != kSaturatedMaskChannel && name != kInvalidMaskChannel) {
      info.extra_planes.push_back(name);
    }
  }
  if (header.dataWindow() != header.displayWindow()) {
    throw Error({.file = file, .field = "dataWindow", .expected = "the display window"},
                "RenderView images cover their whole display window");
  }
}

// Fills `info` for an EXR from another tool: each channel is a band of unknown unit.
void describe_plain(const Imf::Header& header, ExrHeaderInfo& info) {
  const auto& channels = header.channels();
  const bool saturated = channels.findChannel(std::string(kSaturatedMaskChannel)) != nullptr;
  const bool invalid = channels.findChannel(std::string(kInvalidMaskChannel)) != nullptr;
  info.has_masks = saturated || invalid;
  for (auto it = channels.begin(); it != channels.end(); ++it) {
    const std::string name = it.name();
    if (name == kSaturatedMaskChannel || name == kInvalidMaskChannel)
      continue;
    info.bands.push_back({.name = name, .unit = std::string(kUnknownUnit), .centre_nm = {}});
  }
}

ParsedHeader parse_header(const Imf::Header& header, const std::string& file) {
  ParsedHeader parsed;
  parsed.data_window = header.dataWindow();
  const auto& window = parsed.data_window;
  parsed.info.width = static_cast<std::size_t>(std::int64_t{window.max.x} - window.min.x + 1);
  parsed.info.height = static_cast<std::size_t>(std::int64_t{window.max.y} - window.min.y + 1);
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
    if (it.channel().xSampling != 1 || it.channel().ySampling != 1) {
      throw Error({.file = file, .field = it.name(), .expected = "sampling 1 x 1"},
                  "subsampled channels are not supported");
    }
  }
  const std::string version_key(kFormatVersionAttribute);
  if (const auto* version = header.findTypedAttribute<Imf::IntAttribute>(version_key)) {
    describe_renderview(header, file, version->value(), parsed.info);
  } else if (header.find(version_key) != header.end()) {
    throw Error({.file = file, .field = version_key, .expected = "an int attribute"},
                "attribute has the wrong type");
  } else if (string_attribute(header, file, kBandsAttribute, false) != nullptr) {
    throw Error({.file = file,
                 .field = version_key,
                 .expected = "format version " + std::to_string(kExrFormatVersion)},
                "missing attribute (the file has renderview.bands but no version)");
  } else {
    describe_plain(header, parsed.info);
  }
  if (parsed.info.bands.empty()) {
    throw Error({.file = file, .expected = "at least one image channel"}, "no bands in file");
  }
  return parsed;
}

// Checks that `path` is an existing, flat, single-part OpenEXR file before opening it.
void check_exr_file(const fs::path& path) {
  const std::string file = path.string();
  std::error_code ignored;
  if (!fs::exists(path, ignored))
    throw Error({.file = file}, "file does not exist");
  if (fs::is_directory(path, ignored))
    throw Error({.file = file}, "is a directory, not a file");
  bool tiled = false;
  bool deep = false;
  bool multi_part = false;
  if (!Imf::isOpenExrFile(file.c_str(), tiled, deep, multi_part)) {
    throw Error({.file = file, .expected = "an OpenEXR image"}, "not an OpenEXR file");
  }
  if (deep)
    throw Error({.file = file}, "deep OpenEXR images are not supported");
  if (multi_part)
    throw Error({.file = file}, "multi-part OpenEXR files are not supported");
}

std::uint8_t mask_value(std::uint32_t value, std::string_view channel, std::size_t pixel,
                        std::size_t width) {
  if (value > 1) {
    throw Error({.field = std::string(channel), .expected = "0 or 1", .got = std::to_string(value)},
                "bad mask value at (" + std::to_string(pixel % width) + ", " +
                    std::to_string(pixel / width) + ")");
  }
  return static_cast<std::uint8_t>(value);
}

// OpenEXR compresses and decompresses blocks of scan lines on its own thread pool, sized
// once to the CPUs this process may use.
void use_exr_threads() {
  static const bool once = [] {
    Imf::setGlobalThreadCount(static_cast<int>(std::max(1U, rv::available_cpus())));
    return true;
  }();
  (void)once;
}

}  // namespace

void write_exr(const fs::path& path, const RadianceImage& image) {
  write_exr(path, image, ExrLayout::renderview);
}

void write_exr(const fs::path& path, const RadianceImage& image, ExrLayout layout) {
  const bool plain = layout == ExrLayout::plain;
  guarded(path, "cannot write OpenEXR file", [&] {
    image.check_layout();
    if (image.width() > INT_MAX || image.height() > INT_MAX) {
      throw Error({.expected = "width and height below 2^31"}, "image too large for OpenEXR");
    }
    const int width = static_cast<int>(image.width());
    const int height = static_cast<int>(image.height());
    Imf::Header header(width, height);
    header.compression() = Imf::ZIP_COMPRESSION;
    // zlib level 1 rather than OpenEXR's default 6: the planes are sensor noise in float
    // and barely compress either way, and level 1 writes several times faster
    // (tools/bench/decode_bench.sh, docs/benchmarks.md). Still lossless.
    header.zipCompressionLevel() = 1;
    use_exr_threads();
    nlohmann::json bands = nlohmann::json::array();
    for (const auto& band : image.bands())
      bands.push_back(band_to_json(band));
    if (!plain) {
      header.insert(std::string(kFormatVersionAttribute), Imf::IntAttribute(kExrFormatVersion));
      header.insert(std::string(kBandsAttribute), Imf::StringAttribute(bands.dump()));
      header.insert(std::string(kMetadataAttribute), Imf::StringAttribute(image.metadata().dump()));
    }

    const auto window = header.dataWindow();
    Imf::FrameBuffer frame;
    const auto add_float = [&](const std::string& name, const std::vector<float>& data) {
      header.channels().insert(name, Imf::Channel(Imf::FLOAT));
      frame.insert(name, Imf::Slice::Make(Imf::FLOAT, data.data(), window));
    };
    for (std::size_t i = 0; i < image.band_count(); ++i) {
      add_float(image.bands()[i].name, image.plane(i));
    }
    if (!plain)
      for (const auto& [name, data] : image.extra_planes())
        add_float(name, data);
    // EXR has no 8-bit pixel type: masks are stored as UINT (32-bit) channels.
    const std::vector<std::uint32_t> saturated(image.saturated_mask().begin(),
                                               image.saturated_mask().end());
    const std::vector<std::uint32_t> invalid(image.invalid_mask().begin(),
                                             image.invalid_mask().end());
    for (const auto& [name, data] :
         {std::pair{kSaturatedMaskChannel, &saturated}, std::pair{kInvalidMaskChannel, &invalid}}) {
      if (plain)
        break;
      header.channels().insert(std::string(name), Imf::Channel(Imf::UINT));
      frame.insert(std::string(name), Imf::Slice::Make(Imf::UINT, data->data(), window));
    }

    AtomicFile output(path);
    {
      Imf::OutputFile file(output.temp_path().c_str(), header);
      file.setFrameBuffer(frame);
      file.writePixels(height);
    }  // closes the file before it is renamed into place
    output.commit();
  });
}

ExrHeaderInfo read_exr_header(const fs::path& path) {
  check_exr_file(path);
  return guarded(path, "cannot read OpenEXR file", [&] {
    const Imf::InputFile file(path.c_str());
    return parse_header(file.header(), path.string()).info;
  });
}

RadianceImage read_exr(const fs::path& path) {
  check_exr_file(path);
  return guarded(path, "cannot read OpenEXR file", [&] {
    Imf::InputFile file(path.c_str());
    auto [info, window] = parse_header(file.header(), path.string());
    RadianceImage image(info.width, info.height, info.bands);
    const std::size_t pixels = image.pixel_count();
    Imf::FrameBuffer frame;
    for (std::size_t i = 0; i < image.band_count(); ++i) {
      frame.insert(info.bands[i].name, Imf::Slice::Make(Imf::FLOAT, image.plane(i).data(), window));
    }
    for (const auto& name : info.extra_planes) {
      image.set_extra_plane(name);
      frame.insert(name, Imf::Slice::Make(Imf::FLOAT, image.extra_plane(name).data(), window));
    }
    const auto& channels = file.header().channels();
    std::vector<std::uint32_t> saturated(pixels, 0);
    std::vector<std::uint32_t> invalid(pixels, 0);
    for (const auto& [name, data] :
         {std::pair{kSaturatedMaskChannel, &saturated}, std::pair{kInvalidMaskChannel, &invalid}}) {
      if (channels.findChannel(std::string(name)) != nullptr) {
        frame.insert(std::string(name), Imf::Slice::Make(Imf::UINT, data->data(), window));
      }
    }
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);

    for (std::size_t i = 0; i < pixels; ++i) {
      image.saturated_mask()[i] = mask_value(saturated[i], kSaturatedMaskChannel, i, info.width);
      image.invalid_mask()[i] = mask_value(invalid[i], kInvalidMaskChannel, i, info.width);
    }
    image.metadata() = std::move(info.metadata);
    image.check_layout();  // duplicate or reserved names in the band list
    return image;
  });
}

}  // namespace rv::image

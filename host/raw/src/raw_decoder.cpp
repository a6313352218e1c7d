// Raw decoding through LibRaw (thread-safe libraw_r), with the checks LibRaw leaves to its
// caller: it returns success for many damaged files (docs/reference/raw-decoding.md).
#include "rv/raw/raw_decoder.hpp"

#include <libraw/libraw.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <ctime>
#include <memory>
#include <system_error>

#include "huge_pages.hpp"
#include "libraw_checks.hpp"
#include "rv/core/error.hpp"

namespace rv::raw {
namespace {

using detail::camera_clock;
using detail::libraw_failure;
using detail::refuse;

void on_data_error(void* data, const char* /*file*/, const int offset) {
  auto* counter = static_cast<detail::DataErrorCounter*>(data);
  if (counter->count == 0)
    counter->first_offset = offset;
  ++counter->count;
}

double setting(float value, std::string_view name, std::string_view field) {
  if (!std::isfinite(value) || value < 0.0F) {
    throw Error({.file = std::string(name),
                 .field = std::string(field),
                 .expected = "a finite number >= 0",
                 .got = std::to_string(value)},
                "damaged metadata");
  }
  return static_cast<double>(value);
}

DecodedRaw unpack_and_check(LibRaw& processor, detail::DataErrorCounter& errors,
                            std::string_view name, std::uintmax_t file_bytes, bool looks_like_jpeg,
                            const DecodeLimits& limits) {
  detail::check_opened_layout(processor, name, limits);
  const int unpacked = processor.unpack();
  if (unpacked != LIBRAW_SUCCESS) {
    refuse(name, libraw_failure("unpack", unpacked, looks_like_jpeg));
  }
  detail::check_unpacked_data(processor, errors, name, file_bytes);

  const auto& d = processor.imgdata;
  DecodedRaw out;
  RawMetadata& m = out.metadata;
  m.make = detail::printable(d.idata.make);
  m.model = detail::printable(d.idata.model);
  m.serial = detail::printable(d.shootinginfo.BodySerial);
  m.exposure_s = setting(d.other.shutter, name, "exposure_s");
  m.iso = setting(d.other.iso_speed, name, "iso");
  m.aperture_f = setting(d.other.aperture, name, "aperture_f");
  m.focal_length_mm = std::isfinite(d.other.focal_len) && d.other.focal_len > 0.0F
                          ? static_cast<double>(d.other.focal_len)
                          : 0.0;
  m.timestamp_camera_clock = camera_clock(d.other.timestamp);
  m.width = d.sizes.width;
  m.height = d.sizes.height;
  m.left_margin = d.sizes.left_margin;
  m.top_margin = d.sizes.top_margin;
  m.raw_width = d.sizes.raw_width;
  m.raw_height = d.sizes.raw_height;
  m.container_bits = static_cast<int>(d.color.raw_bps);
  m.decoder = detail::printable(processor.unpack_function_name());
  m.cfa = detail::visible_cfa(processor, name);
  m.black_level_dn = detail::block_black_levels(processor, name);
  if (d.color.maximum == 0 || d.color.maximum > 65535) {
    refuse(name, "damaged metadata: white level " + std::to_string(d.color.maximum) +
                     " (expected 1 ... 65535)");
  }
  m.white_level_dn = static_cast<std::uint16_t>(d.color.maximum);
  for (const std::uint16_t black : m.black_level_dn) {
    if (black >= m.white_level_dn) {
      refuse(name, "damaged metadata: black level " + std::to_string(black) +
                       " not below the white level " + std::to_string(m.white_level_dn));
    }
  }

  // The visible area, cropped to whole 2x2 blocks.
  RawMosaic& mosaic = out.mosaic;
  mosaic.width = m.width - m.width % 2;
  mosaic.height = m.height - m.height % 2;
  mosaic.cfa = m.cfa;
  // Rows are appended rather than written into a zero-filled vector: at 12 MP the zero fill
  // and its page faults cost as much as the copy (tools/bench/decode_bench.sh).
  mosaic.dn.reserve(mosaic.width * mosaic.height);
  detail::advise_huge_pages(mosaic.dn.data(), mosaic.dn.capacity() * sizeof(std::uint16_t));
  const std::size_t stride = d.sizes.raw_pitch / 2;
  const std::uint16_t white = m.white_level_dn;
  std::uint16_t largest = 0;
  for (std::size_t y = 0; y < mosaic.height; ++y) {
    const std::uint16_t* row = d.rawdata.raw_image + (y + m.top_margin) * stride + m.left_margin;
    mosaic.dn.insert(mosaic.dn.end(), row, row + mosaic.width);
    // The row is still in cache: its maximum in one vectorisable pass.
    for (std::size_t x = 0; x < mosaic.width; ++x)
      largest = std::max(largest, row[x]);
  }
  const std::uint32_t needed = std::max<std::uint32_t>(largest, white);
  int bits = 1;
  while (bits < 16 && ((std::uint32_t{1} << static_cast<unsigned>(bits)) - 1) < needed)
    ++bits;
  m.bits_per_sample = bits;
  mosaic.bits_per_sample = bits;
  mosaic.white_level_dn = white;
  mosaic.black_level_dn = *std::min_element(m.black_level_dn.begin(), m.black_level_dn.end());
  out.data_error_count = errors.count;
  return out;
}

std::unique_ptr<LibRaw> make_processor(detail::DataErrorCounter& errors) {
  auto processor = std::make_unique<LibRaw>(LIBRAW_OPTIONS_NONE);
  // The file's white level, not one LibRaw lowers from the data (../shared/data/README.md).
  processor->imgdata.params.adjust_maximum_thr = 0.0F;
  processor->set_dataerror_handler(on_data_error, &errors);
  return processor;
}

}  // namespace

DecodedRaw decode_raw_file(const std::filesystem::path& path, const DecodeLimits& limits) {
  const std::string name = path.string();
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) {
    refuse(name, "cannot open raw file: " +
                     (error ? error.message() : std::string("No such file or directory")));
  }
  if (!std::filesystem::is_regular_file(status))
    refuse(name, "not a regular file");
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  if (error)
    refuse(name, "cannot read the file size: " + error.message());
  detail::check_file_size(bytes, name, limits);
  if (bytes == 0)
    refuse(name, "empty file");
  const bool jpeg = detail::starts_like_jpeg(path);

  detail::DataErrorCounter errors;
  auto processor = make_processor(errors);
  const int opened = processor->open_file(path.c_str());
  if (opened != LIBRAW_SUCCESS)
    refuse(name, detail::open_failure(opened, jpeg, path));
  return unpack_and_check(*processor, errors, name, bytes, jpeg, limits);
}

DecodedRaw decode_raw_buffer(std::span<const std::uint8_t> bytes, std::string_view name,
                             const DecodeLimits& limits) {
  detail::check_file_size(bytes.size(), name, limits);
  const bool jpeg = bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF;
  if (bytes.empty())
    refuse(name, "empty file");
  detail::DataErrorCounter errors;
  auto processor = make_processor(errors);
  // LibRaw's buffer stream only reads the buffer; its API takes a non-const pointer.
  void* data =
      const_cast<std::uint8_t*>(bytes.data());  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  const int opened = processor->open_buffer(data, bytes.size());
  if (opened != LIBRAW_SUCCESS)
    refuse(name, detail::open_failure(opened, jpeg, bytes));
  return unpack_and_check(*processor, errors, name, bytes.size(), jpeg, limits);
}

nlohmann::json raw_metadata_to_json(const RawMetadata& m) {
  nlohmann::json blacks = nlohmann::json::array();
  for (const auto b : m.black_level_dn)
    blacks.push_back(b);
  return {{"make", m.make},
          {"model", m.model},
          {"serial", m.serial},
          {"exposure_s", m.exposure_s},
          {"iso", m.iso},
          {"aperture_f", m.aperture_f},
          {"focal_length_mm", m.focal_length_mm},
          {"timestamp_camera_clock", m.timestamp_camera_clock
                                         ? nlohmann::json(*m.timestamp_camera_clock)
                                         : nlohmann::json(nullptr)},
          {"white_level_dn", m.white_level_dn},
          {"black_level_dn", blacks},
          {"cfa", std::string(cfa_pattern_name(m.cfa))},
          {"bits_per_sample", m.bits_per_sample},
          {"container_bits", m.container_bits},
          {"width", m.width},
          {"height", m.height},
          {"left_margin", m.left_margin},
          {"top_margin", m.top_margin},
          {"raw_width", m.raw_width},
          {"raw_height", m.raw_height},
          {"decoder", m.decoder}};
}

}  // namespace rv::raw

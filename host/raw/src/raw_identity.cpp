#include "rv/raw/raw_identity.hpp"

#include <libraw/libraw.h>

#include <cmath>
#include <memory>

#include "libraw_checks.hpp"
#include "rv/core/error.hpp"

namespace rv::raw {
namespace {

struct ExifFields {
  std::optional<std::uint32_t> image_number{};
};

// LibRaw calls this for every EXIF tag it parses, with the stream at the tag's value and
// `order` the file's byte order (0x4949 "II" little-endian, 0x4d4d "MM" big-endian); it
// restores the position afterwards. ImageNumber is LONG (4) or SHORT (3), count 1.
void on_exif_tag(void* context, int tag, int type, int len, unsigned int order, void* stream,
                 INT64 /*base*/) {
  constexpr int kImageNumber = 0x9211;
  if (tag != kImageNumber || len != 1 || (type != 3 && type != 4))
    return;
  auto* in = static_cast<LibRaw_abstract_datastream*>(stream);
  unsigned char b[4] = {0, 0, 0, 0};
  const int size = type == 4 ? 4 : 2;
  if (in->read(b, 1, static_cast<std::size_t>(size)) != size)
    return;
  std::uint32_t value = 0;
  for (int i = 0; i < size; ++i) {
    const int shift = order == 0x4949 ? 8 * i : 8 * (size - 1 - i);
    value |= static_cast<std::uint32_t>(b[i]) << static_cast<unsigned>(shift);
  }
  static_cast<ExifFields*>(context)->image_number = value;
}

}  // namespace

RawIdentity read_raw_identity(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    detail::refuse(name, "cannot open raw file: not an existing regular file");
  const bool jpeg = detail::starts_like_jpeg(path);
  ExifFields exif;
  auto processor = std::make_unique<LibRaw>(LIBRAW_OPTIONS_NONE);
  processor->set_exifparser_handler(on_exif_tag, &exif);
  const int opened = processor->open_file(path.c_str());
  if (opened != LIBRAW_SUCCESS)
    detail::refuse(name, detail::open_failure(opened, jpeg, path));
  const auto& d = processor->imgdata;
  if (d.sizes.raw_width == 0 || d.sizes.raw_height == 0)
    detail::refuse(name, "holds no raw image");
  RawIdentity id;
  id.make = detail::printable(d.idata.make);
  id.model = detail::printable(d.idata.model);
  id.serial = detail::printable(d.shootinginfo.BodySerial);
  id.timestamp_camera_clock = detail::camera_clock(d.other.timestamp);
  id.image_number = exif.image_number;
  id.exposure_s = std::isfinite(d.other.shutter) && d.other.shutter > 0.0F
                      ? static_cast<double>(d.other.shutter)
                      : 0.0;
  return id;
}

}  // namespace rv::raw

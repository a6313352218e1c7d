#include "rv/raw/dng_writer.hpp"

#include <tiffio.h>

#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "tiff_messages.hpp"

namespace rv::raw {
namespace {

using detail::TiffHandle;
using detail::TiffMessages;

// DNG 1.4.0.0, readable by DNG 1.1 readers (nothing here needs a later reader).
constexpr std::array<std::uint8_t, 4> kDngVersion = {1, 4, 0, 0};
constexpr std::array<std::uint8_t, 4> kDngBackwardVersion = {1, 1, 0, 0};
constexpr std::array<std::uint8_t, 4> kExifVersion = {'0', '2', '3', '0'};
constexpr std::uint16_t kCalibrationIlluminantD65 = 21;  // EXIF LightSource code
constexpr std::uint16_t kCfaLayoutRectangular = 1;
constexpr std::uint16_t kOrientationTopLeft = 1;

[[noreturn]] void fail_field(const std::string& field, const std::string& expected,
                             const std::string& got, const std::string& what) {
  throw Error({.field = field, .expected = expected, .got = got}, what);
}

void require_ascii(const std::string& field, const std::string& value, bool required) {
  if (required && value.empty())
    fail_field(field, "a non-empty name", "''", "missing value");
  for (const char c : value) {
    if (c < 0x20 || c > 0x7e) {
      fail_field(field, "printable ASCII (TIFF ASCII tags)", "'" + value + "'",
                 "invalid character");
    }
  }
}

void require_positive(const std::string& field, double value) {
  if (!std::isfinite(value) || value <= 0) {
    fail_field(field, "a finite positive number", std::to_string(value), "invalid value");
  }
}

// "YYYY:MM:DD HH:MM:SS" with a real calendar date (EXIF 2.3, DateTimeOriginal).
bool is_exif_datetime(std::string_view text) {
  constexpr std::string_view kShape = "dddd:dd:dd dd:dd:dd";
  if (text.size() != kShape.size())
    return false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const bool digit = text[i] >= '0' && text[i] <= '9';
    if (kShape[i] == 'd' ? !digit : text[i] != kShape[i])
      return false;
  }
  auto number = [&](std::size_t at, std::size_t digits) {
    int value = 0;
    for (std::size_t i = at; i < at + digits; ++i)
      value = value * 10 + (text[i] - '0');
    return value;
  };
  const int year = number(0, 4), month = number(5, 2), day = number(8, 2);
  const int hour = number(11, 2), minute = number(14, 2), second = number(17, 2);
  if (year < 1 || month < 1 || month > 12 || hour > 23 || minute > 59 || second > 59) {
    return false;
  }
  constexpr std::array<int, 12> kDays = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  const int days = kDays[static_cast<std::size_t>(month - 1)] + (month == 2 && leap ? 1 : 0);
  return day >= 1 && day <= days;
}

[[noreturn]] void rethrow_with_file(const Error& error, const std::filesystem::path& path) {
  ErrorContext context = error.context();
  context.file = path.string();
  throw Error(std::move(context), error.description());
}

// TIFFSetField, failing with the tag's name (libtiff's own message is quoted by fail()).
template <typename... Values>
void set_tag(TIFF* tif, const TiffMessages& messages, std::uint32_t tag, const char* name,
             Values... values) {
  if (TIFFSetField(tif, tag, values...) != 1) {
    messages.fail(std::string("cannot set tag ") + name);
  }
}

void set_text_tag(TIFF* tif, const TiffMessages& messages, std::uint32_t tag, const char* name,
                  const std::string& text) {
  if (!text.empty())
    set_tag(tif, messages, tag, name, text.c_str());
}

constexpr ttag_t kImageNumberTag = 0x9211;

// The EXIF IFD. libtiff writes it as a custom directory and returns its offset, which IFD0
// then points to (TIFFTAG_EXIFIFD); writing it first keeps IFD0 written exactly once.
std::uint64_t write_exif_directory(TIFF* tif, const TiffMessages& messages,
                                   const DngMetadata& metadata) {
  if (TIFFCreateEXIFDirectory(tif) != 0)
    messages.fail("cannot create the EXIF directory");
  set_tag(tif, messages, EXIFTAG_EXIFVERSION, "ExifVersion", kExifVersion.data());
  set_tag(tif, messages, EXIFTAG_EXPOSURETIME, "ExposureTime", metadata.exposure_time_s);
  set_tag(tif, messages, EXIFTAG_FNUMBER, "FNumber", metadata.f_number);
  const auto iso = static_cast<std::uint16_t>(std::lround(metadata.iso));
  set_tag(tif, messages, EXIFTAG_ISOSPEEDRATINGS, "ISOSpeedRatings", 1, &iso);
  set_tag(tif, messages, EXIFTAG_DATETIMEORIGINAL, "DateTimeOriginal",
          metadata.datetime_original.c_str());
  set_tag(tif, messages, EXIFTAG_FOCALLENGTH, "FocalLength", metadata.focal_length_mm);
  set_text_tag(tif, messages, EXIFTAG_BODYSERIALNUMBER, "BodySerialNumber", metadata.serial);
  if (metadata.image_number) {
    // ImageNumber (TIFF/EP 0x9211, also read from the EXIF IFD by LibRaw's EXIF parser): the
    // camera's frame counter. libtiff's EXIF field set lacks it, so it is declared here.
    static const TIFFFieldInfo kImageNumber[] = {{kImageNumberTag, 1, 1, TIFF_LONG, FIELD_CUSTOM, 1,
                                                  0, const_cast<char*>("ImageNumber")}};  // NOLINT
    if (TIFFMergeFieldInfo(tif, kImageNumber, 1) != 0)
      messages.fail("cannot declare the ImageNumber tag");
    set_tag(tif, messages, kImageNumberTag, "ImageNumber", *metadata.image_number);
  }
  std::uint64_t offset = 0;
  if (TIFFWriteCustomDirectory(tif, &offset) != 1) {
    messages.fail("cannot write the EXIF directory");
  }
  // Back to an ordinary image directory for IFD0.
  TIFFFreeDirectory(tif);
  TIFFCreateDirectory(tif);
  return offset;
}

void set_image_tags(TIFF* tif, const TiffMessages& messages, const RawMosaic& mosaic) {
  const auto width = static_cast<std::uint32_t>(mosaic.width);
  const auto height = static_cast<std::uint32_t>(mosaic.height);
  set_tag(tif, messages, TIFFTAG_SUBFILETYPE, "NewSubFileType", std::uint32_t{0});
  set_tag(tif, messages, TIFFTAG_IMAGEWIDTH, "ImageWidth", width);
  set_tag(tif, messages, TIFFTAG_IMAGELENGTH, "ImageLength", height);
  set_tag(tif, messages, TIFFTAG_BITSPERSAMPLE, "BitsPerSample", 16);
  set_tag(tif, messages, TIFFTAG_SAMPLESPERPIXEL, "SamplesPerPixel", 1);
  set_tag(tif, messages, TIFFTAG_COMPRESSION, "Compression", COMPRESSION_NONE);
  set_tag(tif, messages, TIFFTAG_PHOTOMETRIC, "PhotometricInterpretation", PHOTOMETRIC_CFA);
  set_tag(tif, messages, TIFFTAG_PLANARCONFIG, "PlanarConfiguration", PLANARCONFIG_CONTIG);
  set_tag(tif, messages, TIFFTAG_ORIENTATION, "Orientation", kOrientationTopLeft);
  // One strip: LibRaw reads uncompressed DNG rows one after another from the first strip
  // offset, so the data must be contiguous anyway.
  set_tag(tif, messages, TIFFTAG_ROWSPERSTRIP, "RowsPerStrip", height);

  const std::array<std::uint16_t, 2> cfa_repeat = {2, 2};
  set_tag(tif, messages, TIFFTAG_CFAREPEATPATTERNDIM, "CFARepeatPatternDim", cfa_repeat.data());
  std::array<std::uint8_t, 4> cfa{};
  const auto colors = cfa_block_colors(mosaic.cfa);
  for (std::size_t i = 0; i < cfa.size(); ++i)
    cfa[i] = static_cast<std::uint8_t>(colors[i]);
  set_tag(tif, messages, TIFFTAG_CFAPATTERN, "CFAPattern", 4, cfa.data());
  const std::array<std::uint8_t, 3> plane_colors = {kCfaRed, kCfaGreen, kCfaBlue};
  set_tag(tif, messages, TIFFTAG_CFAPLANECOLOR, "CFAPlaneColor", 3, plane_colors.data());
  set_tag(tif, messages, TIFFTAG_CFALAYOUT, "CFALayout", kCfaLayoutRectangular);

  // One black level for every photosite; libtiff 4.5 takes the RATIONAL tag as float, which
  // holds every 16-bit integer exactly.
  const std::array<std::uint16_t, 2> black_repeat = {1, 1};
  set_tag(tif, messages, TIFFTAG_BLACKLEVELREPEATDIM, "BlackLevelRepeatDim", black_repeat.data());
  const float black = static_cast<float>(mosaic.black_level_dn);
  set_tag(tif, messages, TIFFTAG_BLACKLEVEL, "BlackLevel", 1, &black);
  const std::uint32_t white = mosaic.white_level_dn;
  set_tag(tif, messages, TIFFTAG_WHITELEVEL, "WhiteLevel", 1, &white);
}

void set_camera_tags(TIFF* tif, const TiffMessages& messages, const DngMetadata& metadata,
                     std::uint64_t exif_offset) {
  set_tag(tif, messages, TIFFTAG_DNGVERSION, "DNGVersion", kDngVersion.data());
  set_tag(tif, messages, TIFFTAG_DNGBACKWARDVERSION, "DNGBackwardVersion",
          kDngBackwardVersion.data());
  set_text_tag(tif, messages, TIFFTAG_MAKE, "Make", metadata.make);
  set_text_tag(tif, messages, TIFFTAG_MODEL, "Model", metadata.model);
  const std::string unique = metadata.unique_camera_model.empty()
                                 ? metadata.make + " " + metadata.model
                                 : metadata.unique_camera_model;
  set_text_tag(tif, messages, TIFFTAG_UNIQUECAMERAMODEL, "UniqueCameraModel", unique);
  set_text_tag(tif, messages, TIFFTAG_CAMERASERIALNUMBER, "CameraSerialNumber", metadata.serial);
  set_text_tag(tif, messages, TIFFTAG_SOFTWARE, "Software", metadata.software);
  set_text_tag(tif, messages, TIFFTAG_DATETIME, "DateTime", metadata.datetime_original);

  std::array<float, 9> matrix{};
  for (std::size_t i = 0; i < matrix.size(); ++i) {
    matrix[i] = static_cast<float>(metadata.color_matrix1[i]);
  }
  set_tag(tif, messages, TIFFTAG_COLORMATRIX1, "ColorMatrix1", 9, matrix.data());
  set_tag(tif, messages, TIFFTAG_CALIBRATIONILLUMINANT1, "CalibrationIlluminant1",
          kCalibrationIlluminantD65);
  std::array<float, 3> neutral{};
  for (std::size_t i = 0; i < neutral.size(); ++i) {
    neutral[i] = static_cast<float>(metadata.as_shot_neutral[i]);
  }
  set_tag(tif, messages, TIFFTAG_ASSHOTNEUTRAL, "AsShotNeutral", 3, neutral.data());
  set_tag(tif, messages, TIFFTAG_EXIFIFD, "ExifIFD", exif_offset);
}

void write_dng_file(const std::filesystem::path& temp_path,
                    const std::filesystem::path& destination, const RawMosaic& mosaic,
                    const DngMetadata& metadata) {
  TiffMessages messages(destination);
  // "w": classic TIFF (the files are far below 4 GiB), "l": little-endian, as most cameras.
  TiffHandle tif(TIFFOpenExt(temp_path.c_str(), "wl", messages.open_options()));
  if (!tif)
    messages.fail("cannot create the DNG file");

  const std::uint64_t exif_offset = write_exif_directory(tif.get(), messages, metadata);
  set_image_tags(tif.get(), messages, mosaic);
  set_camera_tags(tif.get(), messages, metadata, exif_offset);

  // libtiff may byte-swap the buffer it is given in place, so it gets a copy.
  std::vector<std::uint16_t> strip = mosaic.dn;
  const auto bytes = static_cast<tmsize_t>(strip.size() * sizeof(std::uint16_t));
  if (TIFFWriteEncodedStrip(tif.get(), 0, strip.data(), bytes) != bytes) {
    messages.fail("cannot write the raw image data");
  }
  if (TIFFWriteDirectory(tif.get()) != 1)
    messages.fail("cannot write the DNG directory");
  if (TIFFFlush(tif.get()) != 1)
    messages.fail("cannot flush the DNG file");
  tif.reset();  // TIFFClose
  messages.check("libtiff reported a problem while writing the DNG file");
}

}  // namespace

void DngMetadata::validate() const {
  require_ascii("make", make, true);
  require_ascii("model", model, true);
  require_ascii("unique_camera_model", unique_camera_model, false);
  require_ascii("serial", serial, false);
  require_ascii("software", software, false);
  if (!is_exif_datetime(datetime_original)) {
    fail_field("datetime_original", "'YYYY:MM:DD HH:MM:SS' with a valid date and time",
               "'" + datetime_original + "'", "invalid EXIF date and time");
  }
  require_positive("exposure_time_s", exposure_time_s);
  require_positive("f_number", f_number);
  require_positive("focal_length_mm", focal_length_mm);
  if (!std::isfinite(iso) || std::lround(iso) < 1 || std::lround(iso) > 65535) {
    fail_field("iso", "1 to 65535 (EXIF ISOSpeedRatings is 16 bits)", std::to_string(iso),
               "invalid ISO speed");
  }
  for (std::size_t i = 0; i < color_matrix1.size(); ++i) {
    if (!std::isfinite(color_matrix1[i])) {
      fail_field("color_matrix1[" + std::to_string(i) + "]", "a finite number",
                 std::to_string(color_matrix1[i]), "invalid colour matrix");
    }
  }
  for (std::size_t i = 0; i < as_shot_neutral.size(); ++i) {
    const double value = as_shot_neutral[i];
    if (!std::isfinite(value) || value <= 0 || value > 1) {
      fail_field("as_shot_neutral[" + std::to_string(i) + "]", "a number in (0, 1]",
                 std::to_string(value), "invalid as-shot neutral");
    }
  }
}

void write_dng(const std::filesystem::path& path, const RawMosaic& mosaic,
               const DngMetadata& metadata) {
  try {
    mosaic.validate();
    metadata.validate();
  } catch (const Error& error) {
    rethrow_with_file(error, path);
  }
  if (mosaic.width < kMinDngSidePx || mosaic.height < kMinDngSidePx) {
    throw Error({.file = path.string(),
                 .field = "width x height",
                 .expected = "at least " + std::to_string(kMinDngSidePx) +
                             " px each way (LibRaw decodes nothing smaller)",
                 .got = std::to_string(mosaic.width) + " x " + std::to_string(mosaic.height)},
                "raw mosaic too small for a DNG");
  }
  AtomicFile file(path);
  write_dng_file(file.temp_path(), path, mosaic, metadata);
  file.commit();
}

}  // namespace rv::raw

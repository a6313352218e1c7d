#pragma once
// An image for the corner and rim detectors as 8-bit grey at the frame's own resolution:
// any format OpenCV reads, or a raw frame (.dng, .nef, .cr2, .arw, .raf, .orf) decoded by
// LibRaw in a child process with its CFA channels equalised (grey_image.cpp). A JPEG or PNG
// is first walked to its end marker (FF D9 / IEND): a cut file is refused by name as
// truncated, where libjpeg would pad it with grey and only warn. An empty Mat when OpenCV
// cannot decode the file; rv::Error naming a raw file that cannot be decoded.
#include <filesystem>
#include <opencv2/core.hpp>

namespace rv::calib::mirror {

cv::Mat read_grey_image(const std::filesystem::path& file);

}  // namespace rv::calib::mirror

#include "rv/calib/mirror/chessboard_corners.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cctype>
#include <cmath>

#include "grey_image.hpp"
#include "rv/core/error.hpp"

namespace rv::calib::mirror {

PatternSize parse_pattern_size(const std::string& text, const std::string& field) {
  const auto bad = [&] {
    return Error({.field = field,
                  .expected = "COLUMNSxROWS inner corners, e.g. 8x6, each 2..64",
                  .got = "'" + text + "'"},
                 "bad chessboard pattern");
  };
  const std::size_t x = text.find_first_of("xX");
  if (x == std::string::npos || x == 0 || x + 1 >= text.size())
    throw bad();
  const auto parse = [&](const std::string& part) {
    if (part.empty() || part.size() > 3)
      throw bad();
    for (char c : part)
      if (!std::isdigit(static_cast<unsigned char>(c)))
        throw bad();
    const int n = std::stoi(part);
    if (n < 2 || n > 64)
      throw bad();
    return n;
  };
  return {parse(text.substr(0, x)), parse(text.substr(x + 1))};
}

std::vector<BoardPoint> board_points(PatternSize pattern, double square_m) {
  if (!(square_m > 0.0) || !std::isfinite(square_m))
    throw Error(
        {.field = "square", .expected = "a finite size > 0", .got = std::to_string(square_m)},
        "bad chessboard square size");
  std::vector<BoardPoint> points;
  for (int r = 0; r < pattern.rows; ++r)
    for (int c = 0; c < pattern.columns; ++c)
      points.push_back({c * square_m, r * square_m});
  return points;
}

BoardView detect_chessboard(const std::filesystem::path& image, PatternSize pattern) {
  if (!std::filesystem::is_regular_file(image))
    throw Error({.file = image.string(), .expected = "an image file", .got = "no such file"},
                "cannot read image");
  const cv::Mat grey = read_grey_image(image);
  if (grey.empty())
    throw Error(
        {.file = image.string(), .expected = "an image OpenCV can decode", .got = "undecodable"},
        "cannot read image");
  BoardView view;
  view.name = image.string();
  view.width_px = grey.cols;
  view.height_px = grey.rows;
  const cv::Size size(pattern.columns, pattern.rows);
  std::vector<cv::Point2f> corners;
  // Sector-based detector first: it localises corners to ~0.05 px without cornerSubPix.
  if (cv::findChessboardCornersSB(grey, size, corners,
                                  cv::CALIB_CB_EXHAUSTIVE | cv::CALIB_CB_ACCURACY)) {
    view.reason = "findChessboardCornersSB";
  } else if (cv::findChessboardCorners(
                 grey, size, corners,
                 cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
    // A small window: the board's squares are only a few pixels across near the rim.
    cv::cornerSubPix(grey, corners, cv::Size(5, 5), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 100, 1e-3));
    view.reason = "findChessboardCorners + cornerSubPix";
  } else {
    view.reason =
        "no " + std::to_string(pattern.columns) + "x" + std::to_string(pattern.rows) +
        " chessboard found (findChessboardCornersSB and findChessboardCorners both failed)";
    return view;
  }
  if (corners.size() != static_cast<std::size_t>(pattern.columns * pattern.rows)) {
    view.reason = "detector returned " + std::to_string(corners.size()) + " corners";
    return view;
  }
  for (const cv::Point2f& p : corners) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      view.reason = "detector returned a non-finite corner";
      view.corners.clear();
      return view;
    }
    view.corners.push_back({p.x, p.y});
  }
  view.found = true;
  return view;
}

}  // namespace rv::calib::mirror

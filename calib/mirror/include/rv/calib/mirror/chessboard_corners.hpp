#pragma once
// Chessboard inner corners seen through a mirror, with OpenCV: cv::findChessboardCornersSB
// (Duda & Frese, "Accurate detection and localization of checkerboard corners for
// calibration", BMVC 2018), which copes with the strong curvature of a board's image in the
// mirror; if it finds nothing, the classic cv::findChessboardCorners with adaptive thresholds
// followed by cv::cornerSubPix. Every image passes or fails with a reason.
#include <filesystem>
#include <string>
#include <vector>

namespace rv::calib::mirror {

struct PatternSize {
  int columns = 8;  // inner corners along the board's x
  int rows = 6;     // inner corners along the board's y
};

// Parses "8x6" (also "8X6"): two integers ≥ 2 and ≤ 64. rv::Error naming `field` otherwise.
PatternSize parse_pattern_size(const std::string& text, const std::string& field);

struct Corner {
  double u_px = 0, v_px = 0;  // OpenCV pixel convention (pixel centres at integers)
};

struct BoardView {
  std::string name;  // the image file or another label
  int width_px = 0, height_px = 0;
  bool found = false;
  std::string reason;           // why it failed (found = false), or the detector that succeeded
  std::vector<Corner> corners;  // columns × rows, row by row, when found
};

// Reads an 8-bit image (any format OpenCV reads; colour is converted to grey) and detects the
// pattern. A file that cannot be read is an rv::Error naming it (not a failed view).
BoardView detect_chessboard(const std::filesystem::path& image, PatternSize pattern);

// The board's inner corners in its own frame (z = 0), in metres, row by row: the object
// points that go with BoardView::corners.
struct BoardPoint {
  double x_m = 0, y_m = 0;
};
std::vector<BoardPoint> board_points(PatternSize pattern, double square_m);

}  // namespace rv::calib::mirror

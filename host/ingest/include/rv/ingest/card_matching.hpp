#pragma once
// Matching the files of one camera's card to the captures that left that camera's image on
// the card. The camera clock is off UTC by an unknown, constant amount (time zone, drift,
// never set), and EXIF records whole seconds without a zone, so:
//   1. the clock offset is the one that lines up the most capture/file pairs within the
//      tolerance (the densest window of all pairwise differences; its median);
//   2. the matching is the largest order-preserving one (a camera's clock and frame counter
//      only go forward) among pairs within the tolerance of that offset, the smallest total
//      residual breaking ties (dynamic programming, O(captures × files)).
// Frames taken between captures (test shots) simply stay unmatched.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rv::ingest {

struct CaptureTime {
  std::int64_t capture_id = 0;
  double utc_s = 0;  // the capture's requested UTC, s since 1970
};

struct CardFile {
  std::string path{};
  double camera_clock_s = 0;  // EXIF DateTimeOriginal read as if UTC, s since 1970
  std::optional<std::uint32_t> image_number{};
};

struct CardMatch {
  std::int64_t capture_id = 0;
  std::size_t file = 0;        // index into the files given
  double residual_s = 0;       // camera clock − (UTC + offset)
  bool order_by_name = false;  // another file had the same second and no frame counter
};

struct CardMatching {
  std::optional<double> clock_offset_s{};  // camera clock − UTC; none without any pair
  std::size_t pairs_supporting_offset = 0;
  std::vector<CardMatch> matches{};  // by capture time
  std::vector<std::int64_t> unmatched_captures{};
  std::vector<std::size_t> unmatched_files{};
  std::vector<std::string> warnings{};  // frame counter going backwards, ...
};

// `tolerance_s` must be finite and > 0 (rv::Error otherwise). Captures and files in any order;
// files of equal camera time are ordered by frame counter, else by path.
CardMatching match_card_files(std::vector<CaptureTime> captures, const std::vector<CardFile>& files,
                              double tolerance_s);

}  // namespace rv::ingest

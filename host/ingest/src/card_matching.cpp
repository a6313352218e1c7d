#include "rv/ingest/card_matching.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "rv/core/error.hpp"

namespace rv::ingest {
namespace {

// The offset that the most pairs agree on: the window of width 2·tol over the sorted
// pairwise differences holding the most of them, and the median inside it.
std::pair<std::optional<double>, std::size_t> clock_offset(const std::vector<CaptureTime>& captures,
                                                           const std::vector<CardFile>& files,
                                                           double tol) {
  std::vector<double> d;
  for (const auto& c : captures)
    for (const auto& f : files)
      d.push_back(f.camera_clock_s - c.utc_s);
  if (d.empty())
    return {std::nullopt, 0};
  std::sort(d.begin(), d.end());
  std::size_t best_begin = 0, best_count = 0, end = 0;
  for (std::size_t begin = 0; begin < d.size(); ++begin) {
    end = std::max(end, begin);
    while (end < d.size() && d[end] - d[begin] <= 2.0 * tol)
      ++end;
    if (end - begin > best_count) {
      best_count = end - begin;
      best_begin = begin;
    }
  }
  const std::size_t mid = best_begin + best_count / 2;
  const double median = best_count % 2 == 1 ? d[mid] : 0.5 * (d[mid - 1] + d[mid]);
  return {median, best_count};
}

}  // namespace

CardMatching match_card_files(std::vector<CaptureTime> captures, const std::vector<CardFile>& files,
                              double tolerance_s) {
  if (!std::isfinite(tolerance_s) || tolerance_s <= 0.0)
    throw Error({.field = "tolerance_s",
                 .expected = "a finite number of seconds > 0",
                 .got = std::to_string(tolerance_s)},
                "bad matching tolerance");
  for (const auto& f : files)
    if (!std::isfinite(f.camera_clock_s))
      throw Error({.file = f.path, .field = "DateTimeOriginal", .expected = "a camera time"},
                  "card file without a time");
  std::sort(captures.begin(), captures.end(), [](const CaptureTime& a, const CaptureTime& b) {
    return a.utc_s < b.utc_s || (a.utc_s == b.utc_s && a.capture_id < b.capture_id);
  });
  std::vector<std::size_t> order(files.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const CardFile& x = files[a];
    const CardFile& y = files[b];
    if (x.camera_clock_s != y.camera_clock_s)
      return x.camera_clock_s < y.camera_clock_s;
    if (x.image_number && y.image_number && *x.image_number != *y.image_number)
      return *x.image_number < *y.image_number;
    return x.path < y.path;
  });

  CardMatching out;
  const auto [offset, support] = clock_offset(captures, files, tolerance_s);
  out.clock_offset_s = offset;
  out.pairs_supporting_offset = support;
  const std::size_t n = captures.size(), m = order.size();
  if (offset) {
    // best[i][j]: (matches, −residual sum) of the best order-preserving matching of the first
    // i captures and the first j files (in `order`).
    struct Cell {
      std::size_t count = 0;
      double residual = 0;
      char move = 0;  // 'c' skip capture, 'f' skip file, 'm' match
    };
    std::vector<Cell> best((n + 1) * (m + 1));
    const auto at = [&](std::size_t i, std::size_t j) -> Cell& { return best[i * (m + 1) + j]; };
    const auto better = [](const Cell& a, const Cell& b) {
      return a.count > b.count || (a.count == b.count && a.residual < b.residual);
    };
    for (std::size_t i = 0; i <= n; ++i)
      for (std::size_t j = 0; j <= m; ++j) {
        if (i == 0 && j == 0)
          continue;
        Cell cell{.count = 0, .residual = std::numeric_limits<double>::infinity(), .move = 0};
        if (i > 0) {
          Cell c = at(i - 1, j);
          c.move = 'c';
          if (better(c, cell))
            cell = c;
        }
        if (j > 0) {
          Cell c = at(i, j - 1);
          c.move = 'f';
          if (better(c, cell))
            cell = c;
        }
        if (i > 0 && j > 0) {
          const double r = files[order[j - 1]].camera_clock_s - (captures[i - 1].utc_s + *offset);
          if (std::abs(r) <= tolerance_s) {
            Cell c = at(i - 1, j - 1);
            c.count += 1;
            c.residual += std::abs(r);
            c.move = 'm';
            if (better(c, cell))
              cell = c;
          }
        }
        at(i, j) = cell;
      }
    std::vector<bool> capture_used(n, false), file_used(m, false);
    for (std::size_t i = n, j = m; i > 0 || j > 0;) {
      const char move = at(i, j).move;
      if (move == 'm') {
        const CardFile& f = files[order[j - 1]];
        out.matches.push_back({.capture_id = captures[i - 1].capture_id,
                               .file = order[j - 1],
                               .residual_s = f.camera_clock_s - (captures[i - 1].utc_s + *offset)});
        capture_used[i - 1] = true;
        file_used[j - 1] = true;
        --i;
        --j;
      } else if (move == 'c') {
        --i;
      } else {
        --j;
      }
    }
    std::reverse(out.matches.begin(), out.matches.end());
    for (std::size_t i = 0; i < n; ++i)
      if (!capture_used[i])
        out.unmatched_captures.push_back(captures[i].capture_id);
    for (std::size_t j = 0; j < m; ++j)
      if (!file_used[j])
        out.unmatched_files.push_back(order[j]);
  } else {
    for (const auto& c : captures)
      out.unmatched_captures.push_back(c.capture_id);
    for (std::size_t j = 0; j < m; ++j)
      out.unmatched_files.push_back(order[j]);
  }
  // Same second, no frame counter to order them: the order rests on the file names.
  for (CardMatch& match : out.matches) {
    const CardFile& f = files[match.file];
    for (std::size_t k = 0; k < files.size(); ++k)
      if (k != match.file && files[k].camera_clock_s == f.camera_clock_s &&
          !(f.image_number && files[k].image_number))
        match.order_by_name = true;
  }
  // A frame counter that goes backwards along the matching: a different body, or a reset.
  for (std::size_t k = 1; k < out.matches.size(); ++k) {
    const auto& a = files[out.matches[k - 1].file].image_number;
    const auto& b = files[out.matches[k].file].image_number;
    if (a && b && *b <= *a)
      out.warnings.push_back("frame counter goes from " + std::to_string(*a) + " to " +
                             std::to_string(*b) + " at capture " +
                             std::to_string(out.matches[k].capture_id) +
                             " (counter reset, or a different camera body)");
  }
  if (out.matches.size() == 1 && support == 1)
    out.warnings.push_back("the clock offset rests on a single capture/file pair: unverified");
  return out;
}

}  // namespace rv::ingest

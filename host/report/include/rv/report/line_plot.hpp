#pragma once
// Line plots as PNG files, for run reports (error against run time, error against grid step,
// cost per iteration). Deliberately small: a title, two axes (each linear or log10), ticks
// with numeric labels, a legend, one colour per series, circle markers, optional per-point
// labels. Points that cannot be drawn (not finite, or non-positive on a log axis) are skipped
// and counted, and the count is printed on the plot itself, so nothing is dropped silently.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace rv::report {

// The structs below give every member a default so that designated initializers may leave
// any of them out (GCC 12 warns about omitted members that have none).
struct Series {
  std::string name{};       // legend text
  std::vector<double> x{};  // same length as y
  std::vector<double> y{};
  // Optional text drawn beside each point (empty, or one entry per point; "" draws nothing).
  std::vector<std::string> point_labels{};
};

struct PlotSpec {
  std::string title{}, x_label{}, y_label{};
  bool log_x = false, log_y = false;
  int width_px = 900, height_px = 600;  // each at least 240 x 180 and at most 8192
};

struct PlotStats {
  std::size_t points_drawn = 0;
  std::size_t points_skipped = 0;  // not finite, or <= 0 on a log axis
};

struct EncodedPlot {
  std::vector<unsigned char> png{};  // the PNG file's bytes
  PlotStats stats;
};

// Draws the plot and encodes it as PNG in memory. `plot_name` (a path or a title) names the
// plot in errors. Throws rv::Error if the spec is invalid, a series' x, y and point_labels
// lengths disagree, or no point at all is drawable.
EncodedPlot encode_line_plot_png(const PlotSpec& spec, const std::vector<Series>& series,
                                 std::string_view plot_name);

// encode_line_plot_png, then writes the file atomically (rv::AtomicFile): on any error the
// destination is untouched and no temporary is left behind.
PlotStats write_line_plot_png(const std::filesystem::path& path, const PlotSpec& spec,
                              const std::vector<Series>& series);

// The plot's text in the ASCII that OpenCV's Hershey fonts draw: the symbols our labels use
// spelt out (σ → sigma, ² → ^2, ± → +/-, …), any other non-ASCII character as '?'.
std::string plot_text(std::string_view utf8);

}  // namespace rv::report

#include "rv/report/line_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <tuple>
#include <utility>

#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"

namespace rv::report {
namespace {

constexpr int kMinWidthPx = 240;
constexpr int kMinHeightPx = 180;
constexpr int kMaxSidePx = 8192;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr int kShift = 4;  // sub-pixel bits for anti-aliased lines and circles
constexpr double kSubPixel = 16.0;

const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kGrid(225, 225, 225);
const cv::Scalar kMinorGrid(242, 242, 242);
const cv::Scalar kNote(30, 30, 170);

// The "tab10" palette (BGR): ten colours that stay distinct for most colour-blind readers.
const std::array<cv::Scalar, 10> kPalette = {cv::Scalar(180, 119, 31),  cv::Scalar(14, 127, 255),
                                             cv::Scalar(44, 160, 44),   cv::Scalar(40, 39, 214),
                                             cv::Scalar(189, 103, 148), cv::Scalar(75, 86, 140),
                                             cv::Scalar(194, 119, 227), cv::Scalar(127, 127, 127),
                                             cv::Scalar(34, 189, 188),  cv::Scalar(207, 190, 23)};

// ErrorContext built in full: GCC 12 warns about designated initializers that leave out
// its members, which have no defaults.
ErrorContext context(std::string_view plot, std::string field = {}, std::string expected = {},
                     std::string got = {}) {
  ErrorContext c;
  c.file = plot;
  c.field = std::move(field);
  c.expected = std::move(expected);
  c.got = std::move(got);
  return c;
}

bool drawable(double v, bool log_axis) {
  return std::isfinite(v) && (!log_axis || v > 0.0);
}
double to_axis(double v, bool log_axis) {
  return log_axis ? std::log10(v) : v;
}

struct Tick {
  double at;  // in axis units (log10 of the value on a log axis)
  std::string label;
};

// One axis in axis units: [lo, hi] is what the plot area spans.
struct Axis {
  double lo = 0.0, hi = 1.0;
  bool log = false;
  std::vector<Tick> major;
  std::vector<double> minor;  // unlabelled ticks (2..9 per decade on a log axis)
};

std::string format_linear(double v, double step) {
  if (std::abs(v) < step * 1e-9)
    v = 0.0;  // avoid "-0" and "5.55e-17"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string format_decade(int k) {
  static const std::array<const char*, 6> plain = {"0.01", "0.1", "1", "10", "100", "1000"};
  if (k >= -2 && k <= 3)
    return plain[static_cast<std::size_t>(k + 2)];
  return "1e" + std::to_string(k);
}

// Chooses the span and ticks for data covering [tmin, tmax] (axis units).
Axis make_axis(double tmin, double tmax, bool log_axis) {
  Axis axis;
  axis.log = log_axis;
  if (log_axis) {
    // Whole decades, so that every decade boundary inside the data gets a label.
    double lo = std::floor(tmin), hi = std::ceil(tmax);
    if (hi - lo < 1.0) {
      lo -= 1.0;
      hi += 1.0;
    }
    const int first = static_cast<int>(lo), last = static_cast<int>(hi);
    const int every = std::max(1, (last - first + 9) / 10);  // at most ~10 labels
    for (int k = first; k <= last; ++k) {
      if ((k - first) % every == 0)
        axis.major.push_back({static_cast<double>(k), format_decade(k)});
      if (every == 1 && k < last && last - first <= 8) {
        for (int m = 2; m <= 9; ++m)
          axis.minor.push_back(k + std::log10(static_cast<double>(m)));
      }
    }
    const double pad = 0.03 * (hi - lo);
    axis.lo = lo - pad;
    axis.hi = hi + pad;
    return axis;
  }
  // A span below ~1e-12 of the values cannot be divided into distinct labelled ticks: treat
  // it as constant data and show +-10 % around it.
  if (tmax - tmin <= 1e-12 * std::max(std::abs(tmin), std::abs(tmax))) {
    const double centre = 0.5 * (tmin + tmax);
    const double half = centre == 0.0 ? 1.0 : std::abs(centre) * 0.1;
    tmin = centre - half;
    tmax = centre + half;
  }
  const double pad = 0.05 * (tmax - tmin);
  axis.lo = tmin - pad;
  axis.hi = tmax + pad;
  // A "nice" step of 1, 2 or 5 times a power of ten giving about six intervals.
  const double raw = (axis.hi - axis.lo) / 6.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / magnitude;
  const double step = (norm < 1.5 ? 1.0 : norm < 3.0 ? 2.0 : norm < 7.0 ? 5.0 : 10.0) * magnitude;
  const double first = std::ceil(axis.lo / step);
  for (int i = 0; i <= 20 && (first + i) * step <= axis.hi; ++i) {
    axis.major.push_back({(first + i) * step, format_linear((first + i) * step, step)});
  }
  return axis;
}

cv::Size text_size(const std::string& text, double scale, int thickness, int* baseline = nullptr) {
  int base = 0;
  const cv::Size size = cv::getTextSize(plot_text(text), kFont, scale, thickness, &base);
  if (baseline)
    *baseline = base;
  return size;
}

// Text with its top-left corner at `top_left` (putText anchors at the baseline).
void put_text(cv::Mat& img, const std::string& text, cv::Point top_left, double scale,
              const cv::Scalar& colour, int thickness = 1) {
  const cv::Size size = text_size(text, scale, thickness);
  cv::putText(img, plot_text(text), top_left + cv::Point(0, size.height), kFont, scale, colour,
              thickness, cv::LINE_AA);
}

// Text turned 90 degrees anticlockwise, centred on `centre` (the y-axis label).
void put_vertical_text(cv::Mat& img, const std::string& text, cv::Point centre, double scale) {
  int baseline = 0;
  const cv::Size size = text_size(text, scale, 1, &baseline);
  cv::Mat strip(size.height + baseline + 4, size.width + 4, CV_8UC3, kWhite);
  put_text(strip, text, {2, 2}, scale, kBlack);
  cv::rotate(strip, strip, cv::ROTATE_90_COUNTERCLOCKWISE);
  cv::Rect where(centre.x - strip.cols / 2, centre.y - strip.rows / 2, strip.cols, strip.rows);
  const cv::Rect clipped = where & cv::Rect(0, 0, img.cols, img.rows);
  if (clipped.area() == 0)
    return;
  strip(cv::Rect(clipped.x - where.x, clipped.y - where.y, clipped.width, clipped.height))
      .copyTo(img(clipped));
}

cv::Point sub_pixel(double x, double y) {
  return {static_cast<int>(std::lround(x * kSubPixel)),
          static_cast<int>(std::lround(y * kSubPixel))};
}

void validate(const PlotSpec& spec, const std::vector<Series>& series, std::string_view name) {
  if (spec.width_px < kMinWidthPx || spec.height_px < kMinHeightPx || spec.width_px > kMaxSidePx ||
      spec.height_px > kMaxSidePx) {
    throw Error(
        context(name, "width_px x height_px",
                "at least " + std::to_string(kMinWidthPx) + " x " + std::to_string(kMinHeightPx) +
                    " and at most " + std::to_string(kMaxSidePx) + " per side",
                std::to_string(spec.width_px) + " x " + std::to_string(spec.height_px)),
        "plot '" + spec.title + "' has an unusable size");
  }
  for (std::size_t i = 0; i < series.size(); ++i) {
    const Series& s = series[i];
    const std::string field = "series[" + std::to_string(i) + "] '" + s.name + "'";
    if (s.x.size() != s.y.size()) {
      throw Error(
          context(name, field, "as many x as y values",
                  std::to_string(s.x.size()) + " x and " + std::to_string(s.y.size()) + " y"),
          "plot '" + spec.title + "' has a malformed series");
    }
    if (!s.point_labels.empty() && s.point_labels.size() != s.x.size()) {
      throw Error(context(name, field, "no point labels or one per point",
                          std::to_string(s.point_labels.size()) + " labels for " +
                              std::to_string(s.x.size()) + " points"),
                  "plot '" + spec.title + "' has a malformed series");
    }
  }
}

// Where things go on the image. Fonts and spacing grow with the image so that large plots
// stay legible.
struct Layout {
  Axis ax, ay;
  cv::Rect area;  // the plot area inside the frame, in image pixels
  double scale = 1.0, tick_font = 0.45, label_font = 0.55, legend_font = 0.5, title_font = 0.7;
  int title_weight = 2, pad = 10, tick_len = 6, tick_h = 0, label_h = 0, line_px = 2;
  double marker_px = 4.0;

  // Axis units to pixels relative to the plot area's top-left corner.
  double x_px(double t) const { return (t - ax.lo) / (ax.hi - ax.lo) * area.width; }
  double y_px(double t) const { return (ay.hi - t) / (ay.hi - ay.lo) * area.height; }
};

struct DataRange {
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  std::size_t total = 0;
};

DataRange data_range(const PlotSpec& spec, const std::vector<Series>& series, PlotStats& stats,
                     std::string_view name) {
  DataRange r;
  for (const Series& s : series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      ++r.total;
      if (!drawable(s.x[i], spec.log_x) || !drawable(s.y[i], spec.log_y)) {
        ++stats.points_skipped;
        continue;
      }
      ++stats.points_drawn;
      const double tx = to_axis(s.x[i], spec.log_x), ty = to_axis(s.y[i], spec.log_y);
      r.xmin = std::min(r.xmin, tx), r.xmax = std::max(r.xmax, tx);
      r.ymin = std::min(r.ymin, ty), r.ymax = std::max(r.ymax, ty);
    }
  }
  if (stats.points_drawn == 0) {
    throw Error(context(name), "plot '" + spec.title +
                                   "' has no drawable point: " + std::to_string(r.total) +
                                   " point(s), all not finite or <= 0 on a log axis");
  }
  for (const auto& [lo, hi, axis_name] :
       {std::tuple(r.xmin, r.xmax, "x"), std::tuple(r.ymin, r.ymax, "y")}) {
    if (!std::isfinite(0.5 * hi - 0.5 * lo) || !std::isfinite((hi - lo) * 1.2)) {
      throw Error(context(name, "", "a log axis for data this wide"),
                  "plot '" + spec.title + "': the " + axis_name + " data span " +
                      format_linear(lo, 1.0) + " to " + format_linear(hi, 1.0) +
                      ", too wide for a linear axis");
    }
  }
  return r;
}

int px_round(double v) {
  return static_cast<int>(std::lround(v));
}

Layout make_layout(const PlotSpec& spec, const DataRange& range, bool note, std::string_view name) {
  Layout l;
  l.ax = make_axis(range.xmin, range.xmax, spec.log_x);
  l.ay = make_axis(range.ymin, range.ymax, spec.log_y);
  const double s = std::clamp(std::min(spec.width_px / 900.0, spec.height_px / 600.0), 0.6, 2.5);
  l.scale = s;
  l.tick_font = 0.45 * s, l.label_font = 0.55 * s, l.legend_font = 0.5 * s, l.title_font = 0.7 * s;
  l.title_weight = s >= 0.9 ? 2 : 1;  // bold Hershey text smears when small
  l.pad = px_round(10 * s);
  l.tick_len = px_round(6 * s);
  l.line_px = std::max(1, px_round(2 * s));
  l.marker_px = 4.0 * s;
  while (l.title_font > 0.35 &&
         text_size(spec.title, l.title_font, l.title_weight).width > spec.width_px - 2 * l.pad)
    l.title_font *= 0.9;
  l.tick_h = text_size("0", l.tick_font, 1).height;
  l.label_h = text_size("Xg", l.label_font, 1).height;
  int y_tick_w = 0;
  for (const Tick& t : l.ay.major)
    y_tick_w = std::max(y_tick_w, text_size(t.label, l.tick_font, 1).width);

  const int pad = l.pad;
  const int top =
      pad +
      (spec.title.empty() ? 0 : text_size("Xg", l.title_font, l.title_weight).height + 2 * pad);
  const int left =
      pad + (spec.y_label.empty() ? 0 : l.label_h + 2 * pad) + y_tick_w + l.tick_len + pad;
  const int bottom = l.tick_len + pad + l.tick_h +
                     (spec.x_label.empty() ? 0 : 2 * pad + l.label_h) +
                     (note ? l.tick_h + pad : 0) + pad;
  // Room for half of the last x tick label, which is centred on the frame's right edge.
  const int right =
      2 * pad +
      text_size(l.ax.major.empty() ? "" : l.ax.major.back().label, l.tick_font, 1).width / 2;
  l.area = cv::Rect(left, top, spec.width_px - left - right, spec.height_px - top - bottom);
  if (l.area.width < 40 || l.area.height < 40) {
    throw Error(context(name, "", "a larger image or shorter labels"),
                "plot '" + spec.title + "' leaves no room for the plot area");
  }
  return l;
}

// Grid, frame, ticks and tick labels.
void draw_axes(cv::Mat& img, const Layout& l) {
  const cv::Rect& a = l.area;
  for (double t : l.ax.minor) {
    const int x = a.x + px_round(l.x_px(t));
    cv::line(img, {x, a.y}, {x, a.br().y}, kMinorGrid, 1);
  }
  for (double t : l.ay.minor) {
    const int y = a.y + px_round(l.y_px(t));
    cv::line(img, {a.x, y}, {a.br().x, y}, kMinorGrid, 1);
  }
  for (const Tick& t : l.ax.major) {
    const int x = a.x + px_round(l.x_px(t.at));
    cv::line(img, {x, a.y}, {x, a.br().y}, kGrid, 1);
    cv::line(img, {x, a.br().y}, {x, a.br().y + l.tick_len}, kBlack, 1);
    const int w = text_size(t.label, l.tick_font, 1).width;
    put_text(img, t.label, {x - w / 2, a.br().y + l.tick_len + l.pad / 2}, l.tick_font, kBlack);
  }
  for (const Tick& t : l.ay.major) {
    const int y = a.y + px_round(l.y_px(t.at));
    cv::line(img, {a.x, y}, {a.br().x, y}, kGrid, 1);
    cv::line(img, {a.x - l.tick_len, y}, {a.x, y}, kBlack, 1);
    const int w = text_size(t.label, l.tick_font, 1).width;
    put_text(img, t.label, {a.x - l.tick_len - l.pad / 2 - w, y - l.tick_h / 2}, l.tick_font,
             kBlack);
  }
  cv::rectangle(img, a, kBlack, 1);
}

// Title, axis labels and the note about skipped points.
void draw_labels(cv::Mat& img, const Layout& l, const PlotSpec& spec, const PlotStats& stats,
                 std::size_t total) {
  const cv::Rect& a = l.area;
  if (!spec.title.empty()) {
    const int w = text_size(spec.title, l.title_font, l.title_weight).width;
    put_text(img, spec.title, {(spec.width_px - w) / 2, l.pad}, l.title_font, kBlack,
             l.title_weight);
  }
  if (!spec.x_label.empty()) {
    const int w = text_size(spec.x_label, l.label_font, 1).width;
    put_text(img, spec.x_label,
             {a.x + (a.width - w) / 2, a.br().y + l.tick_len + l.pad + l.tick_h + 2 * l.pad},
             l.label_font, kBlack);
  }
  if (!spec.y_label.empty()) {
    put_vertical_text(img, spec.y_label, {l.pad + l.label_h / 2 + l.pad / 2, a.y + a.height / 2},
                      l.label_font);
  }
  if (stats.points_skipped > 0) {
    const std::string note = std::to_string(stats.points_skipped) + " of " + std::to_string(total) +
                             " points not drawn (not finite, or <= 0 on a log axis)";
    put_text(img, note, {l.pad, spec.height_px - l.pad - l.tick_h}, l.tick_font, kNote);
  }
}

// Lines between consecutive drawable points (a skipped point breaks the line), circle markers
// and optional point labels, drawn into `plot` (the plot area), which clips them.
void draw_series(cv::Mat& plot, const Layout& l, const PlotSpec& spec,
                 const std::vector<Series>& series) {
  const int marker = px_round(l.marker_px * kSubPixel);
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Series& ser = series[k];
    const cv::Scalar& colour = kPalette[k % kPalette.size()];
    bool have_previous = false;
    cv::Point previous;
    for (std::size_t i = 0; i < ser.x.size(); ++i) {
      if (!drawable(ser.x[i], spec.log_x) || !drawable(ser.y[i], spec.log_y)) {
        have_previous = false;
        continue;
      }
      const double x = l.x_px(to_axis(ser.x[i], spec.log_x));
      const double y = l.y_px(to_axis(ser.y[i], spec.log_y));
      const cv::Point p = sub_pixel(x, y);
      if (have_previous)
        cv::line(plot, previous, p, colour, l.line_px, cv::LINE_AA, kShift);
      cv::circle(plot, p, marker, colour, cv::FILLED, cv::LINE_AA, kShift);
      previous = p;
      have_previous = true;
      if (ser.point_labels.empty() || ser.point_labels[i].empty())
        continue;
      // Above right of the point; left of it near the right edge, below it near the top.
      const std::string& label = ser.point_labels[i];
      const cv::Size size = text_size(label, l.tick_font, 1);
      const double gap = l.marker_px + 3.0;
      int lx = px_round(x + gap);
      if (lx + size.width > plot.cols)
        lx = px_round(x - gap) - size.width;
      int ly = px_round(y - gap) - size.height;
      if (ly < 0)
        ly = px_round(y + gap);
      put_text(plot, label, {lx, ly}, l.tick_font, colour * 0.75);
    }
  }
}

// The legend, in whichever corner of the plot area covers the fewest drawn points.
void draw_legend(cv::Mat& plot, const Layout& l, const PlotSpec& spec,
                 const std::vector<Series>& series) {
  int text_w = 0, rows = 0;
  for (const Series& ser : series) {
    if (ser.name.empty())
      continue;
    text_w = std::max(text_w, text_size(ser.name, l.legend_font, 1).width);
    ++rows;
  }
  if (rows == 0)
    return;
  const int pad = l.pad;
  const int row_h = text_size("Xg", l.legend_font, 1).height + pad;
  const int swatch = px_round(24 * l.scale);
  const cv::Size box(std::min(plot.cols - 2 * pad, swatch + 3 * pad / 2 + text_w + pad),
                     rows * row_h + pad);
  const std::array<cv::Point, 4> corners = {
      cv::Point(plot.cols - pad - box.width, pad), cv::Point(pad, pad),
      cv::Point(plot.cols - pad - box.width, plot.rows - pad - box.height),
      cv::Point(pad, plot.rows - pad - box.height)};
  std::size_t best = 0, best_count = SIZE_MAX;
  for (std::size_t c = 0; c < corners.size(); ++c) {
    const cv::Rect r(corners[c], box);
    std::size_t count = 0;
    for (const Series& ser : series)
      for (std::size_t i = 0; i < ser.x.size(); ++i)
        if (drawable(ser.x[i], spec.log_x) && drawable(ser.y[i], spec.log_y) &&
            r.contains({px_round(l.x_px(to_axis(ser.x[i], spec.log_x))),
                        px_round(l.y_px(to_axis(ser.y[i], spec.log_y)))}))
          ++count;
    if (count < best_count)
      best = c, best_count = count;
  }
  const cv::Rect r(corners[best], box);
  cv::rectangle(plot, r, kWhite, cv::FILLED);
  cv::rectangle(plot, r, cv::Scalar(160, 160, 160), 1);
  int row = 0;
  for (std::size_t k = 0; k < series.size(); ++k) {
    if (series[k].name.empty())
      continue;
    const cv::Scalar& colour = kPalette[k % kPalette.size()];
    const int cy = r.y + pad / 2 + row++ * row_h + row_h / 2;
    const int x0 = r.x + pad / 2;
    cv::line(plot, {x0, cy}, {x0 + swatch, cy}, colour, l.line_px, cv::LINE_AA);
    cv::circle(plot, {x0 + swatch / 2, cy}, px_round(l.marker_px), colour, cv::FILLED, cv::LINE_AA);
    const cv::Size size = text_size(series[k].name, l.legend_font, 1);
    put_text(plot, series[k].name, {x0 + swatch + pad, cy - size.height / 2}, l.legend_font,
             kBlack);
  }
}

cv::Mat draw(const PlotSpec& spec, const std::vector<Series>& series, PlotStats& stats,
             std::string_view name) {
  const DataRange range = data_range(spec, series, stats, name);
  const Layout layout = make_layout(spec, range, stats.points_skipped > 0, name);
  cv::Mat img(spec.height_px, spec.width_px, CV_8UC3, kWhite);
  draw_axes(img, layout);
  draw_labels(img, layout, spec, stats, range.total);
  cv::Mat plot = img(layout.area);
  draw_series(plot, layout, spec, series);
  draw_legend(plot, layout, spec, series);
  return img;
}

}  // namespace

EncodedPlot encode_line_plot_png(const PlotSpec& spec, const std::vector<Series>& series,
                                 std::string_view plot_name) {
  validate(spec, series, plot_name);
  EncodedPlot out;
  try {
    const cv::Mat img = draw(spec, series, out.stats, plot_name);
    if (!cv::imencode(".png", img, out.png)) {
      throw Error(context(plot_name), "cannot encode plot '" + spec.title + "' as PNG");
    }
  } catch (const cv::Exception& e) {
    throw Error(context(plot_name), "cannot draw plot '" + spec.title + "': OpenCV: " + e.what());
  }
  return out;
}

std::string plot_text(std::string_view utf8) {
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 14> kSpelt{
      {{"σ", "sigma"},
       {"μ", "mu"},
       {"Σ", "sum "},
       {"Δ", "d"},
       {"²", "^2"},
       {"³", "^3"},
       {"±", "+/-"},
       {"×", "x"},
       {"·", "*"},
       {"−", "-"},
       {"–", "-"},
       {"—", "-"},
       {"°", " deg"},
       {"≈", "~"}}};
  std::string out;
  out.reserve(utf8.size());
  for (std::size_t i = 0; i < utf8.size();) {
    const auto byte = static_cast<unsigned char>(utf8[i]);
    if (byte < 0x80) {
      out += utf8[i++];
      continue;
    }
    const auto spelt = std::find_if(kSpelt.begin(), kSpelt.end(), [&](const auto& s) {
      return utf8.substr(i).starts_with(s.first);
    });
    if (spelt != kSpelt.end()) {
      out += spelt->second;
      i += spelt->first.size();
      continue;
    }
    // One '?' per character: skip the continuation bytes of the sequence.
    out += '?';
    ++i;
    while (i < utf8.size() && (static_cast<unsigned char>(utf8[i]) & 0xC0) == 0x80)
      ++i;
  }
  return out;
}

PlotStats write_line_plot_png(const std::filesystem::path& path, const PlotSpec& spec,
                              const std::vector<Series>& series) {
  const EncodedPlot plot = encode_line_plot_png(spec, series, path.string());
  write_file_atomically(
      path, std::string_view(reinterpret_cast<const char*>(plot.png.data()), plot.png.size()));
  return plot.stats;
}

}  // namespace rv::report

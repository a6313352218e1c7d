#include "rv/calib/sphere_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/image/preview_io.hpp"
#include "rv/report/convergence_report.hpp"
#include "rv/report/line_plot.hpp"

namespace rv::calib {
namespace {

namespace fs = std::filesystem;

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos)
    return s;
  std::string out = "\"";
  for (const char ch : s)
    out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

void row(std::string& csv, const std::string& name, const Estimate& e) {
  csv += csv_text(name) + ",";
  if (e.value)
    csv +=
        num(*e.value) + "," + num(e.sigma) + "," + num(e.sigma_model) + "," + num(e.sigma_cluster);
  else
    csv += ",,,";
  csv += "," + csv_text(e.note) + "\n";
}

}  // namespace

std::string parameter_table_csv(const SphereFitResult& r) {
  std::string csv = "name,value,sigma,sigma_model,sigma_cluster,note\n";
  const char* vn[5] = {"centre_x_px", "centre_y_px", "k2", "k4", "k6"};
  for (const ChannelCalibration& c : r.channels) {
    row(csv, c.channel + ".responsivity_dn_per_s_per_w_m2_sr_nm", c.responsivity);
    row(csv, c.channel + ".black_level_dn", c.black_level_dn);
    row(csv, c.channel + ".dark_current_dn_per_s", c.dark_current_dn_per_s);
    row(csv, c.channel + ".nonlinearity", c.nonlinearity);
    for (std::size_t i = 0; i < 5; ++i)
      row(csv, c.channel + ".vignetting." + vn[i], c.vignetting_estimates[i]);
  }
  for (const ShutterSpeed& s : r.shutter)
    row(csv, "shutter_ratio@" + num(s.nominal_s) + "s", s.ratio);
  return csv;
}

std::vector<fs::path> write_sphere_report(const SphereFitResult& r, const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir))
    throw Error({.file = dir.string(), .field = "report_dir", .expected = "a directory"},
                "cannot create report directory");
  std::vector<fs::path> written;

  // Residual map: one photosite-sized pixel per frame photosite (blocks drawn block_px wide).
  double max_abs = 0.0;
  for (const auto& m : r.residual_map_rel)
    for (const double v : m)
      max_abs = std::max(max_abs, std::abs(v));
  const double scale = max_abs > 0.0 ? max_abs : 1.0;
  const std::size_t bw = std::max<std::size_t>(1, r.blocks_x),
                    bh = std::max<std::size_t>(1, r.blocks_y);
  const std::size_t px = std::max<std::size_t>(1, std::min<std::size_t>(r.block_px, 2048 / bw));
  image::RadianceImage map(bw * px, bh * px,
                           {image::BandInfo{.name = "R", .unit = "1", .centre_nm = {}},
                            image::BandInfo{.name = "G", .unit = "1", .centre_nm = {}},
                            image::BandInfo{.name = "B", .unit = "1", .centre_nm = {}}});
  std::string map_csv = "channel,block_x,block_y,x_px,y_px,frames,residual_rel\n";
  for (std::size_t c = 0; c < kRadiometricChannels; ++c) {
    if (r.residual_map_rel[c].size() != r.blocks_x * r.blocks_y)
      continue;
    for (std::size_t by = 0; by < r.blocks_y; ++by)
      for (std::size_t bx = 0; bx < r.blocks_x; ++bx) {
        const std::size_t b = by * r.blocks_x + bx;
        const double v = r.residual_map_rel[c][b];
        map_csv += r.channels[c].channel + "," + std::to_string(bx) + "," + std::to_string(by) +
                   "," + num((static_cast<double>(bx) + 0.5) * static_cast<double>(r.block_px)) +
                   "," + num((static_cast<double>(by) + 0.5) * static_cast<double>(r.block_px)) +
                   "," + std::to_string(r.residual_map_frames[c][b]) + "," + num(v) + "\n";
        const auto shown = static_cast<float>(0.5 + 0.5 * v / scale);
        for (std::size_t y = by * px; y < (by + 1) * px; ++y)
          for (std::size_t x = bx * px; x < (bx + 1) * px; ++x)
            map.plane(c)[map.index(x, y)] = shown;
      }
  }
  const fs::path map_png = dir / "sphere-residual-map.png";
  image::write_preview(
      map_png, map,
      {.bands = {"R", "G", "B"}, .exposure = 1.0, .encoding = image::PreviewEncoding::linear});
  written.push_back(map_png);
  write_file_atomically(dir / "sphere-residual-map.csv", map_csv);
  written.push_back(dir / "sphere-residual-map.csv");

  // Cost against time (the convergence report) and against iteration.
  report::ConvergenceReport cost{.tool = "rview calib sphere",
                                 .error_measure = "Ceres cost (½ Σ robust residual²)",
                                 .parameter_name = "iteration",
                                 .points = {},
                                 .extra = nlohmann::json::object()};
  report::Series by_iteration{.name = "cost", .x = {}, .y = {}, .point_labels = {}};
  for (const FitIteration& it : r.trace) {
    cost.points.push_back({.setting = "iteration " + std::to_string(it.iteration),
                           .parameter = static_cast<double>(it.iteration),
                           .error = it.cost,
                           .run_time_s = it.time_s});
    by_iteration.x.push_back(static_cast<double>(it.iteration));
    by_iteration.y.push_back(it.cost);
  }
  cost.extra = {{"reduced_chi_square", r.reduced_chi_square},
                {"residuals", r.residuals},
                {"parameters", r.parameters},
                {"fit_time_s", r.fit_time_s},
                {"solver_message", r.solver_message}};
  const report::ReportFiles files = report::write_convergence_report(cost, dir / "sphere-fit-cost");
  written.insert(written.end(), {files.json, files.csv, files.png});
  report::write_line_plot_png(dir / "sphere-fit-iterations.png",
                              {.title = "Sphere fit: cost against iteration",
                               .x_label = "iteration",
                               .y_label = "cost",
                               .log_x = false,
                               .log_y = true,
                               .width_px = 900,
                               .height_px = 600},
                              {by_iteration});
  written.push_back(dir / "sphere-fit-iterations.png");
  write_file_atomically(dir / "sphere-parameters.csv", parameter_table_csv(r));
  written.push_back(dir / "sphere-parameters.csv");

  std::string html =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Sphere calibration "
      "report</title></head><body>\n"
      "<h1>Sphere calibration report</h1>\n<p>Reduced chi-square " +
      num(r.reduced_chi_square) + ", " + std::to_string(r.residuals) + " residuals, " +
      std::to_string(r.parameters) + " parameters, fit " + num(r.fit_time_s) + " s. " +
      r.solver_message +
      "</p>\n<h2>Parameters</h2>\n<table border=\"1\">\n"
      "<tr><th>parameter</th><th>value</th><th>σ</th><th>note</th></tr>\n";
  for (const ChannelCalibration& c : r.channels)
    html += "<tr><td>" + c.channel + ".responsivity</td><td>" +
            (c.responsivity.value ? num(*c.responsivity.value) : "—") + "</td><td>" +
            num(c.responsivity.sigma) + "</td><td>DN s⁻¹ per W m⁻² sr⁻¹ nm⁻¹</td></tr>\n";
  for (const ShutterSpeed& s : r.shutter)
    html += "<tr><td>shutter " + num(s.nominal_s) + " s</td><td>" +
            (s.ratio.value ? num(*s.ratio.value) : "—") + "</td><td>" + num(s.ratio.sigma) +
            "</td><td>" + s.ratio.note + "</td></tr>\n";
  html +=
      "</table>\n<p>Every parameter: <a "
      "href=\"sphere-parameters.csv\">sphere-parameters.csv</a>.</p>\n";
  if (!r.unidentifiable.empty()) {
    html += "<h2>Unidentifiable</h2><ul>\n";
    for (const std::string& u : r.unidentifiable)
      html += "<li>" + u + "</li>\n";
    html += "</ul>\n";
  }
  html +=
      "<h2>Residual map</h2>\n<p>Mean relative residual (data − model)/model per block over the "
      "lit frames; "
      "red, green, blue = the r, g, b colours; mid-grey = 0, black/full = ∓" +
      num(max_abs) +
      ". Data: <a href=\"sphere-residual-map.csv\">sphere-residual-map.csv</a>.</p>\n"
      "<img src=\"sphere-residual-map.png\" alt=\"residual map\">\n"
      "<h2>Convergence</h2>\n<img src=\"sphere-fit-iterations.png\" alt=\"cost against "
      "iteration\">\n"
      "<img src=\"sphere-fit-cost.png\" alt=\"cost against time\">\n"
      "<p><a href=\"sphere-fit-cost.json\">JSON</a>, <a "
      "href=\"sphere-fit-cost.csv\">CSV</a>.</p>\n</body></html>\n";
  write_file_atomically(dir / "index.html", html);
  written.push_back(dir / "index.html");
  return written;
}

}  // namespace rv::calib

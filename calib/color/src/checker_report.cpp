#include "rv/calib/checker_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <spdlog/fmt/fmt.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/report/line_plot.hpp"

namespace rv::calib {
namespace {

void write_png(const std::filesystem::path& path, const cv::Mat& bgr) {
  AtomicFile file(path);
  if (!cv::imwrite(file.temp_path().string(), bgr)) {
    throw Error({.file = path.string(), .expected = "a writable PNG"},
                "cannot write the report image");
  }
  file.commit();
}

cv::Scalar grade(double de) {
  return de < 1.0   ? cv::Scalar(0, 200, 0)
         : de < 2.0 ? cv::Scalar(0, 220, 255)
                    : cv::Scalar(0, 0, 255);
}

std::string opt(const std::optional<double>& v) {
  return v ? fmt::format("{:.4f}", *v) : "";
}

// Display sRGB (8-bit BGR) of a colour relative to `white`.
cv::Vec3b display(const color::Lab& lab, const color::XYZ& white) {
  const auto xyz = color::lab_to_xyz(lab, white);
  const auto d65 = color::srgb_white();
  const auto rgb = color::xyz_to_linear_srgb(
      {xyz.X * d65.X / white.X, xyz.Y * d65.Y / white.Y, xyz.Z * d65.Z / white.Z});
  const auto enc = [](double c) {
    return static_cast<unsigned char>(
        std::lround(255.0 * color::srgb_encode(std::clamp(c, 0.0, 1.0))));
  };
  return {enc(rgb.b), enc(rgb.g), enc(rgb.r)};
}

}  // namespace

std::vector<std::filesystem::path> write_checker_report(const CheckerCalibration& c,
                                                        const image::RadianceImage& image,
                                                        const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) {
    throw Error({.file = dir.string(), .field = "report_dir", .expected = "an existing directory"},
                "no report directory");
  }
  std::vector<std::filesystem::path> written;
  // Overlay.
  auto bytes = tone_mapped_bgr8(image, colour_planes(image));
  cv::Mat view(static_cast<int>(image.height()), static_cast<int>(image.width()), CV_8UC3,
               bytes.data());
  cv::Mat overlay = view.clone();
  const double scale =
      std::max(1.0, 640.0 / static_cast<double>(std::max(image.width(), image.height())));
  if (scale > 1.0)
    cv::resize(overlay, overlay, {}, scale, scale, cv::INTER_NEAREST);
  const auto regions = patch_regions(c.corners, 0.5);
  const auto& fit = c.fits.at(0);
  for (const auto& r : regions) {
    std::vector<cv::Point> poly;
    for (const auto& p : r.quad_px)
      poly.emplace_back(static_cast<int>(std::lround(p[0] * scale)),
                        static_cast<int>(std::lround(p[1] * scale)));
    const bool used = c.used.at(r.index);
    const double de = fit.patches.at(r.index).de_00;
    const cv::Scalar colour = used ? grade(de) : cv::Scalar(128, 128, 128);
    cv::polylines(overlay, poly, true, colour, 1);
    const cv::Point at(static_cast<int>(r.centre_px[0] * scale) - 10,
                       static_cast<int>(r.centre_px[1] * scale) + 4);
    cv::putText(overlay, used ? fmt::format("{:.1f}", de) : "x", at, cv::FONT_HERSHEY_SIMPLEX, 0.35,
                colour, 1);
  }
  written.push_back(dir / "checker-overlay.png");
  write_png(written.back(), overlay);

  // Table.
  std::ostringstream csv;
  csv << "patch,name,used,flags,pixels,saturated_pixels,mean_R,mean_G,mean_B,std_R,std_G,std_B,"
         "variation,ref_L,ref_a,ref_b";
  for (const auto& f : c.fits) {
    const std::string n = to_string(f.options.kind) + "/" + to_string(f.options.objective);
    csv << ',' << n << ":dE00," << n << ":dEab," << n << ":loo_dE00," << n << ":loo_dEab";
  }
  if (c.peer)
    csv << ',' << c.peer->name << ":dE00," << c.peer->name << ":dEab," << c.peer->name
        << ":loo_dE00," << c.peer->name << ":loo_dEab";
  csv << '\n';
  for (const auto& s : c.samples) {
    const auto& lab = c.reference.lab.at(s.index);
    csv << fmt::format(
        "{},{},{},{},{},{},{:.9g},{:.9g},{:.9g},{:.6g},{:.6g},{:.6g},{},{:.4f},{:.4f},{:.4f}",
        s.index + 1, c.reference.names.at(s.index), s.usable() ? 1 : 0, s.flags(), s.pixels,
        s.saturated_pixels, s.mean[0], s.mean[1], s.mean[2], s.std_dev[0], s.std_dev[1],
        s.std_dev[2], std::isfinite(s.variation) ? fmt::format("{:.5f}", s.variation) : "", lab.L,
        lab.a, lab.b);
    for (const auto& f : c.fits) {
      const auto& p = f.patches.at(s.index);
      csv << fmt::format(",{:.4f},{:.4f},{},{}", p.de_00, p.de_ab, opt(p.loo_de_00),
                         opt(p.loo_de_ab));
    }
    if (c.peer) {
      const auto& p = c.peer->patches.at(s.index);
      csv << fmt::format(",{:.4f},{:.4f},{},{}", p.de_00, p.de_ab, opt(p.loo_de_00),
                         opt(p.loo_de_ab));
    }
    csv << '\n';
  }
  written.push_back(dir / "checker-patches.csv");
  write_file_atomically(written.back(), csv.str());

  // Plot: ΔE00 per patch for the recommended model (training and leave-one-out) and the
  // peer, over the 24 patches; patches left out of the fits have no point (the plot counts
  // them as skipped).
  const auto series_of = [&](std::string name, const std::vector<PatchFitError>& patches,
                             bool loo) {
    report::Series series{.name = std::move(name)};
    for (std::size_t i = 0; i < patches.size(); ++i) {
      const auto& p = patches[i];
      const double value =
          loo ? p.loo_de_00.value_or(std::numeric_limits<double>::quiet_NaN())
              : (c.used.at(i) ? p.de_00 : std::numeric_limits<double>::quiet_NaN());
      series.x.push_back(static_cast<double>(i + 1));
      series.y.push_back(value);
    }
    return series;
  };
  const std::string model = to_string(fit.options.kind) + "/" + to_string(fit.options.objective);
  std::vector<report::Series> series{series_of(model + " training", fit.patches, false),
                                     series_of(model + " leave-one-out", fit.patches, true)};
  if (c.peer)
    series.push_back(series_of(c.peer->name + " training", c.peer->patches, false));
  written.push_back(dir / "checker-delta-e.png");
  report::write_line_plot_png(
      written.back(),
      {.title = "ColorChecker: CIEDE2000 per patch (1 dark skin ... 24 black)",
       .x_label = "patch",
       .y_label = "delta E00"},
      series);
  return written;
}

void write_side_by_side(const std::filesystem::path& path, const ValidationResult& result,
                        const color::XYZ& white, std::size_t cell_px) {
  const int cell = static_cast<int>(cell_px);
  const int gap = cell / 8;
  cv::Mat img(4 * (cell + gap) + gap, 6 * (cell + gap) + gap, CV_8UC3, cv::Scalar(20, 20, 20));
  for (const auto& p : result.patches) {
    const int x0 = gap + static_cast<int>(p.index % 6) * (cell + gap);
    const int y0 = gap + static_cast<int>(p.index / 6) * (cell + gap);
    img(cv::Rect(x0, y0, cell / 2, cell)).setTo(cv::Scalar(display(p.rendered, white)));
    img(cv::Rect(x0 + cell / 2, y0, cell - cell / 2, cell))
        .setTo(cv::Scalar(display(p.photographed, white)));
    const cv::Scalar ink = p.rendered.L > 50 ? cv::Scalar(0, 0, 0) : cv::Scalar(255, 255, 255);
    cv::putText(img, fmt::format("{:.2f}", p.de_ab), {x0 + 2, y0 + cell - 4},
                cv::FONT_HERSHEY_SIMPLEX, 0.3 * cell / 40.0, ink, 1);
  }
  write_png(path, img);
}

}  // namespace rv::calib

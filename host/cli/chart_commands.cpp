// rview chart …: the ColorChecker predicted from spectra — what a camera and a standard
// observer see of each patch under an illuminant — written as a radiance image.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "cli_support.hpp"
#include "rv/color/color_spaces.hpp"
#include "rv/core/error.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/image/preview_io.hpp"
#include "rv/image/radiance_image.hpp"
#include "rv/spectral/band.hpp"
#include "rv/spectral/band_average.hpp"
#include "rv/spectral/spectral_library.hpp"
#include "rv/spectral/tristimulus.hpp"

namespace rv::cli {
namespace {

constexpr std::size_t kChartColumns = 6;  // the classic 24-patch chart: 6 × 4, row by row
constexpr std::size_t kChartRows = 4;

struct PredictArgs {
  std::string reflectances = "colorchecker-babelcolor";
  std::string illuminant = "d65";
  std::string camera = "nikon-d70";
  std::string output;
  std::string preview;
  std::size_t patch_px = 40;
  std::size_t gap_px = 8;
};

struct PatchPrediction {
  std::string name;
  std::vector<double> camera;  // illuminant-weighted band reflectance factor per band
  color::XYZ xyz;
  color::Lab lab;
  std::optional<std::array<double, 3>> srgb;  // encoded, 0…1, only under D65
  bool srgb_in_gamut = true;
};

nlohmann::json spectrum_json(const spectral::Spectrum& s) {
  return {{"wavelength_nm", s.wavelengths_nm()}, {"value", s.values()}, {"unit", s.unit()}};
}

// Lays the patches out as the physical chart: 6 × 4 squares on a black (ρ = 0) surround.
image::RadianceImage chart_image(const PredictArgs& args, const spectral::BandSet& bands,
                                 const std::vector<PatchPrediction>& patches) {
  const std::size_t pitch = args.patch_px + args.gap_px;
  const std::size_t width = kChartColumns * pitch + args.gap_px;
  const std::size_t height = kChartRows * pitch + args.gap_px;
  std::vector<image::BandInfo> band_info;
  for (const auto& band : bands.bands) {
    band_info.push_back({.name = band.name, .unit = "1", .centre_nm = band.centre_nm()});
  }
  image::RadianceImage chart(width, height, band_info);
  for (std::size_t p = 0; p < patches.size() && p < kChartColumns * kChartRows; ++p) {
    const std::size_t x0 = args.gap_px + (p % kChartColumns) * pitch;
    const std::size_t y0 = args.gap_px + (p / kChartColumns) * pitch;
    for (std::size_t k = 0; k < bands.bands.size(); ++k) {
      auto& plane = chart.plane(k);
      for (std::size_t y = y0; y < y0 + args.patch_px; ++y) {
        for (std::size_t x = x0; x < x0 + args.patch_px; ++x) {
          plane[chart.index(x, y)] = static_cast<float>(patches[p].camera[k]);
        }
      }
    }
  }
  return chart;
}

void run_predict(const PredictArgs& args, const GlobalOptions& options) {
  if (args.patch_px == 0) {
    throw Error({.field = "--patch-px", .expected = "at least 1 pixel"}, "patch size is zero");
  }
  const auto reflectances = spectral::load_spectra(args.reflectances);
  const auto illuminant = spectral::load_spectrum(args.illuminant);
  const auto bands = spectral::load_band_set(args.camera);
  const auto observer = spectral::cie1931_observer();
  if (reflectances.size() != kChartColumns * kChartRows) {
    spdlog::warn("{} has {} patches, not 24: the chart image lays them out row by row",
                 args.reflectances, reflectances.size());
  }

  const spectral::BandAverageOptions weighting{.illuminant = &illuminant};
  std::vector<PatchPrediction> patches;
  const bool d65 = args.illuminant == "d65";
  for (const auto& reflectance : reflectances) {
    PatchPrediction patch{
        .name = reflectance.name(), .camera = {}, .xyz = {}, .lab = {}, .srgb = std::nullopt};
    for (const auto& band : bands.bands) {
      patch.camera.push_back(spectral::band_average(reflectance, band, weighting).value);
    }
    const auto xyz = spectral::tristimulus_xyz(reflectance, illuminant, observer);
    const spectral::Spectrum* range_of[] = {&reflectance, &illuminant, &observer.y_bar};
    const auto range = spectral::common_range(range_of);
    const auto white = spectral::white_point_xyz(illuminant, observer, range.lo_nm, range.hi_nm);
    patch.xyz = {xyz[0], xyz[1], xyz[2]};
    patch.lab = color::xyz_to_lab(patch.xyz, {white[0], white[1], white[2]});
    if (d65) {
      const auto linear = color::xyz_to_linear_srgb(patch.xyz);
      std::array<double, 3> encoded{};
      const std::array<double, 3> channels{linear.r, linear.g, linear.b};
      for (std::size_t c = 0; c < 3; ++c) {
        patch.srgb_in_gamut = patch.srgb_in_gamut && channels[c] >= 0.0 && channels[c] <= 1.0;
        encoded[c] = color::srgb_encode(std::clamp(channels[c], 0.0, 1.0));
      }
      patch.srgb = encoded;
    }
    patches.push_back(std::move(patch));
  }

  nlohmann::json patch_json = nlohmann::json::array();
  for (const auto& p : patches) {
    nlohmann::json bands_json = nlohmann::json::object();
    for (std::size_t k = 0; k < bands.bands.size(); ++k)
      bands_json[bands.bands[k].name] = p.camera[k];
    nlohmann::json entry{{"name", p.name},
                         {"camera_band_reflectance", bands_json},
                         {"XYZ", {p.xyz.X, p.xyz.Y, p.xyz.Z}},
                         {"Lab", {p.lab.L, p.lab.a, p.lab.b}}};
    if (p.srgb) {
      entry["srgb_encoded"] = *p.srgb;
      entry["srgb_in_gamut"] = p.srgb_in_gamut;
    }
    patch_json.push_back(std::move(entry));
  }
  nlohmann::json band_responses = nlohmann::json::object();
  for (const auto& band : bands.bands)
    band_responses[band.name] = spectrum_json(band.response);
  nlohmann::json result{{"reflectances", args.reflectances},
                        {"illuminant", args.illuminant},
                        {"camera", args.camera},
                        {"observer", "CIE 1931 2°"},
                        {"white_Y", 1.0},
                        {"patches", patch_json},
                        {"srgb_note", d65 ? "IEC 61966-2-1, D65 white, clipped to gamut"
                                          : "sRGB given only under d65 (no adaptation)"}};

  if (!args.output.empty()) {
    auto chart = chart_image(args, bands, patches);
    chart.metadata() = {{"kind", "predicted ColorChecker"},
                        {"quantity", "illuminant-weighted band reflectance factor"},
                        {"reflectances", args.reflectances},
                        {"illuminant", args.illuminant},
                        {"camera", args.camera},
                        {"band_responses", band_responses},
                        {"layout",
                         {{"columns", kChartColumns},
                          {"rows", kChartRows},
                          {"patch_px", args.patch_px},
                          {"gap_px", args.gap_px}}},
                        {"patches", patch_json}};
    chart.validate();
    image::write_exr(args.output, chart);
    result["exr"] = args.output;
    if (!args.preview.empty()) {
      const auto preview = image::write_preview(args.preview, chart, {});
      result["preview"] = {{"file", args.preview}, {"exposure", preview.exposure}};
    }
  } else if (!args.preview.empty()) {
    throw Error({.field = "--preview", .expected = "-o FILE.exr as well"},
                "a preview is made from the chart image");
  }

  print_result(options, result, [&] {
    std::cout << "ColorChecker " << args.reflectances << " under " << args.illuminant << ", "
              << args.camera << " bands, CIE 1931 2° observer\n";
    std::cout << std::left << std::setw(24) << "patch" << std::right;
    for (const auto& band : bands.bands)
      std::cout << std::setw(9) << band.name;
    std::cout << std::setw(9) << "L*" << std::setw(9) << "a*" << std::setw(9) << "b*";
    if (d65)
      std::cout << "   sRGB8";
    std::cout << '\n' << std::fixed;
    for (const auto& p : patches) {
      std::cout << std::left << std::setw(24) << p.name << std::right << std::setprecision(4);
      for (const double v : p.camera)
        std::cout << std::setw(9) << v;
      std::cout << std::setprecision(2) << std::setw(9) << p.lab.L << std::setw(9) << p.lab.a
                << std::setw(9) << p.lab.b;
      if (p.srgb) {
        std::cout << "   ";
        for (const double c : *p.srgb)
          std::cout << std::setw(4) << std::lround(255.0 * c);
        if (!p.srgb_in_gamut)
          std::cout << " (clipped)";
      }
      std::cout << '\n';
    }
    if (!args.output.empty())
      std::cout << "wrote " << args.output << '\n';
    if (!args.preview.empty())
      std::cout << "wrote " << args.preview << '\n';
  });
}

}  // namespace

void add_chart_commands(CLI::App& app, const GlobalOptions& options) {
  auto* chart = app.add_subcommand("chart", "Colour charts predicted from spectra");
  chart->require_subcommand(1);
  auto args = std::make_shared<PredictArgs>();
  auto* predict = chart->add_subcommand(
      "predict", "Predict camera band values and CIE colour of each chart patch");
  predict->add_option("--reflectances", args->reflectances, "Patch reflectance table")
      ->capture_default_str();
  predict->add_option("--illuminant", args->illuminant, "Illuminant SPD")->capture_default_str();
  predict->add_option("--camera", args->camera, "Camera band set (or any band set)")
      ->capture_default_str();
  predict->add_option("-o,--output", args->output, "Write the chart as a radiance image (EXR)");
  predict->add_option("--preview", args->preview, "Write a 16-bit PNG/TIFF preview (needs -o)");
  predict->add_option("--patch-px", args->patch_px, "Patch size in pixels")->capture_default_str();
  predict->add_option("--gap-px", args->gap_px, "Black surround between patches, pixels")
      ->capture_default_str();
  predict->callback([args, &options] { run_predict(*args, options); });
}

}  // namespace rv::cli

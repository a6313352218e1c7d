// rview apply-calib RAW --calib calib.json -o radiance.exr [--flat-field flat.exr]
// Band radiance per CFA channel with per-photosite standard uncertainty (issue 6): the raw
// file is decoded in a child process (one hostile file cannot take the tool down), then the
// calibration of `rview calib sphere` is inverted at each photosite
// (calib/radiometric/include/rv/calib/apply_calibration.hpp). Output layout:
// docs/formats/radiometric-calibration.md, "Radiance EXR".
#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "cli_support.hpp"
#include "rv/calib/apply_calibration.hpp"
#include "rv/calib/flat_field.hpp"
#include "rv/calib/radiometric_json.hpp"
#include "rv/core/error.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/raw/isolated_decode.hpp"

namespace rv::cli {
namespace {

struct ApplyArgs {
  std::string raw, calib, output, flat_field;
};

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw Error({.file = path, .field = "--calib", .expected = "a readable calibration JSON"},
                "cannot open file");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error({.file = path, .field = "--calib", .expected = "JSON", .got = e.what()},
                "malformed calibration file");
  }
}

void run_apply(const GlobalOptions& options, const ApplyArgs& args) {
  const calib::SphereFitResult calibration =
      calib::sphere_fit_from_json(read_json_file(args.calib), args.calib);
  std::optional<calib::FlatField> flat;
  if (!args.flat_field.empty())
    flat = calib::flat_field_from_image(image::read_exr(args.flat_field), args.flat_field);
  const raw::DecodedRaw decoded = raw::decode_raw_file_isolated(args.raw);
  calib::ApplySummary summary;
  image::RadianceImage img =
      calib::apply_radiometric_calibration(calibration,
                                           {.mosaic = &decoded.mosaic,
                                            .saturated = nullptr,
                                            .nominal_exposure_s = decoded.metadata.exposure_s,
                                            .flat_field = flat ? &*flat : nullptr,
                                            .name = args.raw},
                                           &summary);
  img.metadata()["calibration"] = args.calib;
  img.metadata()["flat_field"] = args.flat_field;
  img.metadata()["raw"] = raw::raw_metadata_to_json(decoded.metadata);
  image::write_exr(args.output, img);
  nlohmann::json result{{"output", args.output},
                        {"unit", calib::kBandRadianceUnit},
                        {"width", img.width()},
                        {"height", img.height()},
                        {"exposure_nominal_s", decoded.metadata.exposure_s},
                        {"exposure_actual_s", summary.actual_exposure_s},
                        {"shutter_ratio", summary.shutter_ratio},
                        {"saturated_photosites", summary.saturated_photosites},
                        {"invalid_photosites", summary.invalid_photosites},
                        {"bands", nlohmann::json::array()}};
  for (const image::BandInfo& b : img.bands()) {
    const image::BandStatistics s = img.statistics(b.name);
    // Mean relative uncertainty over the valid pixels.
    const auto& l = img.plane(b.name);
    const auto& u = img.extra_plane("uncertainty." + b.name);
    const auto& sat = img.extra_plane("saturated." + b.name);
    const auto& inv = img.extra_plane("invalid." + b.name);
    double sum_l = 0.0, sum_u = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < l.size(); ++i)
      if (sat[i] == 0.0f && inv[i] == 0.0f) {
        sum_l += static_cast<double>(l[i]);
        sum_u += static_cast<double>(u[i]);
        ++n;
      }
    result["bands"].push_back(
        {{"name", b.name},
         {"photosites", n},
         {"mean", n ? nlohmann::json(sum_l / static_cast<double>(n)) : nlohmann::json(nullptr)},
         {"mean_uncertainty",
          n ? nlohmann::json(sum_u / static_cast<double>(n)) : nlohmann::json(nullptr)},
         {"valid_pixels", s.valid_pixels}});
  }
  print_result(options, result, [&] {
    fmt::print("{}: {} × {} per CFA channel, exposure {:.6g} s (actual {:.6g} s, ratio {:.5f})\n",
               args.output, img.width(), img.height(), decoded.metadata.exposure_s,
               summary.actual_exposure_s, summary.shutter_ratio);
    for (const auto& b : result["bands"]) {
      if (b["mean"].is_null()) {
        fmt::print("band {}: no unmasked photosite\n", b["name"].get<std::string>());
        continue;
      }
      fmt::print("band {}: mean {:.6g} ± {:.3g} {} (mean per-photosite u)\n",
                 b["name"].get<std::string>(), b["mean"].get<double>(),
                 b["mean_uncertainty"].get<double>(), calib::kBandRadianceUnit);
    }
    fmt::print("saturated photosites {}, invalid {} (masked, stored as 0)\n",
               summary.saturated_photosites, summary.invalid_photosites);
  });
}

}  // namespace

void add_apply_calib_commands(CLI::App& app, const GlobalOptions& options) {
  auto args = std::make_shared<ApplyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "apply-calib",
      "Band radiance with per-photosite uncertainty from a raw file and a sphere calibration");
  cmd->add_option("raw", args->raw, "Raw file (anything rview decode reads)")->required();
  cmd->add_option("--calib", args->calib,
                  "Calibration JSON from rview calib sphere (rv.calib.radiometric/1)")
      ->required();
  cmd->add_option("-o,--output", args->output,
                  "Radiance EXR (R, G1, G2, B planes + uncertainty and masks)")
      ->required();
  cmd->add_option("--flat-field", args->flat_field,
                  "Flat-field EXR (rview calib sphere --flat-field) instead of "
                  "the calibration's vignetting model");
  cmd->callback([&options, args] { run_apply(options, *args); });
}

}  // namespace rv::cli

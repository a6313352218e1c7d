// rview image info | preview: look at a radiance image (EXR) without another tool.
#include <spdlog/fmt/fmt.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "rv/core/error.hpp"
#include "rv/core/parse.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/image/image_compare.hpp"
#include "rv/image/preview_io.hpp"

namespace rv::cli {
namespace {

struct CompareArguments {
  std::string test, reference, mask;
  std::vector<std::string> bands;
};

nlohmann::json optional_number(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

std::string optional_text(const std::optional<double>& value) {
  return value ? fmt::format("{:.6g}", *value) : std::string("-");
}

nlohmann::json image_info(const std::string& path, const image::RadianceImage& img,
                          int format_version) {
  nlohmann::json bands = nlohmann::json::array();
  for (const auto& band : img.bands()) {
    const auto stats = img.statistics(band.name);
    bands.push_back({{"name", band.name},
                     {"unit", band.unit},
                     {"centre_nm", optional_number(band.centre_nm)},
                     {"valid_pixels", stats.valid_pixels},
                     {"min", optional_number(stats.min)},
                     {"mean", optional_number(stats.mean)},
                     {"max", optional_number(stats.max)}});
  }
  nlohmann::json extra = nlohmann::json::array();
  for (const auto& entry : img.extra_planes())
    extra.push_back(entry.first);
  return {{"file", path},
          {"width", img.width()},
          {"height", img.height()},
          {"format_version", format_version},
          {"bands", bands},
          {"extra_planes", extra},
          {"saturated_pixels", img.saturated_count()},
          {"invalid_pixels", img.invalid_count()},
          {"metadata", img.metadata()}};
}

void print_info(const nlohmann::json& info) {
  const int version = info["format_version"].get<int>();
  fmt::print("{}: {} x {} pixels, {} band(s), {}\n", info["file"].get<std::string>(),
             info["width"].get<std::size_t>(), info["height"].get<std::size_t>(),
             info["bands"].size(),
             version == 0 ? std::string("plain EXR (no RenderView attributes)")
                          : fmt::format("RenderView EXR format {}", version));
  fmt::print("  {:<12} {:<18} {:>9} {:>12} {:>12} {:>12} {:>10}\n", "band", "unit", "centre_nm",
             "min", "mean", "max", "valid");
  for (const auto& band : info["bands"]) {
    const auto text = [&band](const char* key) {
      return band[key].is_null() ? std::string("-") : optional_text(band[key].get<double>());
    };
    fmt::print("  {:<12} {:<18} {:>9} {:>12} {:>12} {:>12} {:>10}\n",
               band["name"].get<std::string>(), band["unit"].get<std::string>(), text("centre_nm"),
               text("min"), text("mean"), text("max"), band["valid_pixels"].get<std::size_t>());
  }
  if (!info["extra_planes"].empty()) {
    std::string names;
    for (const auto& name : info["extra_planes"]) {
      names += (names.empty() ? "" : ", ") + name.get<std::string>();
    }
    fmt::print("  extra planes: {}\n", names);
  }
  fmt::print("  saturated pixels: {}, invalid pixels: {} (left out of the statistics)\n",
             info["saturated_pixels"].get<std::size_t>(),
             info["invalid_pixels"].get<std::size_t>());
}

std::vector<std::string> parse_band_list(const std::string& text) {
  std::vector<std::string> bands;
  std::size_t start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    const auto name = trim(std::string_view(text).substr(
        start, comma == std::string::npos ? std::string::npos : comma - start));
    if (name.empty()) {
      throw Error({.field = "--bands",
                   .expected = "band names separated by commas, e.g. R,G,B",
                   .got = "'" + text + "'"},
                  "empty band name");
    }
    bands.emplace_back(name);
    if (comma == std::string::npos)
      return bands;
    start = comma + 1;
  }
}

struct PreviewArguments {
  std::string input;
  std::string output;
  std::string bands;
  std::string exposure;
  bool linear = false;
};

void run_preview(const GlobalOptions& options, const PreviewArguments& args) {
  image::PreviewOptions preview;
  if (!args.bands.empty())
    preview.bands = parse_band_list(args.bands);
  if (!args.exposure.empty()) {
    preview.exposure = parse_finite_double(args.exposure, {.field = "--exposure"});
    if (*preview.exposure <= 0.0) {
      throw Error({.field = "--exposure", .expected = "a number > 0", .got = args.exposure},
                  "bad exposure");
    }
  }
  preview.encoding = args.linear ? image::PreviewEncoding::linear : image::PreviewEncoding::srgb;

  const auto img = image::read_exr(args.input);
  const auto result = image::write_preview(args.output, img, preview);
  const nlohmann::json report = {{"input", args.input},
                                 {"output", args.output},
                                 {"bands", result.bands},
                                 {"exposure", result.exposure},
                                 {"automatic_exposure", result.automatic_exposure},
                                 {"encoding", args.linear ? "linear" : "srgb"},
                                 {"width", img.width()},
                                 {"height", img.height()}};
  print_result(options, report, [&] {
    std::string bands;
    for (const auto& name : result.bands)
      bands += (bands.empty() ? "" : ", ") + name;
    fmt::print("wrote {} ({}; exposure {:.6g}{}; {})\n", args.output, bands, result.exposure,
               result.automatic_exposure ? " automatic" : "", args.linear ? "linear" : "sRGB");
  });
}

}  // namespace

void add_image_commands(CLI::App& app, const GlobalOptions& options) {
  auto* image_cmd = app.add_subcommand("image", "Inspect radiance images (EXR) and make previews");
  image_cmd->require_subcommand(1);

  auto* info = image_cmd->add_subcommand(
      "info", "Size, bands, per-band min/mean/max over valid pixels, mask counts");
  auto info_path = std::make_shared<std::string>();
  info->add_option("FILE", *info_path, "Radiance image (.exr)")->required();
  info->callback([&options, info_path] {
    const auto img = image::read_exr(*info_path);
    const int version = image::read_exr_header(*info_path).format_version;
    const auto report = image_info(*info_path, img, version);
    print_result(options, report, [&report] { print_info(report); });
  });

  auto* preview = image_cmd->add_subcommand(
      "preview", "Write a 16-bit PNG or TIFF preview (saturated shown white, invalid black)");
  auto args = std::make_shared<PreviewArguments>();
  preview->add_option("FILE", args->input, "Radiance image (.exr)")->required();
  preview->add_option("-o,--output", args->output, "Preview file (.png, .tif or .tiff)")
      ->required();
  preview->add_option("--bands", args->bands,
                      "Three bands shown as red,green,blue, or one shown as grey "
                      "(default R,G,B, or the image's only or three bands)");
  preview->add_option("--exposure", args->exposure,
                      "Display value per unit radiance (default: the 99th percentile of valid "
                      "pixels shows at 0.9)");
  preview->add_flag("--linear", args->linear, "Store linear values instead of sRGB-encoded ones");
  preview->callback([&options, args] { run_preview(options, *args); });

  auto* compare = image_cmd->add_subcommand(
      "compare",
      "Relative RMS error of an image against a reference, per band, over the reference's mask");
  auto c = std::make_shared<CompareArguments>();
  compare->add_option("TEST", c->test, "Radiance image (.exr) to judge")->required();
  compare->add_option("REFERENCE", c->reference, "Reference image (.exr), same size")->required();
  compare->add_option("--bands", c->bands, "Bands to compare (default: the reference's bands)")
      ->delimiter(',');
  compare->add_option("--mask", c->mask,
                      "Compare only where this plane of the reference is > 0 (e.g. coverage, or A "
                      "of a Cycles EXR)");
  compare->callback([&options, c] {
    const auto test = image::read_exr(c->test);
    const auto reference = image::read_exr(c->reference);
    std::vector<std::string> bands = c->bands;
    if (bands.empty())
      for (const auto& b : reference.band_names())
        if (b != c->mask)
          bands.push_back(b);
    const auto r = image::compare_images(test, reference, bands, c->mask, c->test, c->reference);
    nlohmann::json j{{"test", c->test},
                     {"reference", c->reference},
                     {"pixels", r.pixels},
                     {"worst_relative_rms_error", r.worst_relative_rms_error},
                     {"bands", nlohmann::json::array()}};
    for (const auto& b : r.bands)
      j["bands"].push_back({{"band", b.band},
                            {"relative_rms_error", b.relative_rms_error},
                            {"test_mean", b.test_mean},
                            {"reference_mean", b.reference_mean}});
    print_result(options, j, [&] {
      fmt::print("{} against {} over {} pixels:\n", c->test, c->reference, r.pixels);
      for (const auto& b : r.bands)
        fmt::print("  {:<6} relative RMS error {:.4g} (means {:.6g} vs {:.6g})\n", b.band,
                   b.relative_rms_error, b.test_mean, b.reference_mean);
    });
  });
}

}  // namespace rv::cli

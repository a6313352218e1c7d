// rview decode: a camera raw file (or a virtual-rig DNG) to a black-subtracted DN image (EXR)
// with the raw metadata; damaged files are refused (docs/reference/raw-decoding.md).
#include <spdlog/fmt/fmt.h>

#include <chrono>
#include <memory>
#include <string>

#include "cli_support.hpp"
#include "rv/core/error.hpp"
#include "rv/core/parse.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/raw/decoded_image.hpp"
#include "rv/raw/isolated_decode.hpp"
#include "rv/raw/raw_decoder.hpp"

namespace rv::cli {
namespace {

struct DecodeArguments {
  std::string input;
  std::string output;
  std::string layout = "planes";
  bool isolated = false;
  std::string timeout_s;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void run_decode(const GlobalOptions& options, const DecodeArguments& args) {
  const auto layout = raw::parse_decode_layout(args.layout);
  double timeout_s = raw::kDefaultDecodeTimeout_s;
  if (!args.timeout_s.empty()) {
    timeout_s = parse_finite_double(args.timeout_s, {.field = "--timeout"});
    if (timeout_s <= 0.0) {
      throw Error({.field = "--timeout", .expected = "seconds > 0", .got = args.timeout_s},
                  "bad time limit");
    }
  }
  const bool isolated = args.isolated || !args.timeout_s.empty();

  const auto start = std::chrono::steady_clock::now();
  const raw::DecodedRaw decoded = isolated
                                      ? raw::decode_raw_file_isolated(args.input, {}, timeout_s)
                                      : raw::decode_raw_file(args.input);
  const double decode_s = seconds_since(start);
  const auto layout_start = std::chrono::steady_clock::now();
  const auto img = raw::decoded_raw_to_image(decoded, layout, args.input);
  const double layout_s = seconds_since(layout_start);
  const auto write_start = std::chrono::steady_clock::now();
  image::write_exr(args.output, img);
  const double write_s = seconds_since(write_start);

  nlohmann::json channels = nlohmann::json::array();
  std::size_t saturated = 0;
  for (const auto& s : raw::cfa_channel_statistics(decoded)) {
    channels.push_back({{"name", s.name},
                        {"cfa_x", s.cfa_x},
                        {"cfa_y", s.cfa_y},
                        {"photosites", s.photosites},
                        {"saturated", s.saturated},
                        {"mean_black_subtracted_dn", s.mean_black_subtracted_dn}});
    saturated += s.saturated;
  }
  const auto& m = decoded.metadata;
  const nlohmann::json report = {
      {"input", args.input},
      {"output", args.output},
      {"layout", std::string(raw::decode_layout_name(layout))},
      {"isolated", isolated},
      {"metadata", raw::raw_metadata_to_json(m)},
      {"channels", channels},
      {"saturated_photosites", saturated},
      {"image", {{"width", img.width()}, {"height", img.height()}, {"bands", img.band_names()}}},
      {"timing_s",
       {{"decode", decode_s},
        {"layout", layout_s},
        {"write_exr", write_s},
        {"total", seconds_since(start)}}}};
  print_result(options, report, [&] {
    fmt::print(
        "wrote {} ({}, {} x {}): {} {}, {} x {} {}, black {}/{}/{}/{}, white {}, "
        "ISO {:g}, {:.6g} s, f/{:.2g}, {} saturated\n",
        args.output, raw::decode_layout_name(layout), img.width(), img.height(), m.make, m.model,
        m.width, m.height, raw::cfa_pattern_name(m.cfa), m.black_level_dn[0], m.black_level_dn[1],
        m.black_level_dn[2], m.black_level_dn[3], m.white_level_dn, m.iso, m.exposure_s,
        m.aperture_f, saturated);
  });
}

}  // namespace

void add_decode_commands(CLI::App& app, const GlobalOptions& options) {
  auto* decode = app.add_subcommand(
      "decode",
      "Decode a raw file (NEF, CRW, DNG, ...) to black-subtracted DN per CFA channel "
      "(EXR), refusing damaged files");
  auto args = std::make_shared<DecodeArguments>();
  decode->add_option("FILE", args->input, "Raw file")->required();
  decode->add_option("-o,--output", args->output, "Output image (.exr)")->required();
  decode
      ->add_option("--layout", args->layout,
                   "planes (R, G1, G2, B at half resolution), superpixel (R, G, B 2x2 "
                   "binned) or demosaic (bilinear R, G, B at full resolution)")
      ->capture_default_str();
  decode->add_flag("--isolated", args->isolated,
                   "Decode in a child process (a crash or hang is reported, not inherited)");
  decode->add_option("--timeout", args->timeout_s,
                     "Time limit in seconds for the isolated decode (implies --isolated; "
                     "default 60)");
  decode->callback([&options, args] { run_decode(options, *args); });
}

}  // namespace rv::cli

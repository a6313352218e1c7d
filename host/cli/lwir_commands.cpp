// rview lwir stitch FRAMES.toml -o SPHERE.exr [--height N] [--supersampling S]
// [--no-zenith-fill] [--json]: tripod LWIR frames into a sphere map (rv.sphere/1), the
// zenith filled from the fitted clear-sky angular model. docs/reference/lwir-panorama.md.
#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>

#include <memory>
#include <numbers>
#include <string>

#include "cli_support.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/lwir/frame_list.hpp"
#include "rv/lwir/panorama.hpp"
#include "rv/report/stopwatch.hpp"
#include "rv/sphere/sphere_map.hpp"

namespace rv::cli {
namespace {

struct StitchArgs {
  std::string frames{}, output{};
  std::size_t height = 180, supersampling = 2;
  bool no_fill = false;
};

void run_stitch(const GlobalOptions& options, const StitchArgs& args) {
  const report::Stopwatch clock;
  const lwir::FrameList list = lwir::load_frame_list(args.frames);
  lwir::PanoramaOptions o;
  o.height = args.height;
  o.supersampling = args.supersampling;
  o.fill_zenith = !args.no_fill;
  o.band = list.band;
  lwir::PanoramaResult r = lwir::stitch_panorama(list.frames, o);
  r.map.metadata()["lwir_panorama"]["frame_list"] = args.frames;
  const sphere::SphereStatistics s = sphere::sphere_statistics(r.map);
  image::write_exr(args.output, r.map);
  nlohmann::json out = {{"output", args.output},
                        {"frames", list.frames.size()},
                        {"width", r.map.width()},
                        {"height", r.map.height()},
                        {"band", list.band.name},
                        {"unit", list.band.unit},
                        {"measured_pixels", r.measured_pixels},
                        {"filled_pixels", r.filled_pixels},
                        {"invalid_pixels", r.invalid_pixels},
                        {"max_overlap_disagreement", r.max_overlap_disagreement},
                        {"solid_angle_sr",
                         {{"measured", s.solid_angle_sr[1]},
                          {"filled", s.solid_angle_sr[3]},
                          {"invalid", s.solid_angle_sr[0]}}},
                        {"horizontal_irradiance", s.horizontal_irradiance[0]},
                        {"horizontal_irradiance_sigma", s.horizontal_irradiance_sigma[0]},
                        {"run_time_s", clock.elapsed_s()}};
  out["clear_sky"] = r.map.metadata()["lwir_panorama"].value("clear_sky", nlohmann::json(nullptr));
  print_result(options, out, [&] {
    fmt::print(
        "wrote {} ({} x {}): {} frames; {} pixels measured, {} filled, {} invalid; "
        "horizontal irradiance {:.4g} ± {:.2g} {}·sr\n",
        args.output, r.map.width(), r.map.height(), list.frames.size(), r.measured_pixels,
        r.filled_pixels, r.invalid_pixels, s.horizontal_irradiance[0],
        s.horizontal_irradiance_sigma[0], list.band.unit);
    if (r.clear_sky)
      fmt::print(
          "zenith fill: L0 {:.4g} ± {:.2g}, zenith emissivity {:.3f} ± {:.3f}, rms residual "
          "{:.3g}\n",
          r.clear_sky->l0, r.clear_sky->l0_sigma, r.clear_sky->zenith_emissivity,
          r.clear_sky->zenith_emissivity_sigma, r.clear_sky->rms_residual);
  });
}

}  // namespace

void add_lwir_commands(CLI::App& app, const GlobalOptions& options) {
  CLI::App* lwir =
      app.add_subcommand("lwir", "LWIR panorama: tripod thermal frames into a sphere map");
  lwir->require_subcommand(1);
  auto args = std::make_shared<StitchArgs>();
  CLI::App* stitch =
      lwir->add_subcommand("stitch", "Stitch frames (TOML list) into a sphere map, zenith filled");
  stitch->add_option("frames", args->frames, "Frame list (TOML, docs/formats/lwir-frames.md)")
      ->required();
  stitch->add_option("-o,--output", args->output, "Sphere map (EXR, rv.sphere/1)")->required();
  stitch->add_option("--height", args->height, "Map rows (width is twice)")
      ->check(CLI::Range(2, 8192));
  stitch
      ->add_option("--supersampling", args->supersampling,
                   "Equal-area samples per map pixel per axis")
      ->check(CLI::Range(1, 16));
  stitch->add_flag("--no-zenith-fill", args->no_fill, "Leave what no frame saw invalid");
  stitch->callback([&options, args] { run_stitch(options, *args); });
}

}  // namespace rv::cli

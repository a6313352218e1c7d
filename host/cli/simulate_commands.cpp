// rview simulate …: the virtual rig (issue 3). Every subcommand reads a rig file, simulates
// one kind of capture deterministically for a seed, and writes DNG raws, truth JSON kept
// apart, previews and a manifest into --out.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cli_support.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/rig_config.hpp"
#include "rv/sim/capture_kinds.hpp"
#include "rv/sim/render_convergence.hpp"
#include "rv/sim/virtual_rig.hpp"
#include "rv/sun/iso8601.hpp"

namespace rv::cli {
namespace {

struct SimulateArgs {
  std::string rig = "rigs/sim.toml";
  std::string out;
  std::uint64_t seed = 1;
  std::string time = "2026-06-21T10:30:00-04:00";
  double scale = 1.0;
  unsigned threads = 2;
  bool no_previews = false;
  int sky_type = 12;
  std::string sky_scale = "auto";
  // sphere
  std::vector<double> levels{0.002, 0.008, 0.032};
  std::vector<double> exposures{1.0 / 1000, 1.0 / 250, 1.0 / 60, 1.0 / 15, 1.0 / 4};
  int frames_per_step = 2;
  std::string camera = "up";
  // target
  std::size_t poses = 6;
  // day
  double interval_min = 30.0;
  sim::RigAttitude rig_attitude{};  // --heading-deg, --pitch-deg, --roll-deg (rig_attitude.hpp)
  double day_exposure_s = 0.0;      // --exposure-s: 0 = metered
  // convergence
  std::vector<std::size_t> samples{1, 2, 3, 4, 6};
  std::size_t reference_samples = 12;
};

sim::SimulationSettings settings_from(const SimulateArgs& args) {
  sim::SimulationSettings settings;
  settings.seed = args.seed;
  settings.time = sun::parse_iso8601(args.time, {.field = "--time"});
  settings.scale = args.scale;
  settings.threads = args.threads;
  settings.previews = !args.no_previews;
  settings.cie_sky_type = args.sky_type;
  if (args.sky_scale == "two-stream")
    settings.sky_scale = sim::SkyScale::two_stream;
  if (args.sky_scale == "ies-daylight")
    settings.sky_scale = sim::SkyScale::ies_daylight;
  return settings;
}

void report(const GlobalOptions& options, const nlohmann::json& manifest, const std::string& out) {
  print_result(options, manifest, [&] {
    std::cout << "wrote " << manifest["frames"].size() << " frame(s) to " << out
              << " (manifest.json lists them)\n";
    for (const auto& frame : manifest["frames"]) {
      std::cout << "  " << frame["kind"].get<std::string>() << "  "
                << frame["raw"].get<std::string>() << "  exposure "
                << frame["nominal_exposure_s"].get<double>() << " s, "
                << frame["saturated_pixels"].get<long long>() << " saturated pixels\n";
    }
    if (manifest["timing_s"].contains("total")) {
      std::cout << "total " << manifest["timing_s"]["total"].get<double>() << " s\n";
    }
  });
}

void add_common(CLI::App& command, SimulateArgs& args) {
  command.add_option("--rig", args.rig, "Rig file with sim cameras")->capture_default_str();
  command.add_option("--out", args.out, "Output folder (created)")->required();
  command.add_option("--seed", args.seed, "Seed: the same seed gives the same files")
      ->capture_default_str();
  command.add_option("--time", args.time, "Local time of the capture, ISO 8601 with offset")
      ->capture_default_str();
  command.add_option("--scale", args.scale, "Sensor resolution scale in (0, 1] (quick runs)")
      ->capture_default_str();
  command.add_option("--threads", args.threads, "Worker threads")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  command.add_flag("--no-previews", args.no_previews, "Write no PNG previews");
  command.add_option("--sky-type", args.sky_type, "CIE standard general sky type 1–15")
      ->check(CLI::Range(1, 15))
      ->capture_default_str();
  command
      .add_option("--sky-scale", args.sky_scale,
                  "Sky level: two-stream (from the world's aerosol), ies-daylight (IES RP-21), "
                  "auto (two-stream for clear types 11-15)")
      ->check(CLI::IsMember({"auto", "two-stream", "ies-daylight"}))
      ->capture_default_str();
}

template <class Run>
void add_kind(CLI::App& simulate, const char* name, const char* help,
              const std::shared_ptr<SimulateArgs>& args, const GlobalOptions& options, Run run,
              const std::function<void(CLI::App&)>& extra = {}) {
  auto* command = simulate.add_subcommand(name, help);
  add_common(*command, *args);
  if (extra)
    extra(*command);
  command->callback([args, &options, run] {
    const auto config = firmware::load_rig_config(args->rig);
    const auto rig = sim::make_virtual_rig(config);
    report(options, run(rig, settings_from(*args), *args), args->out);
  });
}

}  // namespace

void add_simulate_commands(CLI::App& app, const GlobalOptions& options) {
  auto* simulate = app.add_subcommand(
      "simulate", "The virtual rig: simulated captures with known truth (DNG + truth JSON)");
  simulate->require_subcommand(1);
  auto args = std::make_shared<SimulateArgs>();

  add_kind(*simulate, "capture", "Sky mirror, ground mirror and at-range view of one instant", args,
           options,
           [](const sim::VirtualRig& rig, const sim::SimulationSettings& s, const SimulateArgs& a) {
             return sim::simulate_capture(rig, s, a.out);
           });
  add_kind(
      *simulate, "sphere", "Integrating-sphere series (levels × exposures) and dark frames", args,
      options,
      [](const sim::VirtualRig& rig, const sim::SimulationSettings& s, const SimulateArgs& a) {
        return sim::simulate_sphere(rig, s,
                                    {.levels_w_m2_sr_nm = a.levels,
                                     .exposures_s = a.exposures,
                                     .frames_per_step = a.frames_per_step,
                                     .camera = a.camera == "down"    ? firmware::CameraRole::down
                                               : a.camera == "range" ? firmware::CameraRole::range
                                                                     : firmware::CameraRole::up},
                                    a.out);
      },
      [args](CLI::App& command) {
        command.add_option("--levels", args->levels, "Source radiance at 560 nm, W m-2 sr-1 nm-1")
            ->check(CLI::PositiveNumber);
        command.add_option("--exposures", args->exposures, "Exposure times, s")
            ->check(CLI::Range(1.0 / 8000, 30.0));
        command.add_option("--frames-per-step", args->frames_per_step, "Frames per step")
            ->check(CLI::Range(1, 100))
            ->capture_default_str();
        command
            .add_option("--camera", args->camera,
                        "Camera looking into the sphere: up, down or range")
            ->check(CLI::IsMember({"up", "down", "range"}))
            ->capture_default_str();
      });
  add_kind(
      *simulate, "target", "A chessboard seen through each mirror from several poses", args,
      options,
      [](const sim::VirtualRig& rig, const sim::SimulationSettings& s, const SimulateArgs& a) {
        return sim::simulate_target(rig, s, {.poses = a.poses}, a.out);
      },
      [args](CLI::App& command) {
        command.add_option("--poses", args->poses, "Board poses per mirror")
            ->check(CLI::Range(1, 100))
            ->capture_default_str();
      });
  add_kind(
      *simulate, "day", "Sky-mirror captures from before sunrise to after sunset", args, options,
      [](const sim::VirtualRig& rig, const sim::SimulationSettings& s, const SimulateArgs& a) {
        return sim::simulate_day(rig, s,
                                 {.interval_min = a.interval_min,
                                  .rig_attitude = a.rig_attitude,
                                  .exposure_s = a.day_exposure_s},
                                 a.out);
      },
      [args](CLI::App& command) {
        command.add_option("--interval-min", args->interval_min, "Minutes between captures")
            ->check(CLI::Range(1.0, 720.0))
            ->capture_default_str();
        command
            .add_option("--heading-deg", args->rig_attitude.heading_deg,
                        "Rig heading error, clockwise from true north (truth for calib orient)")
            ->check(CLI::Range(-180.0, 180.0));
        command
            .add_option("--pitch-deg", args->rig_attitude.pitch_deg,
                        "Rig pitch error: north axis raised, degrees")
            ->check(CLI::Range(-180.0, 180.0));
        command
            .add_option("--roll-deg", args->rig_attitude.roll_deg,
                        "Rig roll error: east side lowered, degrees")
            ->check(CLI::Range(-180.0, 180.0));
        command
            .add_option("--exposure-s", args->day_exposure_s,
                        "Fixed shutter time for every frame, s (0: metered; sun track: 1/8000)")
            ->check(CLI::Range(0.0, 30.0));
      });

  auto* convergence = simulate->add_subcommand(
      "convergence", "Renderer error against run time: rays per pixel vs a dense reference");
  add_common(*convergence, *args);
  convergence->add_option("--samples", args->samples, "Rays per pixel axis to measure")
      ->check(CLI::Range(std::size_t{1}, std::size_t{64}));
  convergence
      ->add_option("--reference-samples", args->reference_samples,
                   "Rays per pixel axis of the reference")
      ->check(CLI::Range(std::size_t{2}, std::size_t{64}))
      ->capture_default_str();
  convergence->callback([args, &options] {
    const auto rig = sim::make_virtual_rig(firmware::load_rig_config(args->rig));
    const auto result = sim::render_convergence(
        rig, settings_from(*args),
        {.samples_per_axis = args->samples, .reference_samples_per_axis = args->reference_samples},
        args->out);
    print_result(options, result, [&] {
      for (const auto& p : result["points"]) {
        std::cout << p["setting"].get<std::string>() << " rays/pixel: RMS relative error "
                  << p["error"].get<double>() << " in " << p["run_time_s"].get<double>() << " s\n";
      }
      std::cout << "wrote " << result["files"]["json"].get<std::string>() << ", "
                << result["files"]["csv"].get<std::string>() << ", "
                << result["files"]["png"].get<std::string>() << '\n';
    });
  });
}

}  // namespace rv::cli

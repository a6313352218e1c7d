// rview render SCENE.toml [-o DIR] [--plan] [--spp N] [--time S] [--target-error E]
//   [--mode sampled|reference] [--threads N] [--json]
// rview model tank -o FILE.ply [--triangles N] [--camouflage FILE.png --size N --seed S] [--json]
// Issue 10: the renderer (docs/guides/render-runs.md) and the built-in vehicle as a file.
#include <spdlog/fmt/fmt.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "cli_support.hpp"
#include "render_scene.hpp"
#include "rv/composite/composite_job.hpp"
#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/geometry/mesh_checks.hpp"
#include "rv/geometry/mesh_io.hpp"
#include "rv/geometry/tank_model.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/render/render_outputs.hpp"
#include "rv/render/scene_file.hpp"
#include "rv/render/scene_loader.hpp"
#include "rv/report/stopwatch.hpp"

namespace rv::cli {
namespace fs = std::filesystem;
namespace {

struct RenderArgs {
  std::string scene, output, mode;
  bool plan = false;
  std::size_t spp = 0;
  double time_s = 0, target_error = 0;
  unsigned threads = 0;
  bool threads_given = false;
  std::string save_field;
  std::int64_t seed = -1;
};

// Command-line settings override the scene file's [render] table.
void apply_overrides(render::SceneDescription& d, const RenderArgs& a) {
  if (a.spp > 0)
    d.settings.max_spp = a.spp;
  if (a.time_s > 0)
    d.settings.time_limit_s = a.time_s;
  if (a.target_error > 0)
    d.settings.target_error = a.target_error;
  // Asked for a time or an error, the user wants that to decide, not the scene's (or the
  // default 64) samples per pixel: the cap is lifted unless --spp is given too.
  if ((a.time_s > 0 || a.target_error > 0) && a.spp == 0)
    d.settings.max_spp = render::kLiftedSampleCap;
  if (!a.mode.empty())
    d.settings.mode =
        a.mode == "reference" ? render::RenderMode::reference : render::RenderMode::sampled;
  if (a.threads_given)
    d.settings.threads = a.threads;
  if (a.seed >= 0)
    d.settings.seed = static_cast<std::uint64_t>(a.seed);
  if (d.interreflection && d.settings.mode == render::RenderMode::reference)
    throw Error({.field = "--mode",
                 .expected = "sampled when the scene turns interreflection on",
                 .got = "reference"},
                "the reference quadrature computes direct light only");
}

void print_render_summary(const nlohmann::json& out, const std::string& output) {
  fmt::print("{}", out["plan_text"].get<std::string>());
  const nlohmann::json& r = out["run"];
  fmt::print("rendered {}×{} at {} spp in {:.1f} s ({}), {:.2f} Mrays/s\n",
             out["camera"]["width_px"].get<std::size_t>(),
             out["camera"]["height_px"].get<std::size_t>(), r["spp"].get<std::size_t>(),
             r["elapsed_s"].get<double>(), r["stop_reason"].get<std::string>(),
             r["rays_per_s"].get<double>() / 1e6);
  for (const auto& [band, stats] : out["image"]["bands"].items())
    fmt::print("  {:<5} mean on vehicle {:.6g} {}, relative RMS error {:.3g}\n", band,
               stats["mean_radiance_on_vehicle"].get<double>(), stats["unit"].get<std::string>(),
               stats["relative_rms_error"].get<double>());
  if (out.contains("composite")) {
    const nlohmann::json& c = out["composite"];
    const nlohmann::json& m = c["metrics"];
    fmt::print("composite: vehicle at {:.1f} m, azimuth {:.2f}°",
               c["placement"]["slant_range_m"].get<double>(),
               c["placement"]["azimuth_deg"].get<double>());
    if (m.contains("angular_size_deg"))
      fmt::print(", {:.3f}° × {:.3f}°", m["angular_size_deg"]["width"].get<double>(),
                 m["angular_size_deg"]["height"].get<double>());
    fmt::print("\n");
    if (m.contains("contrast"))
      for (const auto& [band, v] : m["contrast"].items())
        if (v["weber_contrast"].is_number())
          fmt::print("  {:<5} contrast with the background {:+.3f}\n", band,
                     v["weber_contrast"].get<double>());
    fmt::print("wrote {}/composite/composite.png\n", output);
  }
  fmt::print("wrote {}\n", output);
}

void run_render(const GlobalOptions& options, const RenderArgs& a) {
  render::SceneDescription d = render::read_scene_file(a.scene);
  apply_overrides(d, a);
  if (a.plan) {
    std::optional<composite::CompositeJob> job;
    if (d.composite) {
      job.emplace(composite::CompositeJob::prepare(d));
      d = job->render_description();
    }
    const auto planned = render::LoadedScene::load(d, true, /*check_inputs=*/true);
    nlohmann::json out{
        {"scene", a.scene}, {"plan", planned->plan().to_json()}, {"facts", planned->facts()}};
    render::ScenePlan composite_plan;
    if (job) {
      composite_plan.entries = job->plan();
      out["composite_plan"] = composite_plan.to_json();
      out["placement"] = job->placement_json();
    }
    print_result(options, out, [&] {
      fmt::print("{}", planned->plan().to_text());
      if (job)
        fmt::print("compositing:\n{}", composite_plan.to_text());
    });
    return;
  }
  if (a.output.empty())
    throw Error({.field = "-o", .expected = "an output directory"}, "no output directory given");
  if (!a.save_field.empty() && d.composite)
    throw Error({.field = "--save-field", .expected = "a scene without [composite]"},
                "--save-field is for plain renders");
  if (!a.save_field.empty()) {
    const auto loaded = render::LoadedScene::load(d, false);
    const render::EnvironmentLight* field = loaded->visible_field();
    if (field == nullptr)
      throw Error({.field = "--save-field", .expected = "visible bands in the scene"},
                  "no visible field");
    std::vector<image::BandInfo> bands;
    for (std::size_t i = 0; i < field->band_count(); ++i)
      bands.push_back({.name = loaded->plan().bands[i]});
    image::write_exr(a.save_field, field->to_image(bands), image::ExrLayout::plain);
  }
  nlohmann::json out = render_scene(d, a.output, !options.json && isatty(fileno(stderr)) != 0);
  print_result(options, out, [&] { print_render_summary(out, a.output); });
}

struct ModelArgs {
  std::string output, camouflage;
  std::size_t triangles = 20000, size = 512;
  std::uint64_t seed = 1;
};

void run_model(const GlobalOptions& options, const ModelArgs& a) {
  const auto subdivisions = geometry::tank_subdivisions_for(a.triangles);
  const geometry::Mesh mesh = geometry::make_tank_model({.subdivisions = subdivisions});
  geometry::write_ply_binary(a.output, mesh);
  nlohmann::json out{{"mesh", a.output},
                     {"triangles", mesh.triangle_count()},
                     {"vertices", mesh.positions_m.size()},
                     {"subdivisions", subdivisions},
                     {"materials", mesh.materials},
                     {"volume_m3", geometry::signed_volume_m3(mesh)}};
  if (!a.camouflage.empty()) {
    const geometry::CoatingMap map = geometry::make_camouflage_map(a.size, a.seed);
    map.write_png(a.camouflage);
    out["camouflage"] = {
        {"file", a.camouflage}, {"size_px", a.size}, {"index_fractions", map.index_fractions()}};
  }
  print_result(options, out, [&] {
    fmt::print("wrote {}: {} triangles, materials {}\n", a.output, mesh.triangle_count(),
               fmt::join(mesh.materials, ", "));
    if (!a.camouflage.empty())
      fmt::print("wrote {}\n", a.camouflage);
  });
}
}  // namespace

nlohmann::json render_scene(render::SceneDescription d, const fs::path& output, bool progress) {
  const report::Stopwatch clock;
  // With [composite], the at-range camera and the placement decide the render's camera.
  std::optional<composite::CompositeJob> job;
  if (d.composite) {
    job.emplace(composite::CompositeJob::prepare(d));
    d = job->render_description();
  }
  const double prepare_s = clock.elapsed_s();
  render::check_output_dir(output);  // before the work: a full folder is refused at once
  const auto loaded = render::LoadedScene::load(d, false);
  const double load_s = clock.elapsed_s() - prepare_s;
  render::RenderSettings settings = d.settings;
  settings.progress = progress;
  const render::RenderResult result = render::render(loaded->scene(), loaded->camera(), settings);
  // Everything is written into a staging folder that is renamed into place at the end, so
  // a failure leaves no partial set of files under the output name.
  double composite_s = 0;
  render::ExtraOutputs extra;
  if (job)
    extra = [&](const fs::path& staging, nlohmann::json& summary) {
      const report::Stopwatch composite_clock;
      summary["composite"] = job->finish(*loaded, result, staging, d.settings.threads);
      composite_s = composite_clock.elapsed_s();
    };
  const double before_write_s = clock.elapsed_s();
  render::OutputFiles files = render::write_render_outputs_staged(output, *loaded, result, extra);
  nlohmann::json out = files.summary;
  out["output"] = output.string();
  const double total_s = clock.elapsed_s();
  // By stage: the compositing job's placement (reads the bundle's header and the at-range
  // frame), loading (bundle map, mesh, BVH, coatings), the render's setup (the control
  // variate's table) and its sample passes, the compositing after the render, and writing.
  out["timings_s"] = {{"prepare", prepare_s},
                      {"load", load_s},
                      {"render_setup", result.setup_s},
                      {"render_sampling", result.sampling_s},
                      {"render", result.elapsed_s},
                      {"composite", composite_s},
                      {"write", total_s - before_write_s - composite_s},
                      {"total", total_s}};
  // render.json keeps them too (rewritten whole, atomically, in the finished folder).
  nlohmann::json on_disk = files.summary;
  on_disk["timings_s"] = out["timings_s"];
  write_file_atomically(files.dir / "render.json", on_disk.dump(2) + "\n");
  std::string text = loaded->plan().to_text();
  if (job) {
    render::ScenePlan composite_plan;
    composite_plan.entries = job->plan();
    text += "compositing:\n" + composite_plan.to_text();
  }
  out["plan_text"] = text;
  return out;
}

void add_render_commands(CLI::App& app, const GlobalOptions& options) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* r = app.add_subcommand("render",
                                   "Render a vehicle lit by a bundle, optionally inserted into its "
                                   "at-range photograph (scene file: docs/formats/scene-file.md)");
  r->add_option("scene", a->scene, "Scene file (TOML)")->required();
  r->add_option("-o,--output", a->output, "Output directory to create (not needed with --plan)");
  r->add_flag("--plan", a->plan, "Print what will be computed and what is left out, and stop");
  r->add_option("--spp", a->spp, "Samples per pixel at most")->check(CLI::Range(1, 1 << 20));
  r->add_option(
       "--time", a->time_s,
       "Stop after the pass that crosses this many seconds (lifts the spp cap unless --spp)")
      ->check(CLI::PositiveNumber);
  r->add_option("--target-error", a->target_error,
                "Stop when every band's relative RMS error is below this")
      ->check(CLI::Range(1e-9, 1.0));
  r->add_option("--mode", a->mode, "sampled (Monte Carlo) or reference (deterministic quadrature)")
      ->check(CLI::IsMember({"sampled", "reference"}));
  r->add_option("--seed", a->seed, "Random seed: different seeds give independent images")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1'000'000'000}));
  r->add_option("--save-field", a->save_field,
                "Also write the visible field as used (sun disk taken out) to this EXR (for other "
                "renderers)");
  r->add_option("--threads", a->threads, "Worker threads (0: all cores)")
      ->each([a](const std::string&) { a->threads_given = true; });
  r->callback([&options, a] { run_render(options, *a); });

  auto m = std::make_shared<ModelArgs>();
  CLI::App* model = app.add_subcommand("model", "Write a built-in vehicle model");
  CLI::App* tank =
      model->add_subcommand("tank", "The built-in main-battle-tank-like mesh (binary PLY)");
  model->require_subcommand(1);
  tank->add_option("-o,--output", m->output, "PLY file to write")->required();
  tank->add_option("--triangles", m->triangles, "At least this many triangles")
      ->check(CLI::Range(100, 100'000'000));
  tank->add_option("--camouflage", m->camouflage,
                   "Also write the camouflage coating map (PNG of indices 0, 1, 2)");
  tank->add_option("--size", m->size, "Camouflage map size in pixels")->check(CLI::Range(16, 8192));
  tank->add_option("--seed", m->seed, "Camouflage pattern seed");
  tank->callback([&options, m] { run_model(options, *m); });
}

}  // namespace rv::cli

// rview batch BATCH.toml -o DIR [--spp N] [--time S] [--target-error E] [--jobs N] [--threads N]
//   [--seed S] [--json]
// Issue 11: one scene expanded over coatings × ranges × bundles (docs/formats/batch-file.md)
// into a numbered image set: DIR/<id>_<names>/ holds each item's scene.toml and its render
// (render/, with composite/ when the scene inserts into the at-range photograph),
// DIR/images/<id>.png the item's picture, and DIR/manifest.{json,csv} every item with its
// settings, status, files and numbers. The manifest is rewritten after every item, so a
// stopped batch still has a whole one; a failed item is recorded with its message and the
// batch goes on (exit status 1 if any failed). Items run --jobs at a time (default: one per CPU
// the process may use, issue 21), each with --threads threads (default: the CPUs shared out);
// every image depends only on its scene and seed, so the outputs are the same for any split.
#include <spdlog/fmt/fmt.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>

#include "cli_support.hpp"
#include "render_scene.hpp"
#include "rv/batch/batch_file.hpp"
#include "rv/batch/expand.hpp"
#include "rv/batch/item_scene.hpp"
#include "rv/batch/manifest.hpp"
#include "rv/batch/rebase_paths.hpp"
#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/core/parallel_for.hpp"
#include "rv/render/integrator.hpp"
#include "rv/render/scene_file.hpp"
#include "rv/report/stopwatch.hpp"

namespace rv::cli {
namespace {
namespace fs = std::filesystem;

// The scene keys that hold paths (scene_file.cpp), re-anchored in each item's folder.
const std::vector<std::string> kPathKeys{"bundle",
                                         "coatings",
                                         "colour_calibration",
                                         "vehicle.mesh",
                                         "vehicle.camouflage.map",
                                         "vehicle.temperature_file",
                                         "bands.lwir.sky_map",
                                         "composite.vegetation_mask"};

struct BatchArgs {
  std::string batch, output;
  std::size_t spp = 0;
  double time_s = 0, target_error = 0;
  unsigned threads = 0, jobs = 0;
  bool threads_given = false;
  std::int64_t seed = -1;
};

// What a perception study reads per item: placement, size, contrast, the render's error.
nlohmann::json item_numbers(const nlohmann::json& summary) {
  nlohmann::json n = nlohmann::json::object();
  for (const auto& [band, stats] : summary["image"]["bands"].items())
    if (stats["relative_rms_error"].is_number())
      n["render_relative_error"][band] = stats["relative_rms_error"];
  if (summary.contains("composite")) {
    const nlohmann::json& c = summary["composite"];
    n["range_m"] = c["placement"]["slant_range_m"];
    n["azimuth_deg"] = c["placement"]["azimuth_deg"];
    const nlohmann::json& m = c["metrics"];
    if (m.contains("angular_size_deg"))
      n["angular_size_deg"] = m["angular_size_deg"];
    if (m.contains("area_deg2"))
      n["area_deg2"] = m["area_deg2"];
    if (m.contains("contrast"))
      for (const auto& [band, v] : m["contrast"].items())
        if (v["weber_contrast"].is_number())
          n["contrast"][band] = v["weber_contrast"];
    // The error budget (error_budget.hpp): per band and the luminance Y, the contrast's σ and
    // each term's (terms not evaluated are left out: the manifest holds numbers only).
    if (c.contains("error_budget"))
      for (const auto& [band, budget] : c["error_budget"].items()) {
        if (!budget.is_object() || !budget.contains("contrast"))
          continue;
        const nlohmann::json& contrast = budget["contrast"];
        if (band == "Y" && contrast["value"].is_number())
          n["contrast"]["Y"] = contrast["value"];
        if (contrast["sigma"].is_number())
          n["contrast_sigma"][band] = contrast["sigma"];
        if (contrast.contains("terms"))
          for (const auto& [term, sigma] : contrast["terms"].items())
            if (sigma.is_number())
              n["contrast_budget"][band][term] = sigma;
        n["error_budget_complete"][band] = budget.value("complete", false);
      }
    if (c.contains("atmosphere") && c["atmosphere"].contains("at_vehicle_range"))
      for (const auto& [band, v] : c["atmosphere"]["at_vehicle_range"].items())
        n["transmittance"][band] = v["transmittance"];
  }
  // Where the item's time went, by stage (render_scene's timings_s).
  if (summary.contains("timings_s"))
    for (const auto& [stage, seconds] : summary["timings_s"].items())
      if (seconds.is_number() && std::isfinite(seconds.get<double>()))
        n["seconds"][stage] = seconds;
  return n;
}

void run_batch(const GlobalOptions& options, const BatchArgs& a) {
  if (a.output.empty())
    throw Error({.field = "-o", .expected = "an output directory"}, "no output directory given");
  const batch::BatchFile file = batch::read_batch_file(a.batch);
  const std::vector<batch::BatchItem> items = batch::expand(file);
  const fs::path out(a.output);
  if (fs::exists(out) && !(fs::is_directory(out) && fs::is_empty(out)))
    throw Error({.file = a.output, .expected = "a new or empty folder"},
                "the batch's output folder already holds files");
  fs::create_directories(out / "images");
  std::vector<batch::ItemResult> results(items.size());
  batch::write_manifest(out, file, items, results);
  // Items in parallel, one per CPU by default; each item's threads share the rest out.
  const unsigned cpus = available_cpus();
  const unsigned jobs = std::max(
      1u, std::min<unsigned>(a.jobs > 0 ? a.jobs : cpus, static_cast<unsigned>(items.size())));
  const unsigned item_threads = a.threads_given ? a.threads : std::max(1u, cpus / jobs);
  // A progress bar only when one item runs at a time (bars of parallel items would interleave).
  const bool progress = jobs == 1 && !options.json && isatty(fileno(stderr)) != 0;
  std::mutex mutex;  // the manifest, `results`, the counters and stderr
  std::size_t failed = 0, started = 0;
  const report::Stopwatch clock;
  parallel_for(items.size(), jobs, [&](std::size_t i) {
    const batch::BatchItem& item = items[i];
    const fs::path folder = out / item.folder;
    {
      const std::lock_guard<std::mutex> lock(mutex);
      ++started;
      if (!options.json)
        fmt::print(stderr, "[{}/{}] {}\n", started, items.size(), item.folder);
    }
    batch::ItemResult r;
    try {
      fs::create_directories(folder);
      batch::BatchItem anchored = item;
      batch::rebase_relative_paths(anchored.scene, kPathKeys, file.scene_file.parent_path(), folder,
                                   {"builtin"});
      write_file_atomically(folder / "scene.toml", batch::item_scene_toml(file, anchored, folder));
      render::SceneDescription d = render::read_scene_file(folder / "scene.toml");
      if (a.spp > 0)
        d.settings.max_spp = a.spp;
      if (a.time_s > 0)
        d.settings.time_limit_s = a.time_s;
      if (a.target_error > 0)
        d.settings.target_error = a.target_error;
      // Asked for a time or an error, that decides (as `rview render`): the cap is lifted.
      if ((a.time_s > 0 || a.target_error > 0) && a.spp == 0)
        d.settings.max_spp = render::kLiftedSampleCap;
      d.settings.threads = item_threads;
      if (a.seed >= 0)
        d.settings.seed = static_cast<std::uint64_t>(a.seed);
      const nlohmann::json summary = render_scene(d, folder / "render", progress);
      r.outputs["scene"] = item.folder + "/scene.toml";
      r.outputs["render_json"] = item.folder + "/render/render.json";
      r.outputs["render_exr"] = item.folder + "/render/render.exr";
      const bool composite = summary.contains("composite");
      const fs::path picture =
          folder / "render" / (composite ? "composite/composite.png" : "render.png");
      if (composite) {
        r.outputs["composite_png"] = item.folder + "/render/composite/composite.png";
        r.outputs["composite_exr"] = item.folder + "/render/composite/composite.exr";
        r.outputs["background_png"] = item.folder + "/render/composite/background.png";
        r.outputs["composite_json"] = item.folder + "/render/composite/composite.json";
      }
      if (fs::exists(picture)) {
        fs::copy_file(picture, out / "images" / (item.id + ".png"));
        r.outputs["image"] = "images/" + item.id + ".png";
      }
      r.numbers = item_numbers(summary);
      r.status = batch::ItemStatus::ok;
      batch::check_item_result(r, item.id);
    } catch (const std::exception& e) {
      r = batch::ItemResult{.status = batch::ItemStatus::failed, .message = e.what()};
      const std::lock_guard<std::mutex> lock(mutex);
      ++failed;
      if (!options.json)
        fmt::print(stderr, "  item {} failed: {}\n", item.id, e.what());
    }
    const std::lock_guard<std::mutex> lock(mutex);
    results[i] = std::move(r);
    batch::write_manifest(out, file, items, results);
  });
  const double wall_s = clock.elapsed_s();
  const nlohmann::json report{
      {"batch", a.batch},
      {"output", a.output},
      {"items", items.size()},
      {"failed", failed},
      {"jobs", jobs},
      {"threads_per_item", item_threads},
      {"wall_s", wall_s},
      {"manifest", {(out / "manifest.json").string(), (out / "manifest.csv").string()}}};
  print_result(options, report, [&] {
    fmt::print(
        "batch '{}': {} items ({} at a time, {} thread(s) each) in {:.1f} s, {} failed; manifest "
        "{}/manifest.csv "
        "(and .json), images in {}/images\n",
        file.name, items.size(), jobs, item_threads, wall_s, failed, a.output, a.output);
  });
  if (failed > 0)
    throw Error({.file = (out / "manifest.csv").string()},
                std::to_string(failed) + " item(s) failed (see the manifest)");
}

}  // namespace

void add_batch_command(CLI::App& app, const GlobalOptions& options) {
  auto a = std::make_shared<BatchArgs>();
  CLI::App* b = app.add_subcommand(
      "batch", "Render a batch: one scene over coatings × ranges × bundles, with a manifest");
  b->add_option("batch", a->batch, "Batch file (TOML, docs/formats/batch-file.md)")->required();
  b->add_option("-o,--output", a->output, "Output directory to create")->required();
  b->add_option("--spp", a->spp, "Samples per pixel at most, for every item")
      ->check(CLI::Range(1, 1 << 20));
  b->add_option("--time", a->time_s,
                "Per item: stop after the pass that crosses this many seconds (lifts the spp cap "
                "unless --spp)")
      ->check(CLI::PositiveNumber);
  b->add_option("--target-error", a->target_error,
                "Per item: stop when every band's relative RMS error is below this (lifts the spp "
                "cap unless --spp)")
      ->check(CLI::Range(1e-9, 1.0));
  b->add_option("--jobs", a->jobs,
                "Items rendered at once (default: one per CPU this process may use)")
      ->check(CLI::Range(1, 1024));
  b->add_option("--seed", a->seed, "Random seed for every item")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1'000'000'000}));
  b->add_option("--threads", a->threads,
                "Threads per item (default: the CPUs shared out among the jobs)")
      ->each([a](const std::string&) { a->threads_given = true; });
  b->callback([&options, a] { run_batch(options, *a); });
}

}  // namespace rv::cli

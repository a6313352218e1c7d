// build_run_report (rv/report/run_report.hpp): the sections in the order a reader of the
// main job wants them (the picture first, then where its light came from, the calibrations,
// the errors against time, the validations and the timings), and the three sections about
// the render itself: the composite, the render outputs and the stage timings.
#include "rv/report/run_report.hpp"

#include <string>
#include <utility>

#include "run_report_support.hpp"
#include "rv/core/build_info.hpp"

namespace rv::report {
namespace detail {

HtmlSection composite_section(const RunFolder& run) {
  HtmlSection section{.heading = "Composite: the vehicle inserted into the at-range image",
                      .id = "composite"};
  // Every render of the run with a [composite] table: render/NAME/composite/composite.json.
  const auto composites = run.find_files([](const std::string& name) {
    return name.starts_with("render/") && name.ends_with("/composite/composite.json");
  });
  const auto manifests =
      run.find_files([](const std::string& name) { return name.ends_with("/manifest.csv"); });
  if (composites.empty() && manifests.empty()) {
    mark_missing(section, "render/*/composite/composite.json");
    return section;
  }
  for (const auto& file : composites) {
    const std::string folder = file.substr(0, file.size() - std::string("composite.json").size());
    section.subheading(file);
    add_image(section, run, folder + "composite.png",
              "The composite (sRGB preview of composite.exr)");
    if (run.exists(folder + "background.png"))
      add_image(section, run, folder + "background.png",
                "The photograph alone on the same grid (vehicle absent)");
    if (run.exists(folder + "composite.exr"))
      section.paragraph("Band radiance of the composite: " + run.href(folder + "composite.exr") +
                        ".");
    const auto facts = run.load(file);
    // The composite's report is shown as it is, whatever its keys (placement, range, angular
    // size, contrast per band, atmosphere fit, shadow ratios): nothing here restates a number.
    add_json_tables(section, *facts, "composite.json");
    // The demo's comparison of the fit with the virtual rig's truth, when the run made one.
    if (const auto truth =
            run.load(folder.substr(0, folder.size() - std::string("composite/").size()) +
                     "atmosphere-vs-truth.json"))
      add_json_tables(section, *truth, "atmosphere-vs-truth.json");
  }
  // A batch of the run (rview batch): its manifest and numbered images.
  for (const auto& manifest : manifests) {
    const std::string folder =
        manifest.substr(0, manifest.size() - std::string("manifest.csv").size());
    section.subheading("Batch " + folder);
    section.paragraph("Manifest: " + run.href(manifest) + " and " +
                      run.href(folder + "manifest.json") + ".");
    for (const auto& image : run.find_files([&](const std::string& name) {
           return name.starts_with(folder + "images/") && name.ends_with(".png");
         }))
      add_image(section, run, image, image);
  }
  return section;
}

HtmlSection render_section(const RunFolder& run) {
  HtmlSection section{.heading = "Render outputs", .id = "render"};
  const auto renders = run.find_files([](const std::string& name) {
    return name.starts_with("render/") && name.ends_with("/render.json");
  });
  if (renders.empty()) {
    mark_missing(section, "render/*/render.json");
    return section;
  }
  for (const auto& file : renders) {
    const std::string folder = file.substr(0, file.size() - std::string("render.json").size());
    const auto r = run.load(file);
    section.subheading(file);
    const bool calibrated =
        r->contains("files") && (*r)["files"].contains("srgb") &&
        (*r)["files"]["srgb"].is_object() &&
        !(*r)["files"]["srgb"].value("colour_calibration", nlohmann::json()).is_null();
    add_image(section, run, folder + "render.png",
              std::string(calibrated ? "Visible bands through the colour calibration ("
                                     : "Visible bands R, G, B on a fixed scale: display white is a "
                                       "white Lambertian facet facing up "
                                       "under the bundle's light (") +
                  folder + "render.png)");
    if (run.exists(folder + "apparent-temperature.png"))
      add_image(section, run, folder + "apparent-temperature.png",
                "LWIR apparent temperature, range " +
                    cell(*r, {"files", "apparent_temperature", "png_range_k"}) + " K");
    section.table(
        {.caption = "Run",
         .header = {"quantity", "value"},
         .rows = {{"mode", cell(*r, {"run", "mode"})},
                  {"samples per pixel", cell(*r, {"run", "spp"})},
                  {"rays traced", cell(*r, {"run", "rays_traced"})},
                  {"rays per second", cell(*r, {"run", "rays_per_s"})},
                  {"elapsed (s)", cell(*r, {"run", "elapsed_s"})},
                  {"stop reason", cell(*r, {"run", "stop_reason"})},
                  {"triangles", cell(*r, {"facts", "triangles"})},
                  {"pixels covered by the vehicle", cell(*r, {"image", "covered_pixels"})},
                  {"LWIR mean apparent temperature (K)",
                   cell(*r, {"image", "lwir_mean_apparent_temperature_k"})}}});
    HtmlTable bands{.caption = "Per band, on the vehicle",
                    .header = {"band", "mean radiance", "unit", "estimated relative RMS error"}};
    if (const json* b = find(*r, {"image", "bands"}); b != nullptr && b->is_object())
      for (const auto& [name, band] : b->items())
        bands.rows.push_back({name, cell(band, {"mean_radiance_on_vehicle"}), cell(band, {"unit"}),
                              cell(band, {"relative_rms_error"})});
    section.table(std::move(bands));
    for (const char* part : {"computed", "left_out"}) {
      HtmlTable plan{.caption = std::string("Plan: ") +
                                (std::string(part) == "computed" ? "computed" : "left out"),
                     .header = {"stage", "why"}};
      if (const json* stages = find(*r, {"plan", part}); stages != nullptr && stages->is_array())
        for (const auto& s : *stages)
          plan.rows.push_back({cell(s, {"stage"}), cell(s, {"reason"})});
      section.table(std::move(plan));
    }
  }
  return section;
}

HtmlSection timings_section(const RunFolder& run) {
  HtmlSection section{.heading = "Timings per stage", .id = "timings"};
  const auto stages = run.load("stages.json");
  if (!stages) {
    mark_missing(section, "stages.json");
    return section;
  }
  HtmlTable table{.caption = "stages.json (" + cell(*stages, {"schema"}) + ")",
                  .header = {"stage", "seconds", "detail"}};
  double total_s = 0.0;
  bool all_timed = true;
  if (const json* list = find(*stages, {"stages"}); list != nullptr && list->is_array()) {
    for (const auto& stage : *list) {
      const auto seconds = number_at(find(stage, {"seconds"}));
      if (seconds)
        total_s += *seconds;
      else
        all_timed = false;
      table.rows.push_back(
          {cell(stage, {"name"}), cell(stage, {"seconds"}), cell(stage, {"detail"})});
    }
  }
  // The total is the sum of the listed stages; a stage without a time makes it a lower bound.
  if (!table.rows.empty())
    table.rows.push_back(
        {all_timed ? "total" : "total (stages with a time)", format_report_number(total_s), ""});
  else
    section.paragraph("stages.json lists no stages.");
  section.table(std::move(table));
  return section;
}

}  // namespace detail

HtmlDocument build_run_report(const std::filesystem::path& run_dir,
                              const std::filesystem::path& report_dir) {
  const detail::RunFolder run(run_dir, report_dir);
  HtmlDocument document{.title = "RenderView run report: " + run_dir.filename().string()};
  if (document.title.ends_with(": "))
    document.title += run_dir.string();
  HtmlSection about{.heading = "About this report", .id = "about"};
  about.paragraph(
      "Built by rview " + std::string(build_info::version) + " (" + build_info::git_describe +
      ") from the run folder " + run_dir.string() +
      ". Every number below is read from that run's files, named in each table; a section "
      "whose files are missing says so (docs/formats/demo-report.md).");
  document.sections.push_back(std::move(about));
  document.sections.push_back(detail::composite_section(run));
  document.sections.push_back(detail::render_section(run));
  document.sections.push_back(detail::sphere_section(run));
  document.sections.push_back(detail::colour_calibration_section(run));
  document.sections.push_back(detail::sensor_calibration_section(run));
  document.sections.push_back(detail::mirror_calibration_section(run));
  document.sections.push_back(detail::convergence_section(run));
  document.sections.push_back(detail::validation_section(run));
  document.sections.push_back(detail::timings_section(run));
  return document;
}

}  // namespace rv::report

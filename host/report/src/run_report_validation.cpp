// The run report's error-against-time plots (every *convergence*.png of the run, with the
// headline numbers of its rv.convergence-report JSON: docs/formats/run-report.md) and the
// validations: the white furnace (docs/validation), the LWIR apparent temperatures against
// the physical ones, and the rendered ColorChecker against the photographed one (the seed's
// largest ΔE*ab of 10.2 is the number to beat).
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "run_report_support.hpp"
#include "rv/report/run_report.hpp"

namespace rv::report::detail {
namespace {

// The JSON beside a plot: NAME.json for NAME.png, or the report a suffixed plot belongs to
// ("convergence-bands.png" -> "convergence.json").
std::optional<std::string> json_of_plot(const RunFolder& run, const std::string& png) {
  const std::string stem = png.substr(0, png.size() - 4);
  if (run.exists(stem + ".json"))
    return stem + ".json";
  const auto at = stem.rfind("convergence");
  if (at != std::string::npos) {
    const std::string base = stem.substr(0, at + std::string("convergence").size()) + ".json";
    if (run.exists(base))
      return base;
  }
  return std::nullopt;
}

void add_convergence_tables(HtmlSection& section, const std::string& file, const json& report) {
  section.table({.caption = file,
                 .header = {"quantity", "value"},
                 .rows = {{"tool", cell(report, {"tool"})},
                          {"error measure", cell(report, {"error_measure"})},
                          {"parameter", cell(report, {"parameter_name"})}}});
  HtmlTable points{.caption = "Points: error against run time",
                   .header = {"setting", "parameter", "error", "run time (s)"}};
  if (const json* list = find(report, {"points"}); list != nullptr && list->is_array())
    for (const auto& p : *list)
      points.rows.push_back({cell(p, {"setting"}), cell(p, {"parameter"}), cell(p, {"error"}),
                             cell(p, {"run_time_s"})});
  section.table(std::move(points));
}

std::string largest_abs(const json* rows, std::string_view key) {
  std::optional<double> largest;
  if (rows != nullptr && rows->is_array())
    for (const auto& r : *rows)
      if (const auto v = number_at(find(r, {key})))
        largest = std::max(largest.value_or(0.0), std::abs(*v));
  return largest ? format_report_number(*largest) : std::string(kAbsent);
}

void add_furnace(HtmlSection& section, const json& furnace) {
  const json* rows = find(furnace, {"rows"});
  section.table(
      {.caption = "White furnace (render/furnace.json)",
       .header = {"quantity", "value"},
       .rows = {{"passed", cell(furnace, {"passed"})},
                {"field radiance", cell(furnace, {"field_radiance"})},
                {"largest sampled relative error", largest_abs(rows, "sampled_relative_error")},
                {"largest reference relative error", largest_abs(rows, "reference_relative_error")},
                {"image: largest relative error", cell(furnace, {"image", "max_relative_error"})},
                {"image: pixels checked", cell(furnace, {"image", "pixels_checked"})}}});
  HtmlTable table{.caption = "Furnace rows",
                  .header = {"reflectance", "view (deg)", "expected", "reference", "sampled",
                             "sampled relative error", "standard error", "samples", "passed"}};
  if (rows != nullptr && rows->is_array())
    for (const auto& r : *rows)
      table.rows.push_back(
          {cell(r, {"reflectance"}), cell(r, {"view_angle_deg"}), cell(r, {"expected"}),
           cell(r, {"reference"}), cell(r, {"sampled"}), cell(r, {"sampled_relative_error"}),
           cell(r, {"sampled_standard_error"}), cell(r, {"samples"}), cell(r, {"passed"})});
  section.table(std::move(table));
}

void add_thermal(HtmlSection& section, const json& thermal) {
  const json* rows = find(thermal, {"rows"});
  section.table({.caption = "LWIR apparent temperature (render/thermal.json)",
                 .header = {"quantity", "value"},
                 .rows = {{"passed", cell(thermal, {"passed"})},
                          {"band (µm)", cell(thermal, {"band_um"})},
                          {"signs as expected", cell(thermal, {"signs_as_expected"})},
                          {"largest |rendered − predicted| (K)", largest_abs(rows, "error_k")}}});
  HtmlTable table{.caption = "Thermal rows",
                  .header = {"coating", "facet", "method", "view (deg)", "sky (K)", "ground (K)",
                             "physical (K)", "predicted (K)", "rendered ± σ (K)", "error (K)",
                             "tolerance (K)", "passed"}};
  if (rows != nullptr && rows->is_array())
    for (const auto& r : *rows)
      table.rows.push_back({cell(r, {"coating"}), cell(r, {"facet"}), cell(r, {"method"}),
                            cell(r, {"view_angle_deg"}), cell(r, {"sky_k"}), cell(r, {"ground_k"}),
                            cell(r, {"physical_k"}), cell(r, {"predicted_k"}),
                            cell_with_sigma(find(r, {"rendered_k"}), find(r, {"rendered_sigma_k"})),
                            cell(r, {"error_k"}), cell(r, {"tolerance_k"}), cell(r, {"passed"})});
  section.table(std::move(table));
}

void add_error_estimate(HtmlSection& section, const RunFolder& run, const json& v) {
  HtmlTable table{.caption =
                      "The render's stated error against independent seeds "
                      "(render/error-estimate/error-estimate.json)",
                  .header = {"scene", "spp", "seeds", "predicted", "measured", "± (jackknife)",
                             "ratio", "s²/n said", "passed"}};
  if (const json* rows = find(v, {"rows"}); rows != nullptr && rows->is_array())
    for (const auto& r : *rows)
      table.rows.push_back({cell(r, {"scene"}), cell(r, {"spp"}), cell(r, {"seeds"}),
                            cell(r, {"predicted_relative_error"}),
                            cell(r, {"measured_relative_error"}), cell(r, {"measured_sigma"}),
                            cell(r, {"ratio"}), cell(r, {"independent_samples_prediction"}),
                            cell(r, {"passed"})});
  section.table(std::move(table));
  section.paragraph("Criterion: " + cell(v, {"criterion"}) + ", tolerance " +
                    cell(v, {"tolerance"}) + "; passed: " + cell(v, {"passed"}) + ".");
  add_image(section, run, "render/error-estimate/error-estimate.png",
            "Predicted against measured relative error");
}

void add_colorchecker(HtmlSection& section, const json& validation) {
  const json* renders = find(validation, {"renders"});
  HtmlTable summary{
      .caption = "Rendered against photographed ColorChecker (colorchecker/validation.json)",
      .header = {"render", "mean ΔE*ab", "median", "p95", "largest", "largest at patch"}};
  std::vector<std::string> variants;
  if (renders != nullptr && renders->is_object())
    for (const auto& [name, r] : renders->items()) {
      variants.push_back(name);
      summary.rows.push_back({name, cell(r, {"mean_delta_e_ab"}), cell(r, {"median_delta_e_ab"}),
                              cell(r, {"p95_delta_e_ab"}), cell(r, {"largest_delta_e_ab"}),
                              cell(r, {"largest_patch"})});
    }
  section.table(std::move(summary));
  section.paragraph("Passed: " + cell(validation, {"passed"}) + "; target largest ΔE*ab " +
                    cell(validation, {"target_largest_delta_e_ab"}) +
                    "; the seed's largest ΔE*ab " + cell(validation, {"seed_largest_delta_e_ab"}) +
                    ".");
  // Per patch, one column per render variant (the patches listed by the first variant).
  HtmlTable per_patch{.caption = "ΔE*ab per patch", .header = {"patch", "name"}};
  for (const auto& v : variants)
    per_patch.header.push_back(v);
  const json* first = variants.empty() ? nullptr : find(*renders, {variants.front(), "patches"});
  if (first != nullptr && first->is_array())
    for (std::size_t i = 0; i < first->size(); ++i) {
      std::vector<std::string> row{cell((*first)[i], {"patch"}), cell((*first)[i], {"name"})};
      for (const auto& v : variants) {
        const json* list = find(*renders, {v, "patches"});
        row.push_back(list != nullptr && list->is_array() && i < list->size()
                          ? cell((*list)[i], {"delta_e_ab"})
                          : std::string(kAbsent));
      }
      per_patch.rows.push_back(std::move(row));
    }
  section.table(std::move(per_patch));
}

}  // namespace

HtmlSection convergence_section(const RunFolder& run) {
  HtmlSection section{.heading = "Error against run time", .id = "convergence"};
  const auto plots = run.find_files([](const std::string& name) {
    const auto slash = name.rfind('/');
    const std::string base = slash == std::string::npos ? name : name.substr(slash + 1);
    return base.find("convergence") != std::string::npos && base.ends_with(".png");
  });
  if (plots.empty())
    mark_missing(section, "*convergence*.png");
  for (const auto& png : plots) {
    section.image(run.href(png), png);
    if (const auto file = json_of_plot(run, png)) {
      add_convergence_tables(section, *file, *run.load(*file));
    } else {
      section.paragraph("No convergence report (JSON) beside this plot.");
    }
  }
  return section;
}

HtmlSection validation_section(const RunFolder& run) {
  HtmlSection section{.heading = "Validation", .id = "validation"};
  if (const auto furnace = run.load("render/furnace.json"))
    add_furnace(section, *furnace);
  else
    mark_missing(section, "render/furnace.json");
  if (const auto thermal = run.load("render/thermal.json"))
    add_thermal(section, *thermal);
  else
    mark_missing(section, "render/thermal.json");
  if (const auto estimate = run.load("render/error-estimate/error-estimate.json"))
    add_error_estimate(section, run, *estimate);
  else
    mark_missing(section, "render/error-estimate/error-estimate.json");
  add_image(section, run, "colorchecker/side-by-side.png",
            "Each patch: rendered (left half) and photographed (right half), refined responses");
  if (const auto checker = run.load("colorchecker/validation.json"))
    add_colorchecker(section, *checker);
  else
    mark_missing(section, "colorchecker/validation.json");
  return section;
}

}  // namespace rv::report::detail

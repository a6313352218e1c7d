// The run report's calibration sections: the colour calibration's ΔE per ColorChecker patch
// and its summaries (docs/formats/colour-calibration.md), photon transfer (EMVA 1288 Release
// 3.1; docs/formats/ptc-statistics.md) and the radiometric fits (docs/formats/
// radiometric-calibration.md), and the mirror and orientation fits (docs/formats/
// mirror-calibration.md, mirror-orientation.md), each value with its standard uncertainty.
#include <map>
#include <string>
#include <utility>

#include "run_report_support.hpp"

namespace rv::report::detail {
namespace {

// mean / median / p95 / max of a {count, mean, median, p95, max} summary object.
std::vector<std::string> summary_cells(const json& model,
                                       std::initializer_list<std::string_view> path) {
  const json* s = find(model, path);
  if (s == nullptr)
    return {std::string(kAbsent), std::string(kAbsent), std::string(kAbsent), std::string(kAbsent)};
  return {cell(*s, {"mean"}), cell(*s, {"median"}), cell(*s, {"p95"}), cell(*s, {"max"})};
}

void add_colour_tables(HtmlSection& section, const json& colour) {
  HtmlTable models{
      .caption = "Colour models (colour.json models[]; models[0] is the one recommended)",
      .header = {"model", "fit", "ΔE00 mean", "median", "p95", "max", "leave-one-out ΔE00 mean",
                 "median", "p95", "max", "ΔE*ab mean", "median", "p95", "max"}};
  const json* list = find(colour, {"models"});
  if (list != nullptr && list->is_array()) {
    for (const auto& model : *list) {
      std::vector<std::string> row{cell(model, {"name"}), "training"};
      for (auto& c : summary_cells(model, {"training", "delta_e_00"}))
        row.push_back(std::move(c));
      for (auto& c : summary_cells(model, {"leave_one_out", "delta_e_00"}))
        row.push_back(std::move(c));
      for (auto& c : summary_cells(model, {"training", "delta_e_ab"}))
        row.push_back(std::move(c));
      models.rows.push_back(std::move(row));
    }
  }
  if (const json* peer = find(colour, {"peer"}); peer != nullptr) {
    std::vector<std::string> row{cell(*peer, {"name"}) + " (peer)", "training"};
    for (auto& c : summary_cells(*peer, {"training", "delta_e_00"}))
      row.push_back(std::move(c));
    for (auto& c : summary_cells(*peer, {"leave_one_out", "delta_e_00"}))
      row.push_back(std::move(c));
    for (auto& c : summary_cells(*peer, {"training", "delta_e_ab"}))
      row.push_back(std::move(c));
    models.rows.push_back(std::move(row));
  }
  section.table(std::move(models));

  if (list == nullptr || !list->is_array() || list->empty())
    return;
  const json& best = list->front();
  std::map<std::string, std::string> names;  // patch number -> name, from colour.json patches[]
  if (const json* patches = find(colour, {"patches"}); patches != nullptr && patches->is_array())
    for (const auto& p : *patches)
      names[cell(p, {"patch"})] = cell(p, {"name"});
  HtmlTable per_patch{.caption = "ΔE per patch, " + cell(best, {"name"}),
                      .header = {"patch", "name", "used in the fit", "ΔE00", "ΔE*ab",
                                 "leave-one-out ΔE00", "leave-one-out ΔE*ab"}};
  if (const json* patches = find(best, {"patches"}); patches != nullptr && patches->is_array())
    for (const auto& p : *patches) {
      const std::string number = cell(p, {"patch"});
      const auto name = names.find(number);
      per_patch.rows.push_back({number, name == names.end() ? std::string(kAbsent) : name->second,
                                cell(p, {"used"}), cell(p, {"delta_e_00"}), cell(p, {"delta_e_ab"}),
                                cell(p, {"loo_delta_e_00"}), cell(p, {"loo_delta_e_ab"})});
    }
  // The summary rows are the calibration's own statistics, not recomputed here.
  const char* labels[] = {"mean", "median", "p95", "max"};
  const auto e00 = summary_cells(best, {"training", "delta_e_00"});
  const auto eab = summary_cells(best, {"training", "delta_e_ab"});
  const auto l00 = summary_cells(best, {"leave_one_out", "delta_e_00"});
  const auto lab = summary_cells(best, {"leave_one_out", "delta_e_ab"});
  for (std::size_t i = 0; i < 4; ++i)
    per_patch.rows.push_back({labels[i], "", "", e00[i], eab[i], l00[i], lab[i]});
  section.table(std::move(per_patch));
}

void add_ptc_table(HtmlSection& section, const json& ptc) {
  HtmlTable table{
      .caption = "Photon transfer per channel (ptc.json, " + cell(ptc, {"standard"}) + ")",
      .header = {"channel", "system gain K (DN/e)", "temporal dark noise (DN)",
                 "temporal dark noise (e)", "saturation capacity (e)",
                 "linearity error min / max (%)"}};
  if (const json* channels = find(ptc, {"channels"}); channels != nullptr && channels->is_array())
    for (const auto& c : *channels) {
      const auto with_sigma = [&c](std::string_view name) {
        return cell_with_sigma(find(c, {"parameters", name, "value"}),
                               find(c, {"parameters", name, "sigma"}));
      };
      table.rows.push_back({cell(c, {"channel"}), with_sigma("system_gain_dn_per_e"),
                            with_sigma("temporal_dark_noise_dn"),
                            with_sigma("temporal_dark_noise_e"),
                            with_sigma("saturation_capacity_e"),
                            cell(c, {"parameters", "linearity_error_min_pct", "value"}) + " / " +
                                cell(c, {"parameters", "linearity_error_max_pct", "value"})});
    }
  section.table(std::move(table));
}

void add_radiometric_table(HtmlSection& section, const std::string& file, const json& calib) {
  HtmlTable table{.caption = file + " (reduced χ² " + cell(calib, {"fit", "reduced_chi_square"}) +
                             ", " + cell(calib, {"fit", "frames"}) + " frames)",
                  .header = {"channel", "responsivity (DN s⁻¹ per W m⁻² sr⁻¹ nm⁻¹)",
                             "black level (DN)", "dark current (DN/s)", "RMS relative residual"}};
  if (const json* channels = find(calib, {"channels"}); channels != nullptr && channels->is_array())
    for (const auto& c : *channels) {
      const auto with_sigma = [&c](std::string_view name) {
        return cell_with_sigma(find(c, {name, "value"}), find(c, {name, "sigma"}));
      };
      table.rows.push_back({cell(c, {"channel"}),
                            with_sigma("responsivity_dn_per_s_per_w_m2_sr_nm"),
                            with_sigma("black_level_dn"), with_sigma("dark_current_dn_per_s"),
                            cell(c, {"rms_residual_rel"})});
    }
  section.table(std::move(table));
}

void add_mirror_table(HtmlSection& section, const std::string& file, const json& mirror) {
  section.table(
      {.caption = file + " (" + cell(mirror, {"model_reference"}) + ")",
       .header = {"quantity", "value"},
       .rows = {
           {"reprojection RMS (px)", cell(mirror, {"rms_px"})},
           {"refined by the sun track, RMS (px)", cell(mirror, {"refined_by", "rms_px"})},
           {"reduced χ² (px²)", cell(mirror, {"reduced_chi_square_px2"})},
           {"corners", cell(mirror, {"corners"})},
           {"views used", find(mirror, {"views"}) && find(mirror, {"views"})->is_array()
                              ? std::to_string(find(mirror, {"views"})->size())
                              : std::string(kAbsent)},
           {"images rejected", find(mirror, {"rejected"}) && find(mirror, {"rejected"})->is_array()
                                   ? std::to_string(find(mirror, {"rejected"})->size())
                                   : std::string(kAbsent)},
           {"solver", cell(mirror, {"solver", "termination"})}}});
  HtmlTable intrinsics{.caption = "Intrinsics ± standard uncertainty",
                       .header = {"parameter", "value ± σ", "unit", "fixed"}};
  if (const json* params = find(mirror, {"intrinsics"}); params != nullptr && params->is_object())
    for (const auto& [name, p] : params->items())
      intrinsics.rows.push_back({name, cell_with_sigma(find(p, {"value"}), find(p, {"sigma"})),
                                 cell(p, {"unit"}), cell(p, {"fixed"})});
  section.table(std::move(intrinsics));
}

void add_orientation_table(HtmlSection& section, const std::string& file, const json& orient) {
  const auto angle = [&orient](std::string_view name) {
    const std::string key(name);
    return cell_with_sigma(find(orient, {"fit", key + "_deg"}),
                           find(orient, {"fit", key + "_sigma_deg"}));
  };
  section.table({.caption = file + " (" + cell(orient, {"fit", "method"}) + ")",
                 .header = {"quantity", "value"},
                 .rows = {{"heading (deg)", angle("heading")},
                          {"pitch (deg)", angle("pitch")},
                          {"roll (deg)", angle("roll")},
                          {"sun-track RMS (px)", cell(orient, {"fit", "rms_px"})},
                          {"largest residual (px)", cell(orient, {"fit", "max_px"})},
                          {"reduced χ²", cell(orient, {"fit", "reduced_chi_square"})},
                          {"sun elevation spread (deg)", cell(orient, {"fit", "spread_deg"})}}});
}

bool in_mirror_chain(const std::string& name, std::string_view prefix) {
  const std::string head = "mirror-chain/" + std::string(prefix);
  return name.starts_with(head) && name.ends_with(".json") &&
         name.find('/', head.size()) == std::string::npos;
}

}  // namespace

HtmlSection colour_calibration_section(const RunFolder& run) {
  HtmlSection section{.heading = "Calibration: colour (ColorChecker)", .id = "colour-calibration"};
  add_image(section, run, "colorchecker/report/checker-overlay.png",
            "The detected chart and its patch sampling areas");
  add_image(section, run, "colorchecker/report/checker-delta-e.png",
            "CIEDE2000 per patch: the recommended model (training and leave-one-out) and OpenCV's");
  if (const auto colour = run.load("colorchecker/colour.json")) {
    add_colour_tables(section, *colour);
  } else {
    mark_missing(section, "colorchecker/colour.json");
  }
  return section;
}

HtmlSection sensor_calibration_section(const RunFolder& run) {
  HtmlSection section{.heading = "Calibration: sensor (photon transfer, radiometric)",
                      .id = "sensor-calibration"};
  if (const auto ptc = run.load("ptc.json")) {
    add_ptc_table(section, *ptc);
  } else {
    mark_missing(section, "ptc.json");
  }
  for (const auto& plot : run.find_files([](const std::string& n) {
         return n.starts_with("ptc-report/") && n.ends_with(".png");
       }))
    section.image(run.href(plot), plot);
  const auto radiometric =
      run.find_files([](const std::string& n) { return in_mirror_chain(n, "calib-"); });
  for (const auto& file : radiometric)
    add_radiometric_table(section, file, *run.load(file));
  if (radiometric.empty())
    mark_missing(section, "mirror-chain/calib-*.json");
  return section;
}

HtmlSection mirror_calibration_section(const RunFolder& run) {
  HtmlSection section{.heading = "Calibration: mirrors and orientation",
                      .id = "mirror-calibration"};
  const auto mirrors =
      run.find_files([](const std::string& n) { return in_mirror_chain(n, "mirror-"); });
  for (const auto& file : mirrors)
    add_mirror_table(section, file, *run.load(file));
  if (mirrors.empty())
    mark_missing(section, "mirror-chain/mirror-*.json");
  const auto orientations =
      run.find_files([](const std::string& n) { return in_mirror_chain(n, "orient-"); });
  for (const auto& file : orientations)
    add_orientation_table(section, file, *run.load(file));
  if (orientations.empty())
    mark_missing(section, "mirror-chain/orient-*.json");
  return section;
}

}  // namespace rv::report::detail

// The run report's sphere section: the pictures of the measured radiation field and the
// bundle's closure numbers (docs/formats/bundle.md, docs/formats/sky-fill-report.md):
// horizontal irradiance with its standard uncertainty per band, the filled sphere against
// the clear-sky model, the sun and its fit, the stages that ran or were left out, and the
// mirror chain's own checks against the virtual rig's truth.
#include <string>
#include <utility>

#include "run_report_support.hpp"

namespace rv::report::detail {
namespace {

void add_bundle_tables(HtmlSection& section, const json& bundle) {
  HtmlTable irradiance{
      .caption = "Closure per band (bundle.json closure, closure.sky_fill.closure.bands)",
      .header = {"band", "centre (nm)", "horizontal irradiance ± σ", "clear-sky model",
                 "filled / model", "direct filled / model"}};
  const json* bands = find(bundle, {"bands"});
  const json* e = find(bundle, {"closure", "horizontal_irradiance"});
  const json* e_sigma = find(bundle, {"closure", "horizontal_irradiance_sigma"});
  if (bands != nullptr && bands->is_array()) {
    for (std::size_t k = 0; k < bands->size(); ++k) {
      const json& band = (*bands)[k];
      const std::string name = cell(band, {"name"});
      const json* value = e != nullptr && e->is_array() && k < e->size() ? &(*e)[k] : nullptr;
      const json* sigma = e_sigma != nullptr && e_sigma->is_array() && k < e_sigma->size()
                              ? &(*e_sigma)[k]
                              : nullptr;
      const json* model = find(bundle, {"closure", "sky_fill", "closure", "bands", name});
      irradiance.rows.push_back(
          {name, cell(band, {"centre_nm"}), cell_with_sigma(value, sigma),
           model ? cell(*model, {"ghi_model"}) : std::string(kAbsent),
           model ? cell(*model, {"ghi_filled_over_model"}) : std::string(kAbsent),
           model ? cell(*model, {"direct_filled_over_model"}) : std::string(kAbsent)});
    }
  }
  section.table(std::move(irradiance));
  section.paragraph("Unit: " + cell(bundle, {"closure", "sky_fill", "closure", "unit"}) + ".");

  HtmlTable seam{
      .caption = "Sky/ground seam agreement",
      .header = {"band", "pixels", "mean relative difference", "RMS relative difference"}};
  if (const json* rows = find(bundle, {"closure", "seam_agreement"});
      rows != nullptr && rows->is_array())
    for (const auto& r : *rows)
      seam.rows.push_back({cell(r, {"band"}), cell(r, {"pixels"}),
                           cell(r, {"mean_relative_difference"}),
                           cell(r, {"rms_relative_difference"})});
  section.table(std::move(seam));

  section.table(
      {.caption = "Sun and atmosphere",
       .header = {"quantity", "value"},
       .rows = {
           {"time (UTC)", cell(bundle, {"time", "utc"})},
           {"sun azimuth (deg)", cell(bundle, {"sun", "azimuth_deg"})},
           {"sun zenith (deg)", cell(bundle, {"sun", "zenith_deg"})},
           {"sun position model", cell(bundle, {"sun", "model"})},
           {"turbidity at 500 nm ± σ",
            cell_with_sigma(
                find(bundle, {"closure", "sky_fill", "atmosphere", "turbidity_500nm"}),
                find(bundle, {"closure", "sky_fill", "atmosphere", "turbidity_sigma"}))},
           {"turbidity source",
            cell(bundle, {"closure", "sky_fill", "atmosphere", "turbidity_source"})},
           {"clear-sky model", cell(bundle, {"closure", "sky_fill", "atmosphere", "model"})}}});

  HtmlTable sun{
      .caption = "Sun disk and aureole fit per band",
      .header = {"band", "mean disk radiance", "relative uncertainty", "rendered / model",
                 "aureole amplitude at 1°", "aureole exponent", "aureole RMS log residual"}};
  if (bands != nullptr && bands->is_array())
    for (const auto& band : *bands) {
      const std::string name = cell(band, {"name"});
      const json* disk = find(bundle, {"closure", "sky_fill", "sun", "bands", name});
      const json* aureole = find(bundle, {"closure", "sky_fill", "aureole", "bands", name});
      const auto from = [](const json* j, std::string_view key) {
        return j ? cell(*j, {key}) : std::string(kAbsent);
      };
      sun.rows.push_back({name, from(disk, "mean_radiance"), from(disk, "relative_uncertainty"),
                          from(disk, "rendered_over_model"), from(aureole, "amplitude_at_1deg"),
                          from(aureole, "exponent"), from(aureole, "rms_log_residual")});
    }
  section.table(std::move(sun));

  HtmlTable stages{.caption = "Bundle stages (ran or left out, and why)",
                   .header = {"stage", "ran", "seconds", "detail"}};
  if (const json* rows = find(bundle, {"stages"}); rows != nullptr && rows->is_array())
    for (const auto& s : *rows)
      stages.rows.push_back(
          {cell(s, {"stage"}), cell(s, {"ran"}), cell(s, {"seconds"}), cell(s, {"detail"})});
  section.table(std::move(stages));
  HtmlTable fill{.caption = "Sky-fill stages", .header = {"stage", "ran", "pixels", "reason"}};
  if (const json* rows = find(bundle, {"closure", "sky_fill", "stages"});
      rows != nullptr && rows->is_array())
    for (const auto& s : *rows)
      fill.rows.push_back(
          {cell(s, {"stage"}), cell(s, {"ran"}), cell(s, {"pixels"}), cell(s, {"reason"})});
  section.table(std::move(fill));
}

}  // namespace

HtmlSection sphere_section(const RunFolder& run) {
  HtmlSection section{.heading = "The measured sphere and the bundle's closure", .id = "sphere"};
  add_image(section, run, "bundle/sky.png",
            "The bundle's full sphere (latitude-longitude), sky above the horizon");
  add_image(section, run, "mirror-chain/sphere.png",
            "The mirror chain's merged sphere (virtual rig, half resolution)");
  add_image(section, run, "bundle/sun-fit.png",
            "Sun disk and aureole: measured rings against the fitted law");
  // Where the capture's images came from: rigd's downloads re-hashed, and the card camera's
  // image found on its card (rview ingest), which the bundle took (bundle --ingest).
  if (const auto ingest = run.load("rigd/ingest.json")) {
    HtmlTable images{.caption = "The capture's images (rigd/ingest.json)",
                     .header = {"capture", "camera", "where", "status", "file"}};
    if (const json* rows = find(*ingest, {"stored"}); rows != nullptr && rows->is_array())
      for (const auto& r : *rows)
        images.rows.push_back({cell(r, {"capture_id"}), cell(r, {"camera"}), "downloaded by rigd",
                               cell(r, {"status"}), cell(r, {"file"})});
    if (const json* rows = find(*ingest, {"on_card"}); rows != nullptr && rows->is_array())
      for (const auto& r : *rows)
        images.rows.push_back({cell(r, {"capture_id"}), cell(r, {"camera"}),
                               "on its card (" + cell(r, {"download_state"}) + ")",
                               "matched, residual " + cell(r, {"residual_s"}) + " s",
                               cell(r, {"file"})});
    if (const json* rows = find(*ingest, {"missing"}); rows != nullptr && rows->is_array())
      for (const auto& r : *rows)
        images.rows.push_back({cell(r, {"capture_id"}), cell(r, {"camera"}), "missing",
                               cell(r, {"problem"}), std::string(kAbsent)});
    section.table(std::move(images));
  } else {
    mark_missing(section, "rigd/ingest.json");
  }
  if (const auto bundle = run.load("bundle/bundle.json")) {
    add_bundle_tables(section, *bundle);
  } else {
    mark_missing(section, "bundle/bundle.json");
  }
  if (const auto check = run.load("mirror-chain/unwarp-validation.json")) {
    section.table(
        {.caption =
             "Mirror chain against the virtual rig's truth (mirror-chain/unwarp-validation.json)",
         .header = {"quantity", "value"},
         .rows = {{"solid angle closure error, 4π (sr)", cell(*check, {"closure_4pi_error_sr"})},
                  {"saturated sun to true sun (deg)",
                   cell(*check, {"saturated_sun", "angle_to_truth_deg"})},
                  {"same, chessboard calibration only (deg)",
                   cell(*check, {"saturated_sun_boards_only", "angle_to_truth_deg"})},
                  {"sun-track fit RMS (px)", cell(*check, {"sun_track", "rms_px"})}}});
  } else {
    mark_missing(section, "mirror-chain/unwarp-validation.json");
  }
  return section;
}

}  // namespace rv::report::detail

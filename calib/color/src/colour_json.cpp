// rv.calib.colour/1 serialisation (docs/formats/colour-calibration.md).
#include <cmath>
#include <fstream>
#include <sstream>

#include "rv/calib/checker_calibration.hpp"
#include "rv/core/error.hpp"

namespace rv::calib {
namespace {

nlohmann::json summary_json(const ErrorSummary& s) {
  return {
      {"mean", s.mean}, {"median", s.median}, {"p95", s.p95}, {"max", s.max}, {"count", s.count}};
}

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json patches_json(const std::vector<PatchFitError>& patches) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : patches) {
    out.push_back({{"patch", p.index + 1},
                   {"used", p.used},
                   {"Lab", {p.predicted.L, p.predicted.a, p.predicted.b}},
                   {"delta_e_ab", p.de_ab},
                   {"delta_e_00", p.de_00},
                   {"loo_delta_e_ab", optional_json(p.loo_de_ab)},
                   {"loo_delta_e_00", optional_json(p.loo_de_00)}});
  }
  return out;
}

// A finite number, or null (JSON has no infinity).
nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json to_json(const ColourFit& fit) {
  nlohmann::json out = colour_model_json(fit.model);
  out.update(
      {{"name", to_string(fit.options.kind) + "/" + to_string(fit.options.objective)},
       {"objective", to_string(fit.options.objective)},
       {"training",
        {{"delta_e_ab", summary_json(fit.train_ab)}, {"delta_e_00", summary_json(fit.train_00)}}},
       {"leave_one_out",
        {{"delta_e_ab", summary_json(fit.loo_ab)}, {"delta_e_00", summary_json(fit.loo_00)}}},
       {"exposure_check",
        {{"half_exposure_mean_delta_e_00", fit.half_exposure_mean_de00},
         {"change_delta_e_00", fit.exposure_change_de00},
         {"exposure_invariant", fit.exposure_invariant}}},
       {"condition_number", fit.condition_number},
       {"solver",
        {{"iterations", fit.iterations},
         {"initial_cost", fit.initial_cost},
         {"final_cost", fit.final_cost},
         {"message", fit.solver_message}}},
       {"patches", patches_json(fit.patches)},
       {"warnings", fit.warnings}});
  return out;
}

nlohmann::json to_json(const PeerFit& peer) {
  return {
      {"name", peer.name},
      {"ccm_rows_are_inputs", peer.ccm},
      {"opencv_loss", peer.opencv_loss},
      {"training",
       {{"delta_e_ab", summary_json(peer.train_ab)}, {"delta_e_00", summary_json(peer.train_00)}}},
      {"leave_one_out",
       {{"delta_e_ab", summary_json(peer.loo_ab)}, {"delta_e_00", summary_json(peer.loo_00)}}},
      {"patches", patches_json(peer.patches)}};
}

nlohmann::json to_json(const CheckerCalibration& c) {
  nlohmann::json corners = nlohmann::json::array();
  for (const auto& p : c.corners.corners_px)
    corners.push_back({p[0], p[1]});
  nlohmann::json detection = {{"corners_px", corners}, {"source", c.corners.source}};
  if (c.detection) {
    detection["orientation_correlation"] = c.detection->orientation_correlation;
    detection["detector_cost"] = c.detection->detector_cost;
  }
  nlohmann::json patches = nlohmann::json::array();
  for (const auto& s : c.samples) {
    const auto& r = c.reference;
    patches.push_back(
        {{"patch", s.index + 1},
         {"name", r.names.at(s.index)},
         {"centre_px", {s.centre_px[0], s.centre_px[1]}},
         {"mean", s.mean},
         {"std_dev", s.std_dev},
         {"variation", finite_or_null(s.variation)},
         {"pixels", s.pixels},
         {"saturated_pixels", s.saturated_pixels},
         {"clipped_pixels", s.clipped_pixels},
         {"invalid_pixels", s.invalid_pixels},
         {"used", s.usable()},
         {"flags", s.flags()},
         {"reference_camera", r.camera.at(s.index)},
         {"reference_XYZ", {r.xyz.at(s.index).X, r.xyz.at(s.index).Y, r.xyz.at(s.index).Z}},
         {"reference_Lab", {r.lab.at(s.index).L, r.lab.at(s.index).a, r.lab.at(s.index).b}}});
  }
  nlohmann::json models = nlohmann::json::array();
  for (const auto& f : c.fits)
    models.push_back(to_json(f));
  nlohmann::json out = {
      {"schema", kColourSchema},
      {"chart", detection},
      {"white_XYZ", {c.reference.white.X, c.reference.white.Y, c.reference.white.Z}},
      {"band_illuminant_assumed", c.reference.band_illuminant},
      {"patches", patches},
      {"models", models},
      {"warnings", c.warnings}};
  out["peer"] = c.peer ? to_json(*c.peer) : nlohmann::json(nullptr);
  if (c.illuminant) {
    const auto& e = *c.illuminant;
    out["illuminant_estimate"] = {
        {"unit", "W m-2 nm-1 (band irradiance, when the image is band radiance)"},
        {"from_white", e.from_white ? nlohmann::json(*e.from_white) : nlohmann::json(nullptr)},
        {"from_grey_ramp", e.from_ramp},
        {"ramp_spread_rel", e.ramp_spread_rel},
        {"white_vs_ramp_rel",
         e.white_vs_ramp_rel ? nlohmann::json(*e.white_vs_ramp_rel) : nlohmann::json(nullptr)},
        {"red_green_ratio_vs_assumed", e.red_green_ratio_vs_assumed},
        {"blue_green_ratio_vs_assumed", e.blue_green_ratio_vs_assumed},
        {"neutral_patches_used", e.neutral_patches_used},
        {"warnings", e.warnings}};
  } else {
    out["illuminant_estimate"] = nullptr;
  }
  return out;
}

}  // namespace rv::calib

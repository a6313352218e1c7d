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
  nlohmann::json matrix = nlohmann::json::array();
  for (std::size_t i = 0; i < 3; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (const auto& column : fit.model.columns)
      row.push_back(column[i]);
    matrix.push_back(row);
  }
  return {
      {"name", to_string(fit.options.kind) + "/" + to_string(fit.options.objective)},
      {"model", to_string(fit.options.kind)},
      {"objective", to_string(fit.options.objective)},
      {"terms", term_names(fit.options.kind)},
      {"input_scale", fit.model.input_scale},
      {"matrix", matrix},
      {"y_row_covariance", fit.model.y_row_covariance ? nlohmann::json(*fit.model.y_row_covariance)
                                                      : nlohmann::json(nullptr)},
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
      {"warnings", fit.warnings}};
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

ColourModel read_colour_model(const std::filesystem::path& path, const std::string& name) {
  std::ifstream in(path);
  if (!in)
    throw Error({.file = path.string(), .expected = "a readable rv.calib.colour/1 file"},
                "cannot open the colour calibration");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw Error({.file = path.string(), .expected = "JSON"},
                std::string("malformed JSON: ") + e.what());
  }
  if (!doc.is_object() || doc.value("schema", "") != kColourSchema) {
    throw Error({.file = path.string(), .field = "schema", .expected = kColourSchema},
                "not a colour calibration");
  }
  const auto& models = doc.value("models", nlohmann::json::array());
  for (const auto& m : models) {
    if (!name.empty() && m.value("name", "") != name)
      continue;
    ColourModel model;
    const std::string kind = m.value("model", "");
    if (kind == "linear-3x3")
      model.kind = ColourModelKind::linear3x3;
    else if (kind == "root-polynomial-2")
      model.kind = ColourModelKind::root_polynomial2;
    else if (kind == "polynomial-2")
      model.kind = ColourModelKind::polynomial2;
    else
      throw Error({.file = path.string(),
                   .field = "models[].model",
                   .expected = "linear-3x3, root-polynomial-2 or polynomial-2",
                   .got = kind},
                  "unknown colour model");
    model.input_scale = m.at("input_scale").get<double>();
    const auto& matrix = m.at("matrix");
    const std::size_t t = term_count(model.kind);
    if (!matrix.is_array() || matrix.size() != 3)
      throw Error({.file = path.string(), .field = "matrix", .expected = "3 rows"},
                  "malformed colour model");
    model.columns.assign(t, {});
    for (std::size_t i = 0; i < 3; ++i) {
      if (!matrix[i].is_array() || matrix[i].size() != t)
        throw Error(
            {.file = path.string(), .field = "matrix", .expected = std::to_string(t) + " columns"},
            "malformed colour model");
      for (std::size_t j = 0; j < t; ++j)
        model.columns[j][i] = matrix[i][j].get<double>();
    }
    if (!(model.input_scale > 0) || !std::isfinite(model.input_scale))
      throw Error({.file = path.string(), .field = "input_scale", .expected = "> 0"},
                  "malformed colour model");
    if (m.contains("y_row_covariance") && !m["y_row_covariance"].is_null()) {
      const auto& c = m["y_row_covariance"];
      std::array<std::array<double, 3>, 3> cov{};
      bool ok = c.is_array() && c.size() == 3;
      for (std::size_t i = 0; ok && i < 3; ++i) {
        ok = c[i].is_array() && c[i].size() == 3;
        for (std::size_t j = 0; ok && j < 3; ++j) {
          ok = c[i][j].is_number() && std::isfinite(c[i][j].get<double>());
          if (ok)
            cov[i][j] = c[i][j].get<double>();
        }
      }
      if (!ok || cov[0][0] < 0 || cov[1][1] < 0 || cov[2][2] < 0)
        throw Error({.file = path.string(),
                     .field = "models[].y_row_covariance",
                     .expected = "a 3 × 3 array of finite numbers with a non-negative diagonal"},
                    "malformed colour model");
      model.y_row_covariance = cov;
    }
    return model;
  }
  throw Error({.file = path.string(),
               .field = "models",
               .expected = name.empty() ? "at least one model" : "a model named " + name},
              "no such colour model");
}

}  // namespace rv::calib

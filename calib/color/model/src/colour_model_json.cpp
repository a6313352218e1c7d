// The colour model's part of rv.calib.colour/1 (docs/formats/colour-calibration.md).
#include "rv/calib/colour_model.hpp"
#include "rv/core/error.hpp"
#include "rv/core/json_reader.hpp"

namespace rv::calib {

nlohmann::json colour_model_json(const ColourModel& model) {
  nlohmann::json matrix = nlohmann::json::array();
  for (std::size_t i = 0; i < 3; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (const auto& column : model.columns)
      row.push_back(column[i]);
    matrix.push_back(row);
  }
  return {{"model", to_string(model.kind)},
          {"terms", term_names(model.kind)},
          {"input_scale", model.input_scale},
          {"matrix", matrix},
          {"y_row_covariance", model.y_row_covariance ? nlohmann::json(*model.y_row_covariance)
                                                      : nlohmann::json(nullptr)}};
}

ColourModel read_colour_model(const std::filesystem::path& path, const std::string& name) {
  const JsonReader doc = JsonReader::parse_file(path, "colour calibration");
  doc.expect_schema("schema", kColourSchema);
  const std::vector<JsonReader> models = doc.array("models");
  for (const JsonReader& m : models) {
    if (!name.empty() && m.optional_string("name").value_or("") != name)
      continue;
    ColourModel model;
    const std::string kind = m.string("model");
    if (kind == "linear-3x3")
      model.kind = ColourModelKind::linear3x3;
    else if (kind == "root-polynomial-2")
      model.kind = ColourModelKind::root_polynomial2;
    else if (kind == "polynomial-2")
      model.kind = ColourModelKind::polynomial2;
    else
      m.fail("model", "unknown colour model", "linear-3x3, root-polynomial-2 or polynomial-2",
             "\"" + kind + "\"");
    model.input_scale = m.number("input_scale");
    if (!(model.input_scale > 0))
      m.bad("input_scale", "> 0");
    const std::size_t t = term_count(model.kind);
    const std::vector<JsonReader> rows = m.array("matrix");
    if (rows.size() != 3)
      m.bad("matrix", "3 rows", std::to_string(rows.size()));
    model.columns.assign(t, {});
    for (std::size_t i = 0; i < 3; ++i) {
      const std::vector<double> row = rows[i].as_numbers(t);
      for (std::size_t j = 0; j < t; ++j)
        model.columns[j][i] = row[j];
    }
    if (m.contains("y_row_covariance")) {
      const std::vector<JsonReader> c = m.array("y_row_covariance");
      if (c.size() != 3)
        m.bad("y_row_covariance", "a 3 × 3 array of finite numbers with a non-negative diagonal");
      std::array<std::array<double, 3>, 3> cov{};
      for (std::size_t i = 0; i < 3; ++i) {
        const std::vector<double> row = c[i].as_numbers(3);
        for (std::size_t j = 0; j < 3; ++j)
          cov[i][j] = row[j];
      }
      if (cov[0][0] < 0 || cov[1][1] < 0 || cov[2][2] < 0)
        m.bad("y_row_covariance", "a 3 × 3 array of finite numbers with a non-negative diagonal");
      model.y_row_covariance = cov;
    }
    return model;
  }
  doc.fail("models", "no such colour model",
           name.empty() ? "at least one model" : "a model named " + name);
}

}  // namespace rv::calib

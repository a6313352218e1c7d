#include "rv/calib/mirror/mirror_orientation.hpp"

#include <cmath>

#include "rv/core/error.hpp"
#include "rv/core/json_reader.hpp"

namespace rv::calib::mirror {
namespace {

Error bad(const std::string& name, const std::string& field, const std::string& expected,
          const std::string& got = {}) {
  return Error({.file = name, .field = field, .expected = expected, .got = got},
               "bad mirror orientation");
}

}  // namespace

const char* to_string(MirrorRole role) {
  return role == MirrorRole::up ? "up" : "down";
}

MirrorRole parse_mirror_role(const std::string& text, const std::string& field) {
  if (text == "up" || text == "sky")
    return MirrorRole::up;
  if (text == "down" || text == "ground")
    return MirrorRole::down;
  throw Error({.field = field, .expected = "up (sky) or down (ground)", .got = "'" + text + "'"},
              "unknown mirror role");
}

MirrorOrientation nominal_orientation(MirrorRole role) {
  MirrorOrientation o;
  o.role = role;
  o.source = "nominal (rig file)";
  if (role == MirrorRole::up)
    o.world_to_camera = {{{1, 0, 0}, {0, -1, 0}, {0, 0, -1}}};  // rows: east, south, down
  else
    o.world_to_camera = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};  // rows: east, north, up
  return o;
}

Direction3 world_to_unified(const MirrorOrientation& o, const Direction3& w) {
  const Matrix3& r = o.world_to_camera;
  return {r[0][0] * w.x + r[0][1] * w.y + r[0][2] * w.z,
          r[1][0] * w.x + r[1][1] * w.y + r[1][2] * w.z,
          -(r[2][0] * w.x + r[2][1] * w.y + r[2][2] * w.z)};
}

Direction3 unified_to_world(const MirrorOrientation& o, const Direction3& u) {
  const Matrix3& r = o.world_to_camera;
  const double c[3] = {u.x, u.y, -u.z};  // S u, then Rᵀ
  return {r[0][0] * c[0] + r[1][0] * c[1] + r[2][0] * c[2],
          r[0][1] * c[0] + r[1][1] * c[1] + r[2][1] * c[2],
          r[0][2] * c[0] + r[1][2] * c[1] + r[2][2] * c[2]};
}

void validate(const MirrorOrientation& o, const std::string& name) {
  const Matrix3& r = o.world_to_camera;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      if (!std::isfinite(r[i][j]))
        throw bad(name, "world_to_camera", "finite numbers");
  double off = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      double dot = 0;
      for (std::size_t k = 0; k < 3; ++k)
        dot += r[k][i] * r[k][j];
      off = std::fmax(off, std::abs(dot - (i == j ? 1.0 : 0.0)));
    }
  const double det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
                     r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                     r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
  if (off > 1e-9 || std::abs(det - 1.0) > 1e-9)
    throw bad(name, "world_to_camera", "a proper rotation (orthonormal to 1e-9, det +1)",
              "max |RtR - I| " + std::to_string(off) + ", det " + std::to_string(det));
  for (double s : o.sigma_rad)
    if (!(std::isfinite(s) && s >= 0))
      throw bad(name, "sigma_rad", "finite values >= 0");
}

nlohmann::json to_json(const MirrorOrientation& o, const nlohmann::json& extra) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : o.world_to_camera)
    rows.push_back({row[0], row[1], row[2]});
  nlohmann::json j{{"schema", kMirrorOrientationSchema},
                   {"version", kMirrorOrientationSchemaVersion},
                   {"role", to_string(o.role)},
                   {"world_to_camera", rows},
                   {"sigma_rad", {o.sigma_rad[0], o.sigma_rad[1], o.sigma_rad[2]}},
                   {"source", o.source}};
  if (!extra.is_null())
    j["fit"] = extra;
  return j;
}

MirrorOrientation mirror_orientation_from_json(const nlohmann::json& json,
                                               const std::string& name) {
  const JsonReader j = JsonReader::view(json, name, "mirror orientation");
  j.expect_schema("schema", kMirrorOrientationSchema);
  if (!j.contains("version") || !j.json()["version"].is_number_integer() ||
      j.json()["version"].get<int>() != kMirrorOrientationSchemaVersion)
    j.bad("version", std::to_string(kMirrorOrientationSchemaVersion),
          j.contains("version") ? json_for_message(j.json()["version"]) : "missing");
  MirrorOrientation o;
  const std::string role = j.string("role");
  try {
    o.role = parse_mirror_role(role, "role");
  } catch (const Error&) {
    j.bad("role", "\"up\" or \"down\"", "\"" + role + "\"");
  }
  const std::vector<JsonReader> rows = j.array("world_to_camera");
  if (rows.size() != 3)
    j.bad("world_to_camera", "3 rows of 3 numbers", json_for_message(j.json()["world_to_camera"]));
  for (std::size_t i = 0; i < 3; ++i) {
    const std::vector<double> row = rows[i].as_numbers(3);
    for (std::size_t k = 0; k < 3; ++k)
      o.world_to_camera[i][k] = row[k];
  }
  const std::vector<double> sigma = j.numbers("sigma_rad", 3);
  for (std::size_t k = 0; k < 3; ++k)
    o.sigma_rad[k] = sigma[k];
  o.source = j.optional_string("source").value_or("unknown");
  validate(o, name);
  return o;
}

MirrorOrientation read_mirror_orientation(const std::filesystem::path& file) {
  const JsonReader j = JsonReader::parse_file(file, "mirror orientation");
  return mirror_orientation_from_json(j.json(), file.string());
}

MirrorOrientation orientation_or_nominal(const std::optional<std::filesystem::path>& file,
                                         std::optional<MirrorRole> role) {
  if (file) {
    MirrorOrientation o = read_mirror_orientation(*file);
    if (role && o.role != *role)
      throw Error({.file = file->string(),
                   .field = "role",
                   .expected = to_string(*role),
                   .got = to_string(o.role)},
                  "orientation file for the other mirror");
    return o;
  }
  if (role)
    return nominal_orientation(*role);
  throw Error({.field = "orientation",
               .expected = "an orientation file (rview calib orient) or the mirror's role (up or "
                           "down) for the nominal one"},
              "which way does the mirror camera look?");
}

}  // namespace rv::calib::mirror

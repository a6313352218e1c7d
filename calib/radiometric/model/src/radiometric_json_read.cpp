// Reading the calibration JSON (rv.calib.radiometric/1) back, for apply-calib. Every
// problem is one rv::Error naming the file and the key (docs/formats/radiometric-calibration.md).
#include <string>

#include "rv/calib/radiometric_json.hpp"
#include "rv/core/error.hpp"
#include "rv/core/json_reader.hpp"

namespace rv::calib {
namespace {

Estimate estimate(const JsonReader& parent, const char* name) {
  const JsonReader v = parent.at(name, "an estimate {value, sigma}");
  Estimate e;
  if (v.json().is_object() && v.json().contains("note") && v.json()["note"].is_string())
    e.note = v.json()["note"].get<std::string>();
  if (!v.contains("value"))
    return e;  // unidentifiable: no value
  e.value = v.number("value");
  e.sigma = v.number("sigma");
  if (e.sigma < 0.0)
    v.bad("sigma", "≥ 0", std::to_string(e.sigma));
  e.sigma_model = v.optional_number("sigma_model").value_or(0.0);
  e.sigma_cluster = v.optional_number("sigma_cluster").value_or(0.0);
  return e;
}

}  // namespace

SphereFitResult sphere_fit_from_json(const nlohmann::json& json, const std::string& file) {
  const JsonReader j = JsonReader::view(json, file, "radiometric calibration");
  j.expect_schema("schema", kRadiometricSchema);
  if (const auto units = j.optional_object("units"))
    if (units->string("band_radiance") != kBandRadianceUnit)
      units->bad("band_radiance", kBandRadianceUnit, "\"" + units->string("band_radiance") + "\"");
  SphereFitResult r;
  const JsonReader sensor = j.object("sensor");
  r.width = static_cast<std::size_t>(sensor.integer("width", 2, 1 << 20));
  r.height = static_cast<std::size_t>(sensor.integer("height", 2, 1 << 20));
  const std::string cfa = sensor.string("cfa");
  try {
    r.cfa = raw::parse_cfa_pattern(cfa);
  } catch (const Error&) {
    sensor.bad("cfa", "RGGB, BGGR, GRBG or GBRG", "\"" + cfa + "\"");
  }
  r.white_level_dn = sensor.number("white_level_dn");
  const std::vector<JsonReader> channels = j.array("channels");
  if (channels.size() != kRadiometricChannels)
    j.bad("channels", "3 channels (r, g, b)", std::to_string(channels.size()));
  const char* names[kRadiometricChannels] = {"r", "g", "b"};
  for (std::size_t c = 0; c < kRadiometricChannels; ++c) {
    const JsonReader& cj = channels[c];
    ChannelCalibration& out = r.channels[c];
    if (cj.string("channel") != names[c])
      cj.bad("channel", std::string("\"") + names[c] + "\"", "\"" + cj.string("channel") + "\"");
    out.channel = names[c];
    out.responsivity = estimate(cj, "responsivity_dn_per_s_per_w_m2_sr_nm");
    out.black_level_dn = estimate(cj, "black_level_dn");
    out.dark_current_dn_per_s = estimate(cj, "dark_current_dn_per_s");
    out.nonlinearity = estimate(cj, "nonlinearity");
    if (!out.responsivity.value || !(*out.responsivity.value > 0.0))
      cj.bad("responsivity_dn_per_s_per_w_m2_sr_nm.value", "> 0");
    out.saturation_span_dn = cj.number("saturation_span_dn");
    if (!(out.saturation_span_dn > 0.0))
      cj.bad("saturation_span_dn", "> 0");
    const JsonReader v = cj.object("vignetting");
    out.vignetting = {.centre_x_px = v.number("centre_x_px"),
                      .centre_y_px = v.number("centre_y_px"),
                      .k2 = v.number("k2"),
                      .k4 = v.number("k4"),
                      .k6 = v.number("k6"),
                      .norm_radius_px = v.number("norm_radius_px")};
    if (!(out.vignetting.norm_radius_px > 0.0))
      v.bad("norm_radius_px", "> 0");
    const JsonReader noise = cj.object("noise");
    out.noise = {.read_variance_dn2 = noise.number("read_variance_dn2"),
                 .shot_dn_per_e = noise.number("shot_dn_per_e"),
                 .prnu_rel = noise.number("prnu_rel")};
    if (out.noise.read_variance_dn2 < 0.0 || out.noise.shot_dn_per_e < 0.0 ||
        out.noise.prnu_rel < 0.0)
      noise.bad("", "non-negative coefficients");
  }
  const std::vector<JsonReader> shutter = j.array("shutter_table");
  if (shutter.empty())
    j.bad("shutter_table", "a non-empty array");
  for (const JsonReader& speed : shutter) {
    ShutterSpeed s{.nominal_s = speed.number("nominal_s"), .ratio = {}};
    if (!(s.nominal_s > 0.0))
      speed.bad("nominal_s", "> 0");
    s.ratio = estimate(speed, "ratio");
    r.shutter.push_back(s);
  }
  for (const JsonReader& name : j.array("parameters"))
    r.parameter_names.push_back(name.as_string());
  const std::size_t n = r.parameter_names.size();
  const std::vector<JsonReader> cov = j.array("covariance");
  if (cov.size() != n * n)
    j.bad("covariance", std::to_string(n * n) + " values (parameters²)",
          std::to_string(cov.size()));
  r.covariance = j.numbers("covariance");
  if (const auto fit = j.optional_object("fit"))
    r.reduced_chi_square = fit->optional_number("reduced_chi_square").value_or(0.0);
  return r;
}

std::size_t parameter_index(const SphereFitResult& result, const std::string& name) {
  for (std::size_t i = 0; i < result.parameter_names.size(); ++i)
    if (result.parameter_names[i] == name)
      return i;
  throw Error({.field = name, .expected = "a fitted parameter"},
              "parameter not in the calibration");
}

}  // namespace rv::calib

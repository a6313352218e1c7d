// Reading the calibration JSON (rv.calib.radiometric/1) back, for apply-calib. Every
// problem is one rv::Error naming the file and the key (docs/formats/radiometric-calibration.md).
#include <cmath>
#include <string>

#include "rv/calib/radiometric_json.hpp"
#include "rv/core/error.hpp"

namespace rv::calib {
namespace {

using nlohmann::json;

[[noreturn]] void bad(const std::string& file, const std::string& key, const std::string& expected,
                      const std::string& got = {}) {
  throw Error({.file = file, .field = key, .expected = expected, .got = got}, "invalid radiometric calibration");
}

const json& member(const json& j, const char* name, const std::string& file, const std::string& key) {
  if (!j.is_object() || !j.contains(name)) bad(file, key + (key.empty() ? "" : ".") + name, "present", "missing");
  return j.at(name);
}

double number(const json& j, const char* name, const std::string& file, const std::string& key) {
  const json& v = member(j, name, file, key);
  const std::string full = key + (key.empty() ? "" : ".") + name;
  if (!v.is_number()) bad(file, full, "a number", v.dump());
  const double d = v.get<double>();
  if (!std::isfinite(d)) bad(file, full, "a finite number", v.dump());
  return d;
}

Estimate estimate(const json& j, const char* name, const std::string& file, const std::string& key) {
  const json& v = member(j, name, file, key);
  const std::string full = key + "." + name;
  Estimate e;
  if (v.is_object() && v.contains("note") && v.at("note").is_string()) e.note = v.at("note").get<std::string>();
  if (!v.is_object() || !v.contains("value") || v.at("value").is_null()) return e;
  e.value = number(v, "value", file, full);
  e.sigma = number(v, "sigma", file, full);
  if (e.sigma < 0.0) bad(file, full + ".sigma", "≥ 0", std::to_string(e.sigma));
  if (v.contains("sigma_model")) e.sigma_model = number(v, "sigma_model", file, full);
  if (v.contains("sigma_cluster")) e.sigma_cluster = number(v, "sigma_cluster", file, full);
  return e;
}

}  // namespace

SphereFitResult sphere_fit_from_json(const json& j, const std::string& file) {
  if (!j.is_object() || !j.contains("schema") || j.at("schema") != kRadiometricSchema)
    bad(file, "schema", kRadiometricSchema, j.is_object() && j.contains("schema") ? j.at("schema").dump() : "none");
  if (j.contains("units")) {
    const json& u = j.at("units");
    if (!u.is_object() || !u.contains("band_radiance") || u.at("band_radiance") != kBandRadianceUnit)
      bad(file, "units.band_radiance", kBandRadianceUnit, u.dump());
  }
  SphereFitResult r;
  const json& sensor = member(j, "sensor", file, "");
  const double w = number(sensor, "width", file, "sensor"), h = number(sensor, "height", file, "sensor");
  if (!(w >= 2.0 && h >= 2.0)) bad(file, "sensor", "width and height ≥ 2");
  r.width = static_cast<std::size_t>(w);
  r.height = static_cast<std::size_t>(h);
  const json& cfa = member(sensor, "cfa", file, "sensor");
  if (!cfa.is_string()) bad(file, "sensor.cfa", "a CFA pattern name", cfa.dump());
  try {
    r.cfa = raw::parse_cfa_pattern(cfa.get<std::string>());
  } catch (const Error&) {
    bad(file, "sensor.cfa", "RGGB, BGGR, GRBG or GBRG", cfa.dump());
  }
  r.white_level_dn = number(sensor, "white_level_dn", file, "sensor");
  const json& channels = member(j, "channels", file, "");
  if (!channels.is_array() || channels.size() != kRadiometricChannels)
    bad(file, "channels", "3 channels (r, g, b)", std::to_string(channels.size()));
  const char* names[kRadiometricChannels] = {"r", "g", "b"};
  for (std::size_t c = 0; c < kRadiometricChannels; ++c) {
    const json& cj = channels.at(c);
    const std::string key = "channels[" + std::to_string(c) + "]";
    ChannelCalibration& out = r.channels[c];
    const json& name = member(cj, "channel", file, key);
    if (name != names[c]) bad(file, key + ".channel", names[c], name.dump());
    out.channel = names[c];
    out.responsivity = estimate(cj, "responsivity_dn_per_s_per_w_m2_sr_nm", file, key);
    out.black_level_dn = estimate(cj, "black_level_dn", file, key);
    out.dark_current_dn_per_s = estimate(cj, "dark_current_dn_per_s", file, key);
    out.nonlinearity = estimate(cj, "nonlinearity", file, key);
    if (!out.responsivity.value || !(*out.responsivity.value > 0.0))
      bad(file, key + ".responsivity_dn_per_s_per_w_m2_sr_nm.value", "> 0");
    out.saturation_span_dn = number(cj, "saturation_span_dn", file, key);
    if (!(out.saturation_span_dn > 0.0)) bad(file, key + ".saturation_span_dn", "> 0");
    const json& v = member(cj, "vignetting", file, key);
    const std::string vk = key + ".vignetting";
    out.vignetting = {.centre_x_px = number(v, "centre_x_px", file, vk), .centre_y_px = number(v, "centre_y_px", file, vk),
                      .k2 = number(v, "k2", file, vk), .k4 = number(v, "k4", file, vk), .k6 = number(v, "k6", file, vk),
                      .norm_radius_px = number(v, "norm_radius_px", file, vk)};
    if (!(out.vignetting.norm_radius_px > 0.0)) bad(file, vk + ".norm_radius_px", "> 0");
    const json& noise = member(cj, "noise", file, key);
    const std::string nk = key + ".noise";
    out.noise = {.read_variance_dn2 = number(noise, "read_variance_dn2", file, nk),
                 .shot_dn_per_e = number(noise, "shot_dn_per_e", file, nk),
                 .prnu_rel = number(noise, "prnu_rel", file, nk)};
    if (out.noise.read_variance_dn2 < 0.0 || out.noise.shot_dn_per_e < 0.0 || out.noise.prnu_rel < 0.0)
      bad(file, nk, "non-negative coefficients");
  }
  const json& shutter = member(j, "shutter_table", file, "");
  if (!shutter.is_array() || shutter.empty()) bad(file, "shutter_table", "a non-empty array");
  for (std::size_t k = 0; k < shutter.size(); ++k) {
    const std::string key = "shutter_table[" + std::to_string(k) + "]";
    ShutterSpeed s{.nominal_s = number(shutter.at(k), "nominal_s", file, key), .ratio = {}};
    if (!(s.nominal_s > 0.0)) bad(file, key + ".nominal_s", "> 0");
    s.ratio = estimate(shutter.at(k), "ratio", file, key);
    r.shutter.push_back(s);
  }
  const json& params = member(j, "parameters", file, "");
  const json& cov = member(j, "covariance", file, "");
  if (!params.is_array() || !cov.is_array()) bad(file, "parameters", "arrays of names and covariance values");
  for (const json& p : params) {
    if (!p.is_string()) bad(file, "parameters", "names", p.dump());
    r.parameter_names.push_back(p.get<std::string>());
  }
  const std::size_t n = r.parameter_names.size();
  if (cov.size() != n * n)
    bad(file, "covariance", std::to_string(n * n) + " values (parameters²)", std::to_string(cov.size()));
  r.covariance.reserve(n * n);
  for (const json& c : cov) {
    if (!c.is_number() || !std::isfinite(c.get<double>())) bad(file, "covariance", "finite numbers", c.dump());
    r.covariance.push_back(c.get<double>());
  }
  if (j.contains("fit") && j.at("fit").is_object() && j.at("fit").contains("reduced_chi_square"))
    r.reduced_chi_square = number(j.at("fit"), "reduced_chi_square", file, "fit");
  return r;
}

}  // namespace rv::calib

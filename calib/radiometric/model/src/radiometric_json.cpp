#include "rv/calib/radiometric_json.hpp"

namespace rv::calib {

nlohmann::json to_json(const Estimate& e) {
  if (!e.value)
    return {{"value", nullptr}, {"note", e.note}};
  nlohmann::json j{{"value", *e.value},
                   {"sigma", e.sigma},
                   {"sigma_model", e.sigma_model},
                   {"sigma_cluster", e.sigma_cluster}};
  if (!e.note.empty())
    j["note"] = e.note;
  return j;
}

nlohmann::json to_json(const SphereFitResult& r, const nlohmann::json& inputs) {
  nlohmann::json channels = nlohmann::json::array();
  for (const ChannelCalibration& c : r.channels) {
    const VignettingModel& v = c.vignetting;
    channels.push_back(
        {{"channel", c.channel},
         {"responsivity_dn_per_s_per_w_m2_sr_nm", to_json(c.responsivity)},
         {"black_level_dn", to_json(c.black_level_dn)},
         {"dark_current_dn_per_s", to_json(c.dark_current_dn_per_s)},
         {"nonlinearity", to_json(c.nonlinearity)},
         {"saturation_span_dn", c.saturation_span_dn},
         {"vignetting",
          {{"model",
            "1 + k2 rho^2 + k4 rho^4 + k6 rho^6, rho = distance from the centre / norm_radius_px"},
           {"centre_x_px", v.centre_x_px},
           {"centre_y_px", v.centre_y_px},
           {"k2", v.k2},
           {"k4", v.k4},
           {"k6", v.k6},
           {"norm_radius_px", v.norm_radius_px},
           {"estimates",
            {{"centre_x_px", to_json(c.vignetting_estimates[0])},
             {"centre_y_px", to_json(c.vignetting_estimates[1])},
             {"k2", to_json(c.vignetting_estimates[2])},
             {"k4", to_json(c.vignetting_estimates[3])},
             {"k6", to_json(c.vignetting_estimates[4])}}}}},
         {"noise",
          {{"read_variance_dn2", c.noise.read_variance_dn2},
           {"shot_dn_per_e", c.noise.shot_dn_per_e},
           {"prnu_rel", c.noise.prnu_rel}}},
         {"band_radiance_w_m2_sr_nm", c.band_radiance},
         {"blocks_used", c.blocks_used},
         {"blocks_saturated", c.blocks_saturated},
         {"blocks_downweighted", c.blocks_downweighted},
         {"rms_residual_rel", c.rms_residual_rel}});
  }
  nlohmann::json shutter = nlohmann::json::array();
  for (const ShutterSpeed& s : r.shutter)
    shutter.push_back({{"nominal_s", s.nominal_s}, {"ratio", to_json(s.ratio)}});
  nlohmann::json trace = nlohmann::json::array();
  for (const FitIteration& it : r.trace)
    trace.push_back({{"iteration", it.iteration},
                     {"cost", it.cost},
                     {"time_s", it.time_s},
                     {"step_norm", it.step_norm}});
  const std::string cfa(raw::cfa_pattern_name(r.cfa));
  return {{"schema", kRadiometricSchema},
          {"inputs", inputs},
          {"units", {{"band_radiance", kBandRadianceUnit}, {"responsivity", kResponsivityUnit}}},
          {"sensor",
           {{"width", r.width},
            {"height", r.height},
            {"cfa", cfa},
            {"white_level_dn", r.white_level_dn}}},
          {"block_px", r.block_px},
          {"channels", channels},
          {"shutter_table", shutter},
          {"parameters", r.parameter_names},
          {"covariance", r.covariance},
          {"fit",
           {{"residuals", r.residuals},
            {"parameters", r.parameters},
            {"frames", r.frames},
            {"dark_frames", r.dark_frames},
            {"reduced_chi_square", r.reduced_chi_square},
            {"solver_message", r.solver_message},
            {"covariance_method", r.covariance_method},
            {"fit_time_s", r.fit_time_s},
            {"trace", trace}}},
          {"unidentifiable", r.unidentifiable},
          {"warnings", r.warnings}};
}

}  // namespace rv::calib

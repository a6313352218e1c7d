#include "rv/calib/ptc_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "rv/core/atomic_file.hpp"
#include "rv/core/build_info.hpp"
#include "rv/core/error.hpp"
#include "rv/report/line_plot.hpp"

namespace rv::calib {
namespace {

std::string number_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

nlohmann::json estimate_json(const PtcEstimate& e, const char* unit) {
  nlohmann::json j = {{"unit", unit}, {"note", e.note}};
  if (e.value) {
    j["value"] = *e.value;
    j["sigma"] =
        e.sigma ? nlohmann::json(*e.sigma) : nlohmann::json(nullptr);  // null: not estimated
  } else {
    j["value"] = nullptr;
    j["sigma"] = nullptr;
    j["unidentifiable"] = true;
  }
  return j;
}

nlohmann::json fit_json(const std::optional<LinearFitResult>& fit) {
  if (!fit)
    return nullptr;
  nlohmann::json trace = nlohmann::json::array();
  for (const FitIteration& it : fit->trace)
    trace.push_back({{"iteration", it.iteration},
                     {"cost", it.cost},
                     {"time_s", it.time_s},
                     {"step_norm", it.step_norm}});
  return {{"through_origin", fit->through_origin},
          {"slope", fit->slope},
          {"slope_sigma", fit->slope_sigma},
          {"intercept", fit->intercept},
          {"intercept_sigma", fit->intercept_sigma},
          {"slope_intercept_covariance", fit->slope_intercept_covariance},
          {"points", fit->points},
          {"reduced_chi_square", fit->reduced_chi_square},
          {"solver", fit->solver_message},
          {"iterations", trace}};
}

bool contains(const std::vector<std::size_t>& v, std::size_t i) {
  return std::find(v.begin(), v.end(), i) != v.end();
}

struct NamedFit {
  const char* name;
  const std::optional<LinearFitResult>* fit;
};
std::vector<NamedFit> fits_of(const ChannelPtcResult& c) {
  return {{"gain", &c.gain_fit},
          {"dark_variance", &c.dark_fit},
          {"responsivity", &c.responsivity_fit},
          {"linearity", &c.linearity_fit}};
}

std::string file_safe(const std::string& name) {
  std::string out;
  for (char ch : name)
    out += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_') ? ch : '_';
  return out.empty() ? "channel" : out;
}

}  // namespace

nlohmann::json to_json(const PtcReport& report) {
  nlohmann::json channels = nlohmann::json::array();
  for (const ChannelPtcResult& c : report.channels) {
    nlohmann::json range = {{"gain_fit_points", c.gain_fit_points},
                            {"linearity_fit_points", c.linearity_fit_points}};
    if (c.saturation_index)
      range["saturation_index"] = *c.saturation_index;
    else
      range["saturation_index"] = nullptr;
    range["saturation_note"] = c.saturation_note;
    nlohmann::json points = nlohmann::json::array();
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      const PtcPoint& p = c.points[i];
      nlohmann::json jp = {{"exposure_s", p.exposure_s},
                           {"mean_dn", p.mean_dn},
                           {"variance_dn2", p.variance_dn2},
                           {"dark_mean_dn", p.dark_mean_dn},
                           {"dark_variance_dn2", p.dark_variance_dn2},
                           {"saturated_fraction", p.saturated_fraction},
                           {"pixel_count", p.pixel_count},
                           {"dark_interpolated", p.dark_interpolated}};
      jp["photons_per_pixel"] =
          p.photons_per_pixel ? nlohmann::json(*p.photons_per_pixel) : nlohmann::json(nullptr);
      jp["linearity_deviation_pct"] =
          c.linearity_deviation_pct.size() > i && c.linearity_deviation_pct[i]
              ? nlohmann::json(*c.linearity_deviation_pct[i])
              : nlohmann::json(nullptr);
      points.push_back(jp);
    }
    nlohmann::json fits = nlohmann::json::object();
    for (const NamedFit& f : fits_of(c))
      fits[f.name] = fit_json(*f.fit);
    channels.push_back(
        {{"channel", c.channel},
         {"irradiation_measure", c.irradiation_measure.empty()
                                     ? nlohmann::json(nullptr)
                                     : nlohmann::json(c.irradiation_measure)},
         {"parameters",
          {{"system_gain_dn_per_e", estimate_json(c.system_gain_dn_per_e, "DN/e")},
           {"temporal_dark_noise_dn", estimate_json(c.temporal_dark_noise_dn, "DN")},
           {"temporal_dark_noise_e", estimate_json(c.temporal_dark_noise_e, "e")},
           {"saturation_signal_dn", estimate_json(c.saturation_signal_dn, "DN")},
           {"saturation_capacity_e", estimate_json(c.saturation_capacity_e, "e")},
           {"saturation_capacity_photons", estimate_json(c.saturation_capacity_photons, "photons")},
           {"responsivity_dn_per_photon", estimate_json(c.responsivity_dn_per_photon, "DN/photon")},
           {"quantum_efficiency", estimate_json(c.quantum_efficiency, "1")},
           {"linearity_error_min_pct", estimate_json(c.linearity_error_min_pct, "%")},
           {"linearity_error_max_pct", estimate_json(c.linearity_error_max_pct, "%")},
           {"dsnu_e", estimate_json(c.dsnu_e, "e")},
           {"prnu_pct", estimate_json(c.prnu_pct, "%")}}},
         {"ranges", range},
         {"fits", fits},
         {"points", points},
         {"warnings", c.warnings}});
  }
  return {{"schema", kPtcSchema},
          {"schema_version", kPtcSchemaVersion},
          {"software",
           std::string("rview ") + build_info::version + " (" + build_info::git_describe + ")"},
          {"standard", "EMVA 1288 Release 3.1 (2016)"},
          {"inputs", report.inputs},
          {"run_time_s", report.run_time_s},
          {"channels", channels}};
}

std::string points_csv(const PtcReport& report) {
  std::string out =
      "channel,index,exposure_s,photons_per_pixel,mean_dn,variance_dn2,dark_mean_dn,dark_variance_"
      "dn2,"
      "signal_dn,net_variance_dn2,saturated_fraction,in_gain_fit,in_linearity_fit,gain_fit_"
      "variance_dn2,"
      "linearity_deviation_pct\n";
  for (const ChannelPtcResult& c : report.channels) {
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      const PtcPoint& p = c.points[i];
      const double signal = p.mean_dn - p.dark_mean_dn;
      const bool deviation =
          c.linearity_deviation_pct.size() > i && c.linearity_deviation_pct[i].has_value();
      out += c.channel + "," + std::to_string(i) + "," + number_text(p.exposure_s) + "," +
             (p.photons_per_pixel ? number_text(*p.photons_per_pixel) : "") + "," +
             number_text(p.mean_dn) + "," + number_text(p.variance_dn2) + "," +
             number_text(p.dark_mean_dn) + "," + number_text(p.dark_variance_dn2) + "," +
             number_text(signal) + "," + number_text(p.variance_dn2 - p.dark_variance_dn2) + "," +
             number_text(p.saturated_fraction) + "," +
             (contains(c.gain_fit_points, i) ? "1" : "0") + "," +
             (contains(c.linearity_fit_points, i) ? "1" : "0") + "," +
             (c.gain_fit ? number_text(c.gain_fit->slope * signal) : "") + "," +
             (deviation ? number_text(*c.linearity_deviation_pct[i]) : "") + "\n";
    }
  }
  return out;
}

std::string fit_trace_csv(const PtcReport& report) {
  std::string out = "channel,fit,iteration,cost,time_s,step_norm\n";
  for (const ChannelPtcResult& c : report.channels)
    for (const NamedFit& f : fits_of(c))
      if (*f.fit)
        for (const FitIteration& it : (*f.fit)->trace)
          out += c.channel + "," + f.name + "," + std::to_string(it.iteration) + "," +
                 number_text(it.cost) + "," + number_text(it.time_s) + "," +
                 number_text(it.step_norm) + "\n";
  return out;
}

std::vector<std::filesystem::path> write_ptc_report(const PtcReport& report,
                                                    const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir))
    throw Error({.file = dir.string(), .expected = "an existing directory", .got = "none"},
                "report directory does not exist");
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  files.emplace_back(dir / "ptc-points.csv", points_csv(report));
  files.emplace_back(dir / "ptc-fit-trace.csv", fit_trace_csv(report));
  const auto add_png = [&](const std::filesystem::path& path, const report::PlotSpec& spec,
                           const std::vector<report::Series>& series) {
    const report::EncodedPlot plot = report::encode_line_plot_png(spec, series, path.string());
    files.emplace_back(path, std::string(plot.png.begin(), plot.png.end()));
  };
  std::vector<report::Series> cost_iteration, cost_time;
  for (const ChannelPtcResult& c : report.channels) {
    // Photon-transfer curve with the K fit range and line.
    report::Series all{.name = "steps"}, in_range{.name = "K fit range"}, line{.name = "K fit"};
    double x_max = 0.0;
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      const double x = c.points[i].mean_dn - c.points[i].dark_mean_dn;
      const double y = c.points[i].variance_dn2 - c.points[i].dark_variance_dn2;
      all.x.push_back(x);
      all.y.push_back(y);
      if (contains(c.gain_fit_points, i)) {
        in_range.x.push_back(x);
        in_range.y.push_back(y);
      }
      x_max = std::max(x_max, x);
    }
    std::vector<report::Series> ptc = {all};
    if (!in_range.x.empty())
      ptc.push_back(in_range);
    if (c.gain_fit && x_max > 0.0) {
      for (int k = 0; k <= 20; ++k) {
        const double x = x_max * k / 20.0;
        line.x.push_back(x);
        line.y.push_back(c.gain_fit->slope * x);
      }
      line.name = "K fit: " + number_text(c.gain_fit->slope).substr(0, 8) + " DN/e";
      ptc.push_back(line);
    }
    if (!c.points.empty())
      add_png(dir / ("ptc-" + file_safe(c.channel) + ".png"),
              {.title = "Photon transfer, channel " + c.channel + " (EMVA 1288 R3.1 sec. 6.6)",
               .x_label = "mean - dark mean, DN",
               .y_label = "variance - dark variance, DN^2"},
              ptc);
    // Linearity deviations.
    report::Series dev{.name = "deviation from the linearity fit"};
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      if (i >= c.linearity_deviation_pct.size() || !c.linearity_deviation_pct[i])
        continue;
      const PtcPoint& p = c.points[i];
      dev.x.push_back(c.irradiation_measure == "photons_per_pixel" ? *p.photons_per_pixel
                                                                   : p.exposure_s);
      dev.y.push_back(*c.linearity_deviation_pct[i]);
    }
    if (!dev.x.empty())
      add_png(dir / ("linearity-" + file_safe(c.channel) + ".png"),
              {.title = "Linearity, channel " + c.channel + " (5 % - 95 % of saturation)",
               .x_label = c.irradiation_measure == "photons_per_pixel" ? "photons per pixel"
                                                                       : "exposure time, s",
               .y_label = "deviation, %"},
              {dev});
    for (const NamedFit& f : fits_of(c)) {
      if (!*f.fit || (*f.fit)->trace.empty())
        continue;
      const auto& trace = (*f.fit)->trace;
      const double first = trace.front().cost > 0.0 ? trace.front().cost : 1.0;
      report::Series by_iteration{.name = c.channel + " " + f.name},
          by_time{.name = c.channel + " " + f.name};
      for (const FitIteration& it : trace) {
        by_iteration.x.push_back(it.iteration);
        by_iteration.y.push_back(it.cost / first);
        by_time.x.push_back(it.time_s);
        by_time.y.push_back(it.cost / first);
      }
      cost_iteration.push_back(by_iteration);
      cost_time.push_back(by_time);
    }
  }
  if (!cost_iteration.empty()) {
    add_png(dir / "ptc-fit-cost.png",
            {.title = "Fit cost against iteration",
             .x_label = "iteration",
             .y_label = "cost / initial cost"},
            cost_iteration);
    add_png(dir / "ptc-fit-time.png",
            {.title = "Fit cost against solver time",
             .x_label = "time, s",
             .y_label = "cost / initial cost"},
            cost_time);
  }
  std::vector<std::filesystem::path> written;
  for (const auto& [path, bytes] : files) {
    write_file_atomically(path, bytes);
    written.push_back(path);
  }
  return written;
}

}  // namespace rv::calib

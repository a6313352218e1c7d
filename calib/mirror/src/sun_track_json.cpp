// The sun track's "fit" object and run report (sun_track_fit.hpp).
#include <spdlog/fmt/fmt.h>

#include <sstream>

#include "iteration_report.hpp"
#include "rv/calib/mirror/sun_track_fit.hpp"
#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/report/convergence_report.hpp"

namespace rv::calib::mirror {
namespace {

nlohmann::json intrinsics_json(const UnifiedIntrinsics& in) {
  return {{"xi", in.xi},
          {"gamma1_px", in.gamma1_px},
          {"gamma2_px", in.gamma2_px},
          {"u0_px", in.u0_px},
          {"v0_px", in.v0_px},
          {"skew", in.skew},
          {"k1", in.k1},
          {"k2", in.k2},
          {"p1", in.p1},
          {"p2", in.p2}};
}

}  // namespace

nlohmann::json sun_track_json(const SunTrackResult& r, const Site& site,
                              const SunTrackOptions& options) {
  nlohmann::json frames = nlohmann::json::array();
  for (const SunFrame& f : r.used)
    frames.push_back({{"name", f.name},
                      {"time", f.time},
                      {"sun_zenith_deg", f.sun_zenith_deg},
                      {"sun_azimuth_deg", f.sun_azimuth_deg},
                      {"sun_enu", f.sun_enu},
                      {"centroid_px", {f.centroid.u_px, f.centroid.v_px}},
                      {"sigma_px", f.sigma_px},
                      {"predicted_px", {f.predicted.u_px, f.predicted.v_px}},
                      {"residual_px", f.residual_px}});
  nlohmann::json rejected = nlohmann::json::array();
  for (const RejectedView& v : r.rejected)
    rejected.push_back({{"name", v.name}, {"reason", v.reason}});
  nlohmann::json iterations = nlohmann::json::array();
  for (const IterationRecord& it : r.iterations)
    iterations.push_back({{"iteration", it.iteration},
                          {"cost", it.cost},
                          {"rms_px", it.rms_px},
                          {"time_s", it.time_s},
                          {"step_norm", it.step_norm}});
  nlohmann::json j{{"method", "sun track: Wahba/SVD start (Markley 1988), Ceres reprojection fit"},
                   {"site",
                    {{"latitude_deg", site.latitude_deg},
                     {"longitude_deg", site.longitude_deg},
                     {"elevation_m", site.elevation_m},
                     {"pressure_hpa", site.pressure_hpa},
                     {"temperature_c", site.temperature_c}}},
                   {"min_elevation_deg", options.min_elevation_deg},
                   {"heading_deg", r.heading_deg},
                   {"pitch_deg", r.pitch_deg},
                   {"roll_deg", r.roll_deg},
                   {"heading_sigma_deg", r.heading_sigma_deg},
                   {"pitch_sigma_deg", r.pitch_sigma_deg},
                   {"roll_sigma_deg", r.roll_sigma_deg},
                   {"rms_px", r.rms_px},
                   {"max_px", r.max_px},
                   {"initial_rms_px", r.initial_rms_px},
                   {"wahba_rms_deg", r.wahba_rms_deg},
                   {"reduced_chi_square", r.reduced_chi_square},
                   {"spread_deg", r.spread_deg},
                   {"free_parameters", r.free_parameters},
                   {"intrinsics_refined", r.intrinsics_refined},
                   {"intrinsics", intrinsics_json(r.intrinsics)},
                   {"intrinsics_sigma", intrinsics_json(r.sigma)},
                   {"covariance_note", r.covariance_note},
                   {"frames", frames},
                   {"rejected", rejected},
                   {"solver",
                    {{"report", r.solver_report},
                     {"termination", r.termination},
                     {"time_s", r.solve_time_s},
                     {"iterations", iterations}}}};
  return j;
}

std::vector<std::filesystem::path> write_sun_track_report(const SunTrackResult& r,
                                                          const std::filesystem::path& dir) {
  require_report_dir(dir);
  report::ConvergenceReport convergence =
      iteration_convergence("rview calib orient", r.iterations, "cost");
  convergence.extra["frames"] = r.used.size();
  convergence.extra["final_rms_px"] = r.rms_px;
  convergence.extra["heading_deg"] = r.heading_deg;
  convergence.extra["heading_sigma_deg"] = r.heading_sigma_deg;
  std::ostringstream frames;
  frames << "name,time,sun_zenith_deg,sun_azimuth_deg,centroid_u_px,centroid_v_px,sigma_px,"
            "predicted_u_px,predicted_v_px,residual_px\n";
  for (const SunFrame& f : r.used)
    frames << fmt::format("{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n",
                          csv_text(f.name), f.time, f.sun_zenith_deg, f.sun_azimuth_deg,
                          f.centroid.u_px, f.centroid.v_px, f.sigma_px, f.predicted.u_px,
                          f.predicted.v_px, f.residual_px);
  const report::ReportFiles files =
      report::write_convergence_report(convergence, dir / "orient-convergence");
  const std::filesystem::path frames_csv = dir / "orient-frames.csv";
  write_file_atomically(frames_csv, frames.str());
  return {files.json, files.csv, files.png, frames_csv};
}

}  // namespace rv::calib::mirror

#include "rv/calib/mirror/mirror_calibration_json.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>

#include "iteration_report.hpp"
#include "rv/core/atomic_file.hpp"
#include "rv/core/build_info.hpp"
#include "rv/core/error.hpp"
#include "rv/report/convergence_report.hpp"

namespace rv::calib::mirror {

nlohmann::json to_json(const MirrorCalibration& c, const nlohmann::json& inputs) {
  nlohmann::json intrinsics = nlohmann::json::object();
  for (const IntrinsicField& f : intrinsic_fields()) {
    const bool fixed = std::find(c.fixed.begin(), c.fixed.end(), f.name) != c.fixed.end();
    intrinsics[f.name] = {{"value", c.intrinsics.*f.member},
                          {"sigma", c.sigma.*f.member},
                          {"unit", f.unit},
                          {"fixed", fixed}};
  }
  nlohmann::json views = nlohmann::json::array();
  for (const ViewPose& v : c.views)
    views.push_back(
        {{"name", v.name},
         {"corners", v.corners},
         {"rms_px", v.rms_px},
         {"rotation_rad", {v.rotation[0], v.rotation[1], v.rotation[2]}},
         {"translation_m", {v.translation_m[0], v.translation_m[1], v.translation_m[2]}}});
  nlohmann::json rejected = nlohmann::json::array();
  for (const RejectedView& r : c.rejected)
    rejected.push_back({{"name", r.name}, {"reason", r.reason}});
  nlohmann::json iterations = nlohmann::json::array();
  for (const IterationRecord& it : c.iterations)
    iterations.push_back({{"iteration", it.iteration},
                          {"cost_px2", it.cost},
                          {"rms_px", it.rms_px},
                          {"time_s", it.time_s},
                          {"step_norm", it.step_norm}});
  return {
      {"schema", kMirrorCalibrationSchema},
      {"schema_version", kMirrorCalibrationSchemaVersion},
      {"software",
       std::string("rview ") + build_info::version + " (" + build_info::git_describe + ")"},
      {"model", "unified"},
      {"model_reference", "Mei & Rives, ICRA 2007 (docs/reference/mirror-model.md)"},
      {"pixel_convention", "OpenCV: pixel centres at integer coordinates, u right, v down"},
      {"image", {{"width_px", c.width_px}, {"height_px", c.height_px}}},
      {"intrinsics", intrinsics},
      {"rms_px", c.rms_px},
      {"corners", c.corners},
      {"free_parameters", c.free_parameters},
      {"reduced_chi_square_px2", c.reduced_chi_square_px2},
      {"covariance", {{"ok", c.covariance_ok}, {"note", c.covariance_note}}},
      {"views", views},
      {"rejected", rejected},
      {"initialisation",
       {{"principal_point_source", c.principal_point_source},
        {"principal_point_start_px", {c.principal_point_start.u_px, c.principal_point_start.v_px}},
        {"principal_point_initial_px",
         {c.principal_point_initial.u_px, c.principal_point_initial.v_px}},
        {"gamma_initial_px", c.gamma_initial_px},
        {"median_view_rms_px", c.initial_rms_px}}},
      {"solver",
       {{"termination", c.termination},
        {"report", c.solver_report},
        {"time_s", c.solve_time_s},
        {"iterations", iterations}}},
      {"inputs", inputs}};
}

std::vector<std::filesystem::path> write_mirror_report(const MirrorCalibration& c,
                                                       const std::filesystem::path& dir) {
  require_report_dir(dir);
  report::ConvergenceReport convergence =
      iteration_convergence("rview calib mirror", c.iterations, "cost_px2");
  convergence.extra["corners"] = c.corners;
  convergence.extra["final_rms_px"] = c.rms_px;
  std::ostringstream views;
  views << "name,corners,rms_px,rotation_x_rad,rotation_y_rad,rotation_z_rad,translation_x_m,"
           "translation_y_m,"
           "translation_z_m\n";
  for (const ViewPose& v : c.views) {
    const std::string name = csv_text(v.name);
    views << fmt::format("{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", name,
                         v.corners, v.rms_px, v.rotation[0], v.rotation[1], v.rotation[2],
                         v.translation_m[0], v.translation_m[1], v.translation_m[2]);
  }
  const report::ReportFiles files =
      report::write_convergence_report(convergence, dir / "mirror-convergence");
  const std::filesystem::path views_csv = dir / "mirror-views.csv";
  write_file_atomically(views_csv, views.str());
  return {files.json, files.csv, files.png, views_csv};
}

}  // namespace rv::calib::mirror

#include "iteration_report.hpp"

#include <spdlog/fmt/fmt.h>

#include "rv/core/error.hpp"

namespace rv::calib::mirror {

void require_report_dir(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir))
    throw Error({.file = dir.string(),
                 .field = "report_dir",
                 .expected = "an existing directory",
                 .got = "none"},
                "report directory does not exist");
}

report::ConvergenceReport iteration_convergence(std::string tool,
                                                const std::vector<IterationRecord>& iterations,
                                                const std::string& cost_key) {
  report::ConvergenceReport convergence;
  convergence.tool = std::move(tool);
  convergence.error_measure = "reprojection RMS px";
  convergence.parameter_name = "iteration";
  convergence.extra = {{cost_key, nlohmann::json::array()}};
  for (const IterationRecord& it : iterations) {
    convergence.points.push_back({fmt::format("iteration {}", it.iteration),
                                  static_cast<double>(it.iteration), it.rms_px, it.time_s});
    convergence.extra[cost_key].push_back(it.cost);
  }
  return convergence;
}

std::string csv_text(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos)
    return text;
  std::string quoted = "\"";
  for (char ch : text)
    quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

}  // namespace rv::calib::mirror

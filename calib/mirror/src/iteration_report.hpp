#pragma once
// What the mirror calibration's and the sun track's run reports share: the check that the
// report folder exists, the convergence report of a Ceres solve (reprojection RMS against
// iteration and time, the cost per iteration under `cost_key`), and CSV text quoting (RFC 4180).
#include <filesystem>
#include <string>
#include <vector>

#include "rv/calib/mirror/mirror_calibration.hpp"
#include "rv/report/convergence_report.hpp"

namespace rv::calib::mirror {

// rv::Error naming the folder and --report-dir when it is not an existing directory.
void require_report_dir(const std::filesystem::path& dir);

report::ConvergenceReport iteration_convergence(std::string tool,
                                                const std::vector<IterationRecord>& iterations,
                                                const std::string& cost_key);

// The text as a CSV field: quoted (with "" for ") when it holds a comma, quote or line break.
std::string csv_text(const std::string& text);

}  // namespace rv::calib::mirror

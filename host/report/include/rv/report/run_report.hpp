#pragma once
// The main job's HTML report (issue 11; docs/formats/demo-report.md): built from whatever
// artefacts a run folder (tools/demo.sh writes out/demo/) holds. Every number on the page is
// read from the run's files; a section whose files are missing says it was not produced by
// this run. A file that exists but is not valid JSON is an rv::Error naming it.
#include <filesystem>
#include <string>

#include "rv/report/html_report.hpp"

namespace rv::report {

// `report_dir` is the folder the HTML will be written to (image links are made relative to
// it); empty means `run_dir` itself (the report at RUN_DIR/report.html).
HtmlDocument build_run_report(const std::filesystem::path& run_dir,
                              const std::filesystem::path& report_dir = {});

// How the report prints a number: integers exactly (below 1e15), values of magnitude in
// [1e-3, 1e6) fixed to 4 significant digits, others in scientific notation with 4. Throws
// rv::Error for NaN or infinity.
std::string format_report_number(double value);

// "value ± sigma" with sigma to 2 significant digits and the value to the same decimal place
// (JCGM 100:2008, GUM section 7.2.6); sigma 0 gives "value ± 0". Throws rv::Error for
// non-finite input or a negative sigma.
std::string format_report_value_sigma(double value, double sigma);

}  // namespace rv::report

// rview report html RUN_DIR [-o FILE]
// The main job's HTML report (issue 11; docs/formats/demo-report.md) from a run folder such as
// out/demo: every number is read from the run's files (rv::report::build_run_report). With
// --json: {"report": FILE, "sections": n, "images": n, "missing": [inputs not produced]}.
#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>

#include <filesystem>
#include <memory>
#include <string>

#include "cli_support.hpp"
#include "rv/core/error.hpp"
#include "rv/report/run_report.hpp"

namespace rv::cli {

// Declared in cli_support.hpp by the integrator; repeated here so this file stands alone.
void add_report_html_command(CLI::App& report, const GlobalOptions& options);

namespace {
struct HtmlArgs {
  std::string run_dir, output;
};

void run_html(const GlobalOptions& options, const HtmlArgs& a) {
  const std::filesystem::path run_dir(a.run_dir);
  if (!std::filesystem::is_directory(run_dir))
    throw Error({.file = a.run_dir, .expected = "a run folder (e.g. out/demo)"}, "no such folder");
  const std::filesystem::path output =
      a.output.empty() ? run_dir / "report.html" : std::filesystem::path(a.output);
  const auto document =
      report::build_run_report(run_dir, output.parent_path().empty() ? "." : output.parent_path());
  report::write_html(output, document);
  const auto missing = document.missing();
  print_result(options,
               {{"report", output.string()},
                {"sections", document.sections.size()},
                {"images", document.image_count()},
                {"missing", missing}},
               [&] {
                 fmt::print(
                     "wrote {} ({} sections, {} images, {} inputs not produced by this run)\n",
                     output.string(), document.sections.size(), document.image_count(),
                     missing.size());
               });
}
}  // namespace

void add_report_html_command(CLI::App& report, const GlobalOptions& options) {
  auto a = std::make_shared<HtmlArgs>();
  CLI::App* html = report.add_subcommand(
      "html", "HTML report of a run folder (images, calibrations, validations, timings)");
  html->add_option("run_dir", a->run_dir, "Run folder, e.g. out/demo")->required();
  html->add_option("-o,--output", a->output, "HTML file to write (default RUN_DIR/report.html)");
  html->callback([&options, a] { run_html(options, *a); });
}

}  // namespace rv::cli

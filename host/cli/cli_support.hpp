#pragma once
// What every rview subcommand shares: the global options and the one way results are
// printed (a JSON object on stdout with --json, a short human summary otherwise).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "rv/core/error.hpp"

namespace rv::cli {

struct GlobalOptions {
  bool json = false;               // print machine-readable JSON on stdout
  std::string log_level = "warn";  // spdlog level for messages on stderr
};

// Prints `result` as one JSON document (with --json) or calls `human` to print a summary.
void print_result(const GlobalOptions& options, const nlohmann::json& result,
                  const std::function<void()>& human);

// rv::Error "report directory does not exist" naming --report-dir unless `dir` is empty or an
// existing directory. Every command checks it before any work, so that a long fit does not
// end in a refusal, and none creates the folder behind a misspelt path.
void require_report_dir(const std::string& dir);

// Library errors name the field of the options or file they check ("height",
// "rim_zenith_deg", "series"), never a command-line flag (issue 23): the command line maps
// them. The error's field becomes the flag of the command that ran when that command (or a
// parent: the global options) has an option for it — "--" + the field with '_' as '-', or an
// alias where the flag is spelt otherwise (rim_zenith_deg → --rim-deg). Anything else is
// returned unchanged.
Error with_flag_names(const CLI::App& app, const Error& error);

// `result` with "files": the paths written, in order (what every command that writes files
// prints, with and without --json).
nlohmann::json with_written_files(nlohmann::json result,
                                  const std::vector<std::filesystem::path>& written);

// Each file of subcommands registers its commands on the top-level app.
void add_color_commands(CLI::App& app, const GlobalOptions& options);
void add_spectrum_commands(CLI::App& app, const GlobalOptions& options);
void add_image_commands(CLI::App& app, const GlobalOptions& options);
void add_chart_commands(CLI::App& app, const GlobalOptions& options);
void add_sun_commands(CLI::App& app, const GlobalOptions& options);
void add_simulate_commands(CLI::App& app, const GlobalOptions& options);
void add_decode_commands(CLI::App& app, const GlobalOptions& options);
void add_calib_commands(CLI::App& app, const GlobalOptions& options);
// `rview calib sphere` on the calib group (host/cli/calib_sphere_command.cpp).
void add_calib_sphere_command(CLI::App& calib, const GlobalOptions& options);
// `rview calib mirror` on the calib group (host/cli/calib_mirror_command.cpp).
void add_calib_mirror_command(CLI::App& calib, const GlobalOptions& options);
// `rview calib orient` on the calib group (host/cli/calib_orient_command.cpp).
void add_calib_orient_command(CLI::App& calib, const GlobalOptions& options);
// `rview calib checker` on the calib group (host/cli/calib_checker_command.cpp).
void add_calib_checker_command(CLI::App& calib, const GlobalOptions& options);
// `rview validate …` (host/cli/validate_commands.cpp).
void add_validate_commands(CLI::App& app, const GlobalOptions& options);
// `rview apply-calib` (host/cli/apply_calib_command.cpp).
void add_apply_calib_commands(CLI::App& app, const GlobalOptions& options);
void add_ingest_commands(CLI::App& app, const GlobalOptions& options);
void add_lwir_commands(CLI::App& app, const GlobalOptions& options);
// `rview clear-sky` (host/cli/clear_sky_commands.cpp) and `rview thermal`
// (host/cli/thermal_commands.cpp).
void add_clear_sky_commands(CLI::App& app, const GlobalOptions& options);
void add_thermal_commands(CLI::App& app, const GlobalOptions& options);
// `rview sky fill` (host/cli/sky_commands.cpp).
void add_sky_commands(CLI::App& app, const GlobalOptions& options);
void add_unwarp_commands(CLI::App& app, const GlobalOptions& options);
void add_bundle_commands(CLI::App& app, const GlobalOptions& options);
// `rview render`, `rview model` (host/cli/render_command.cpp) and `rview validate furnace|thermal`
// (host/cli/render_validation_commands.cpp, on the validate group).
void add_render_commands(CLI::App& app, const GlobalOptions& options);
// `rview report plot` (host/cli/report_plot_command.cpp).
void add_report_commands(CLI::App& app, const GlobalOptions& options);
void add_demo_commands(CLI::App& app, const GlobalOptions& options);
// `rview report html` on the report group (host/cli/report_html_command.cpp).
void add_report_html_command(CLI::App& report, const GlobalOptions& options);
// `rview batch` (host/cli/batch_command.cpp).
void add_batch_command(CLI::App& app, const GlobalOptions& options);
void add_render_validation_commands(CLI::App& validate, const GlobalOptions& options);

}  // namespace rv::cli

// rview: the host tool. Every subcommand reports numbers as JSON with --json; every error is
// caught here and printed as one sentence on stderr with a non-zero exit.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>

#include "cli_support.hpp"
#include "rv/core/build_info.hpp"
#include "rv/core/error.hpp"
#include "rv/core/logging.hpp"

namespace {

constexpr int kExitUsage = 2;    // bad command line
constexpr int kExitFailure = 1;  // bad input data or a failed operation

std::string version_text() {
  return std::string("rview ") + rv::build_info::version + " (" + rv::build_info::git_describe +
         ")";
}

}  // namespace

int main(int argc, char** argv) {
  rv::cli::GlobalOptions options;
  CLI::App app{"rview: RenderView host tool (calibrated radiance, spectra, colour, rendering)"};
  app.set_version_flag("--version", version_text());
  app.add_flag("--json", options.json, "Print results as one JSON document on stdout");
  app.add_option("--log-level", options.log_level,
                 "Messages on stderr: trace, debug, info, warn, error, critical, off")
      ->capture_default_str();
  app.require_subcommand(1);
  app.fallthrough();  // --json may be given after the subcommand too

  rv::cli::add_color_commands(app, options);
  rv::cli::add_spectrum_commands(app, options);
  rv::cli::add_image_commands(app, options);
  rv::cli::add_chart_commands(app, options);
  rv::cli::add_sun_commands(app, options);
  rv::cli::add_simulate_commands(app, options);
  rv::cli::add_decode_commands(app, options);
  rv::cli::add_calib_commands(app, options);
  rv::cli::add_apply_calib_commands(app, options);
  rv::cli::add_ingest_commands(app, options);
  rv::cli::add_lwir_commands(app, options);
  rv::cli::add_validate_commands(app, options);
  rv::cli::add_clear_sky_commands(app, options);
  rv::cli::add_thermal_commands(app, options);
  rv::cli::add_sky_commands(app, options);
  rv::cli::add_unwarp_commands(app, options);
  rv::cli::add_bundle_commands(app, options);
  rv::cli::add_render_commands(app, options);
  rv::cli::add_report_commands(app, options);
  rv::cli::add_demo_commands(app, options);
  rv::cli::add_report_html_command(*app.get_subcommand("report"), options);
  rv::cli::add_batch_command(app, options);

  // Logging must be set up before any subcommand callback runs.
  app.parse_complete_callback([&options] { rv::init_logging(options.log_level); });

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& success) {
    return app.exit(success);  // --help, --version
  } catch (const CLI::ParseError& error) {
    // CLI11 checks required options before leftover arguments, so a misspelt option or
    // subcommand would otherwise be reported as "--lab1 is required": name it instead.
    const auto leftovers = app.remaining(true);
    if (!leftovers.empty()) {
      std::cerr << "rview: unknown argument '" << leftovers.front() << "' (see 'rview --help')\n";
    } else {
      std::cerr << "rview: " << error.what() << " (see 'rview --help')\n";
    }
    return kExitUsage;
  } catch (const rv::Error& error) {
    std::cerr << "rview: " << rv::cli::with_flag_names(app, error).what() << '\n';
    return kExitFailure;
  } catch (const std::exception& error) {
    std::cerr << "rview: unexpected error: " << error.what() << '\n';
    return kExitFailure;
  }
  return 0;
}

// rview demo [--dry-run]
// Issue 11: the main job by its name. It is tools/demo.sh of the source tree this rview was
// built from (the README's first command: it checks the Debian packages, brings the build up
// to date — a no-op when it is — and runs every stage on the simulated rig into out/demo/,
// ending with the report's path). rview runs that script rather than a copy of its steps,
// so the two never drift apart.
#include <unistd.h>

#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>

#include "cli_support.hpp"
#include "rv/core/error.hpp"

namespace rv::cli {
namespace {

namespace fs = std::filesystem;

struct DemoArgs {
  bool dry_run = false;
};

void run_demo(const GlobalOptions& options, const DemoArgs& args) {
  const fs::path source = RV_SOURCE_DIR;
  const fs::path script = source / "tools/demo.sh";
  if (!fs::is_regular_file(script)) {
    throw Error({.file = script.string(), .expected = "the source tree rview was built from"},
                "the main job is the source tree's tools/demo.sh, which is not there");
  }
  if (args.dry_run) {
    print_result(options,
                 {{"script", script.string()},
                  {"working_directory", source.string()},
                  {"report", (source / "out/demo/report.html").string()}},
                 [&] { fmt::print("would run {} in {}\n", script.string(), source.string()); });
    return;
  }
  fs::current_path(source);
  ::execl("/bin/bash", "bash", script.c_str(), static_cast<char*>(nullptr));
  throw Error({.file = "/bin/bash", .expected = "a shell to run " + script.string()},
              std::string("cannot start the main job: ") + std::strerror(errno));
}

}  // namespace

void add_demo_commands(CLI::App& app, const GlobalOptions& options) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* demo = app.add_subcommand(
      "demo",
      "The main job on the built-in simulated rig (tools/demo.sh): calibrations, the daemon's "
      "capture, the bundle, the tank rendered and inserted, a batch, out/demo/report.html");
  demo->add_flag("--dry-run", args->dry_run,
                 "Print the script and where the report goes; run nothing");
  demo->callback([&options, args] { run_demo(options, *args); });
}

}  // namespace rv::cli

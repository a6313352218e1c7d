// rview ingest SESSION [--card DIR]... [-o REPORT.json] [--no-verify] [--tolerance S]: checks
// the tethered downloads of a session against their recorded SHA-256 and finds, on camera
// cards, the images of cameras that were not tethered (matched by serial, EXIF
// DateTimeOriginal with a fitted clock offset, and the frame counter). Never moves or alters
// anything. Exit status 1 when a stored image fails its check or a card image is missing.
#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/ingest/ingest.hpp"

namespace rv::cli {
namespace {

struct IngestArgs {
  std::string session{};
  std::vector<std::string> cards{};
  std::string output{};
  double tolerance_s = 2.0;
  bool no_verify = false;
};

void run_ingest(const GlobalOptions& options, const IngestArgs& args) {
  ingest::IngestOptions o;
  for (const auto& c : args.cards)
    o.card_dirs.emplace_back(c);
  o.match_tolerance_s = args.tolerance_s;
  o.verify_hashes = !args.no_verify;
  const ingest::IngestReport report = ingest::ingest_session(args.session, o);
  if (!args.output.empty())
    write_file_atomically(args.output, report.json.dump(2) + "\n");
  const auto& s = report.summary;
  print_result(options, report.json, [&] {
    fmt::print(
        "{}: {} captures; stored images {} {}, {} bad; on cards {} matched, {} missing; "
        "{} card files unmatched, {} unreadable\n",
        args.session, report.json["captures"].get<std::size_t>(), s.stored_ok,
        o.verify_hashes ? "verified" : "present", s.stored_bad, s.on_card_matched,
        s.on_card_missing, s.card_files_unmatched, s.card_files_unreadable);
    for (const auto& j : report.json["stored"])
      if (j["status"] == "bad")
        fmt::print("  bad: {}: {}\n", j["file"].get<std::string>(),
                   j["problem"].get<std::string>());
    for (const auto& j : report.json["missing"])
      fmt::print("  missing: capture {} camera {}: {}\n", j["capture_id"].get<long long>(),
                 j["camera"].get<std::string>(), j["problem"].get<std::string>());
  });
  if (!s.clean())
    throw Error(
        {.file = args.session, .expected = "every stored image intact and every card image found"},
        fmt::format("{} stored image(s) failed the check, {} card image(s) missing{}", s.stored_bad,
                    s.on_card_missing,
                    args.output.empty() ? "" : " (details in " + args.output + ")"));
}

}  // namespace

void add_ingest_commands(CLI::App& app, const GlobalOptions& options) {
  auto args = std::make_shared<IngestArgs>();
  CLI::App* cmd = app.add_subcommand(
      "ingest",
      "Verify a session's downloads and match camera-card files to its captures (read-only)");
  cmd->add_option("session", args->session, "Session directory (ROOT/NAME)")->required();
  cmd->add_option("--card", args->cards, "A camera card (mounted) or a copy of one; repeatable");
  cmd->add_option("-o,--output", args->output, "Write the report (rv.ingest/1 JSON)");
  cmd->add_option("--tolerance", args->tolerance_s,
                  "Largest |camera time − capture time − offset|, s")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--no-verify", args->no_verify,
                "Skip re-hashing the stored images (presence only)");
  cmd->callback([&options, args] { run_ingest(options, *args); });
}

}  // namespace rv::cli

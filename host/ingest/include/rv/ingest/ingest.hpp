#pragma once
// `rview ingest SESSION [--card DIR]...`: checks what a session holds and finds, on camera
// cards, the images of cameras that were not tethered. Nothing is moved, renamed or altered:
// the session is opened read-only, the cards are only read. The report (rv.ingest/1,
// docs/formats/ingest-report.md) says, per capture and camera, where the image is and
// whether it is what the session recorded.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/ingest/session_catalogue.hpp"

namespace rv::ingest {

struct IngestOptions {
  std::vector<std::filesystem::path> card_dirs{};
  double match_tolerance_s = 2.0;  // EXIF's whole seconds + shutter lag + the UTC stamp's error
  bool verify_hashes = true;
};

struct IngestSummary {
  std::size_t stored_ok = 0, stored_bad = 0;  // tethered downloads verified / failing
  std::size_t on_card_matched = 0, on_card_missing = 0;
  std::size_t card_files_unmatched = 0, card_files_unreadable = 0;
  bool clean() const noexcept { return stored_bad == 0 && on_card_missing == 0; }
};

struct IngestReport {
  nlohmann::json json{};
  IngestSummary summary{};
};

// rv::Error for a session that cannot be read or a card directory that does not exist;
// problems with single files are findings in the report, not errors.
IngestReport ingest_session(const std::filesystem::path& session_dir, const IngestOptions& options);

}  // namespace rv::ingest

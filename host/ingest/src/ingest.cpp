#include "rv/ingest/ingest.hpp"

#include <algorithm>
#include <cctype>
#include <ctime>
#include <map>
#include <set>

#include "rv/core/error.hpp"
#include "rv/firmware/file_hash.hpp"
#include "rv/ingest/card_matching.hpp"
#include "rv/raw/raw_identity.hpp"

namespace rv::ingest {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json verify_stored(const SessionCatalogue& s, const CatalogueCapture& c, const CatalogueCamera& cam,
                   IngestSummary& summary, bool verify) {
  const fs::path path = s.dir / "captures" / std::to_string(c.id) / cam.file_name.value_or("");
  json j{{"capture_id", c.id}, {"camera", cam.camera_id}, {"file", path.string()}};
  std::string problem;
  if (!cam.file_name || !cam.sha256 || !cam.size_bytes) {
    problem = "the session records no file, hash or size for this stored image";
  } else if (!fs::is_regular_file(path)) {
    problem = "missing from the session directory";
  } else if (verify) {
    const std::optional<firmware::StoredFile> found = firmware::hash_file(path);
    if (!found)
      problem = "cannot be read";
    else if (found->size_bytes != static_cast<std::uint64_t>(*cam.size_bytes))
      problem = "size " + std::to_string(found->size_bytes) + " B, the session recorded " +
                std::to_string(*cam.size_bytes) + " B";
    else if (found->sha256 != *cam.sha256)
      problem = "SHA-256 " + found->sha256 + " differs from the recorded " + *cam.sha256;
  }
  j["status"] = problem.empty() ? (verify ? "verified" : "present") : "bad";
  if (!problem.empty())
    j["problem"] = problem;
  (problem.empty() ? summary.stored_ok : summary.stored_bad) += 1;
  return j;
}

bool raw_extension(const fs::path& p) {
  static const std::set<std::string> kRaw = {".nef", ".nrw", ".dng", ".crw", ".cr2", ".cr3",
                                             ".kdc", ".dcr", ".arw", ".srf", ".sr2", ".orf",
                                             ".raf", ".rw2", ".pef", ".srw", ".3fr", ".erf",
                                             ".mrw", ".mos", ".iiq", ".x3f", ".raw"};
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return kRaw.contains(ext);
}

// "YYYY-MM-DDTHH:MM:SS" read as if UTC (the offset to real UTC is fitted).
double camera_seconds(const std::string& t) {
  std::tm tm{};
  if (std::sscanf(t.c_str(), "%d-%d-%dT%d:%d:%d", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour,
                  &tm.tm_min, &tm.tm_sec) != 6)
    return std::nan("");
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  return static_cast<double>(timegm(&tm));
}

struct ScannedFile {
  fs::path path{};
  raw::RawIdentity id{};
};

}  // namespace

IngestReport ingest_session(const fs::path& session_dir, const IngestOptions& options) {
  // Absolute paths in the report: rview bundle --ingest reads the card files and checks the
  // session from wherever it runs.
  const SessionCatalogue s = read_session_catalogue(fs::absolute(session_dir));
  std::vector<fs::path> card_dirs;
  for (const auto& dir : options.card_dirs)
    card_dirs.push_back(fs::absolute(dir));
  for (const auto& dir : card_dirs)
    if (!fs::is_directory(dir))
      throw Error({.file = dir.string(),
                   .field = "card",
                   .expected = "a directory (a mounted card or a copy)"},
                  "no such card directory");
  IngestReport report;
  IngestSummary& summary = report.summary;

  // 1. Tethered downloads against their recorded hashes; captures not in a final state.
  json stored = json::array(), pending = json::array();
  for (const auto& c : s.captures) {
    if (c.state == "pending")
      pending.push_back(c.id);
    for (const auto& cam : c.cameras)
      if (cam.download_state == "stored")
        stored.push_back(verify_stored(s, c, cam, summary, options.verify_hashes));
  }

  // 2. The cards: every raw file, read for its camera, serial, time and frame counter.
  std::vector<ScannedFile> scanned;
  json unreadable = json::array();
  std::size_t skipped = 0;
  for (const auto& dir : card_dirs) {
    std::vector<fs::path> paths;
    for (const auto& e :
         fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied))
      if (e.is_regular_file())
        paths.push_back(e.path());
    std::sort(paths.begin(), paths.end());
    for (const auto& p : paths) {
      if (!raw_extension(p)) {
        ++skipped;
        continue;
      }
      try {
        scanned.push_back({p, raw::read_raw_identity(p)});
        if (!scanned.back().id.timestamp_camera_clock) {
          unreadable.push_back(
              {{"file", p.string()}, {"problem", "no DateTimeOriginal: cannot be placed in time"}});
          scanned.pop_back();
        }
      } catch (const Error& e) {
        unreadable.push_back({{"file", p.string()}, {"problem", e.what()}});
      }
    }
  }
  summary.card_files_unreadable = unreadable.size();

  // 3. Per camera left on its card: its files (by serial, else by model), then the matching.
  std::vector<bool> claimed(scanned.size(), false);
  json cameras = json::array(), on_card = json::array(), missing = json::array();
  for (const RigCamera& cam : s.cameras) {
    // An image is looked for on the cards when rigd left it there (on_card) and also when its
    // download failed or never came (failed, absent): a camera that fired keeps its image on
    // its card, and without the card the capture lacks it, so it is reported missing.
    std::vector<CaptureTime> wanted;
    std::map<std::int64_t, std::string> state_of;
    for (const auto& c : s.captures)
      for (const auto& cc : c.cameras)
        if (cc.camera_id == cam.id &&
            (cc.download_state == "on_card" || cc.download_state == "failed" ||
             cc.download_state == "absent")) {
          wanted.push_back({c.id, static_cast<double>(c.requested_utc_ns) * 1e-9});
          state_of[static_cast<std::int64_t>(c.id)] = cc.download_state;
        }
    if (wanted.empty())
      continue;
    std::vector<std::size_t> mine;
    std::vector<CardFile> files;
    for (std::size_t k = 0; k < scanned.size(); ++k) {
      const auto& id = scanned[k].id;
      const bool ours = cam.serial
                            ? id.serial == *cam.serial
                            : !id.model.empty() && cam.model.find(id.model) != std::string::npos;
      if (!ours || claimed[k])
        continue;
      mine.push_back(k);
      files.push_back(
          {scanned[k].path.string(), camera_seconds(*id.timestamp_camera_clock), id.image_number});
    }
    const CardMatching m = match_card_files(wanted, files, options.match_tolerance_s);
    for (const auto& match : m.matches) {
      const ScannedFile& f = scanned[mine[match.file]];
      claimed[mine[match.file]] = true;
      json j{{"capture_id", match.capture_id},
             {"camera", cam.id},
             {"file", f.path.string()},
             {"camera_clock", *f.id.timestamp_camera_clock},
             {"residual_s", match.residual_s},
             {"order_by_file_name", match.order_by_name},
             {"download_state", state_of[static_cast<std::int64_t>(match.capture_id)]}};
      j["image_number"] = f.id.image_number ? json(*f.id.image_number) : json(nullptr);
      on_card.push_back(j);
    }
    for (const auto id : m.unmatched_captures)
      missing.push_back(
          {{"capture_id", id},
           {"camera", cam.id},
           {"download_state", state_of[static_cast<std::int64_t>(id)]},
           {"problem", files.empty()
                           ? "no file of this camera on the cards given"
                           : "no card file within the tolerance of this capture's time"}});
    summary.on_card_matched += m.matches.size();
    summary.on_card_missing += m.unmatched_captures.size();
    cameras.push_back(
        {{"camera", cam.id},
         {"serial", cam.serial ? json(*cam.serial) : json(nullptr)},
         {"identified_by", cam.serial ? "serial" : "model (the rig file gives no serial)"},
         {"card_files", files.size()},
         {"clock_offset_s", m.clock_offset_s ? json(*m.clock_offset_s) : json(nullptr)},
         {"pairs_supporting_offset", m.pairs_supporting_offset},
         {"warnings", m.warnings}});
  }
  json unmatched = json::array();
  for (std::size_t k = 0; k < scanned.size(); ++k) {
    if (claimed[k])
      continue;
    const auto& id = scanned[k].id;
    unmatched.push_back({{"file", scanned[k].path.string()},
                         {"serial", id.serial},
                         {"model", id.model},
                         {"camera_clock", *id.timestamp_camera_clock}});
  }
  summary.card_files_unmatched = unmatched.size();
  report.json = {{"schema", "rv.ingest/1"},
                 {"session", s.dir.string()},
                 {"session_name", s.name},
                 {"captures", s.captures.size()},
                 {"pending_captures", pending},
                 {"stored", stored},
                 {"on_card", on_card},
                 {"missing", missing},
                 {"unmatched_card_files", unmatched},
                 {"unreadable_card_files", unreadable},
                 {"skipped_non_raw_files", skipped},
                 {"cameras", cameras},
                 {"match_tolerance_s", options.match_tolerance_s},
                 {"hashes_verified", options.verify_hashes},
                 {"summary",
                  {{"stored_ok", summary.stored_ok},
                   {"stored_bad", summary.stored_bad},
                   {"on_card_matched", summary.on_card_matched},
                   {"on_card_missing", summary.on_card_missing},
                   {"card_files_unmatched", summary.card_files_unmatched},
                   {"card_files_unreadable", summary.card_files_unreadable},
                   {"clean", summary.clean()}}}};
  return report;
}

}  // namespace rv::ingest

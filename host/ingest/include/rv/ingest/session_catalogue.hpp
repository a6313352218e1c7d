#pragma once
// What a session says it holds, read without changing it: the captures, each camera's part
// (stored file with its SHA-256, left on the card, absent, failed) and the rig's cameras
// from the session's copy of the rig file. The database is opened read-only (SQLite
// "mode=ro", or "immutable=1" when the card is write-protected and no -shm can be made),
// so no recovery runs: pending captures are reported as such. Format:
// docs/formats/session-store.md.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rv::ingest {

struct CatalogueCamera {
  std::string camera_id{};
  std::string download_state{};  // pending, stored, failed, on_card, absent
  std::optional<std::string> file_name{};
  std::optional<std::string> sha256{};
  std::optional<std::int64_t> size_bytes{};
};

struct CatalogueCapture {
  std::int64_t id = 0;
  std::string state{};  // pending, complete, incomplete
  std::int64_t requested_utc_ns = 0;
  std::string utc_source{};
  std::optional<std::int64_t> utc_uncertainty_ns{};
  std::vector<CatalogueCamera> cameras{};
};

struct RigCamera {
  std::string id{}, model{};
  std::optional<std::string> serial{};
};

struct SessionCatalogue {
  std::filesystem::path dir{};
  std::string name{};
  std::vector<CatalogueCapture> captures{};  // by id
  std::vector<RigCamera> cameras{};          // from rig.toml
};

// rv::Error naming the file when the directory, its session.sqlite or rig.toml is missing or
// is not a RenderView session (application_id, schema version).
SessionCatalogue read_session_catalogue(const std::filesystem::path& session_dir);

}  // namespace rv::ingest

#include "rv/ingest/session_catalogue.hpp"

#include <string>

#include "rv/core/error.hpp"
#include "rv/firmware/rig_config.hpp"
#include "rv/firmware/session_reader.hpp"

namespace rv::ingest {

namespace fs = std::filesystem;

SessionCatalogue read_session_catalogue(const fs::path& session_dir) {
  if (!fs::is_directory(session_dir))
    throw Error({.file = session_dir.string(), .expected = "a session directory (ROOT/NAME)"},
                "no such session");
  const firmware::SessionReader session = firmware::SessionReader::open(session_dir);
  SessionCatalogue out;
  out.dir = session_dir;
  out.name = session.info("name").value_or("");
  for (const firmware::StoredCaptureRow& row : session.captures())
    out.captures.push_back({.id = row.id,
                            .state = row.state,
                            .requested_utc_ns = row.requested_utc_ns,
                            .utc_source = row.utc_source,
                            .utc_uncertainty_ns = row.utc_uncertainty_ns});
  std::size_t at = 0;
  for (const firmware::StoredCameraRow& row : session.cameras()) {  // by capture id, as captures
    while (at < out.captures.size() && out.captures[at].id < row.capture_id)
      ++at;
    if (at == out.captures.size() || out.captures[at].id != row.capture_id)
      continue;  // foreign keys forbid it
    out.captures[at].cameras.push_back({.camera_id = row.camera_id,
                                        .download_state = row.download_state,
                                        .file_name = row.file_name,
                                        .sha256 = row.sha256,
                                        .size_bytes = row.size_bytes});
  }
  const fs::path rig = session_dir / "rig.toml";
  if (!fs::is_regular_file(rig))
    throw Error({.file = rig.string(), .expected = "the session's copy of its rig file"},
                "session without rig.toml");
  for (const auto& c : firmware::load_rig_config(rig).cameras)
    out.cameras.push_back({.id = c.id, .model = c.model, .serial = c.serial});
  return out;
}

}  // namespace rv::ingest

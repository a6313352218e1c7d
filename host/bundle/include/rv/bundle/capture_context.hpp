#pragma once
// What a session recorded about one capture, read without changing the session (SQLite
// mode=ro, or immutable=1 on a write-protected card): when it was (UTC with its source and
// uncertainty), where (the GNSS fix the daemon chose for it), the weather (the met values it
// interpolated), and each camera's stored image with the camera's role from the session's
// copy of the rig file. Format: docs/formats/session-store.md ("capture_sensors").
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace rv::bundle {

struct CaptureSite {
  double latitude_deg = 0, longitude_deg = 0;
  double height_m = 0;           // ellipsoidal height, else altitude above mean sea level
  std::string height_reference;  // "ellipsoid" or "msl"
  std::int64_t age_ns = 0;       // capture time − fix time
  bool stale = false;
};

struct CaptureContext {
  std::filesystem::path session_dir;
  std::int64_t capture_id = 0;
  std::string state;  // complete, incomplete, pending
  std::int64_t utc_ns = 0;
  std::string utc_source;  // gnss_pps, gnss, ntp, free_running
  std::optional<std::int64_t> utc_uncertainty_ns;
  std::optional<CaptureSite> site;  // none: no fix with a position in the session
  nlohmann::json met = nullptr;     // the met values used (object) or null: none
  std::optional<std::int64_t> met_age_ns;
  bool met_stale = false;
  std::map<std::string, std::filesystem::path> images_by_role;  // "up", "down", "range"
  std::filesystem::path rig_file;                               // the session's rig.toml
};

// rv::Error naming the session file and the field when the session cannot be read, the
// capture does not exist or is not complete, or its sensors row is missing.
CaptureContext read_capture_context(const std::filesystem::path& session_dir,
                                    std::int64_t capture_id);

}  // namespace rv::bundle

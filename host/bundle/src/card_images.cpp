#include "rv/bundle/card_images.hpp"

#include <system_error>

#include "rv/core/error.hpp"
#include "rv/firmware/rig_config.hpp"
#include "rv/image/sidecar.hpp"

namespace rv::bundle {

namespace fs = std::filesystem;

namespace {

fs::path canonical_or_self(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal() : c;
}

}  // namespace

std::vector<CardImage> add_card_images(CaptureContext& capture, const fs::path& ingest_report) {
  const nlohmann::json report = image::read_json_file(ingest_report);  // names file, line:column
  const std::string file = ingest_report.string();
  if (!report.is_object() || report.value("schema", "") != "rv.ingest/1") {
    throw Error({.file = file, .field = "schema", .expected = "rv.ingest/1 (rview ingest -o)"},
                "not an ingest report");
  }
  const auto session = report.find("session");
  if (session == report.end() || !session->is_string() ||
      canonical_or_self(session->get<std::string>()) != canonical_or_self(capture.session_dir)) {
    throw Error({.file = file,
                 .field = "session",
                 .expected = "the session " + capture.session_dir.string(),
                 .got = session != report.end() ? session->dump() : "nothing"},
                "the ingest report is of another session: run rview ingest on this one");
  }
  const auto on_card = report.find("on_card");
  if (on_card == report.end() || !on_card->is_array()) {
    throw Error({.file = file, .field = "on_card", .expected = "an array"}, "bad ingest report");
  }
  const firmware::RigConfig rig = firmware::load_rig_config(capture.rig_file);
  std::vector<CardImage> added;
  for (std::size_t i = 0; i < on_card->size(); ++i) {
    const nlohmann::json& entry = (*on_card)[i];
    const std::string field = "on_card[" + std::to_string(i) + "]";
    if (!entry.is_object() || !entry.contains("capture_id") ||
        !entry["capture_id"].is_number_integer() || !entry.contains("camera") ||
        !entry["camera"].is_string() || !entry.contains("file") || !entry["file"].is_string()) {
      throw Error({.file = file, .field = field, .expected = "capture_id, camera and file"},
                  "bad ingest report");
    }
    if (entry["capture_id"].get<std::int64_t>() != capture.capture_id)
      continue;
    const std::string camera = entry["camera"].get<std::string>();
    const firmware::CameraConfig* config = nullptr;
    for (const auto& c : rig.cameras)
      if (c.id == camera)
        config = &c;
    if (config == nullptr) {
      throw Error({.file = file,
                   .field = field + ".camera",
                   .expected = "a camera of " + capture.rig_file.string(),
                   .got = camera},
                  "the ingest report names a camera the rig file lacks");
    }
    const std::string role(firmware::to_string(config->role));
    if (capture.images_by_role.count(role))
      continue;  // the tethered download stands
    const fs::path image = entry["file"].get<std::string>();
    if (!fs::is_regular_file(image)) {
      throw Error({.file = file,
                   .field = field + ".file",
                   .expected = "the card file (is the card mounted?)",
                   .got = image.string()},
                  "card image not found");
    }
    capture.images_by_role[role] = image;
    added.push_back({role, camera, image});
  }
  return added;
}

}  // namespace rv::bundle

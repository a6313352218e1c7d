#pragma once
// Images a capture left on a camera's card (a card camera such as the Nikon D1x, or a
// download that failed), found on the card afterwards by `rview ingest --card … -o
// ingest.json` (rv.ingest/1, docs/formats/ingest-report.md). The bundle takes each matched
// file of this capture in place of the tethered download it lacks; the originals are only
// read.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "rv/bundle/capture_context.hpp"

namespace rv::bundle {

struct CardImage {
  std::string role;    // up, down, range
  std::string camera;  // the rig file's camera id
  std::filesystem::path file;
};

// Adds the ingest report's on_card matches of capture.capture_id to capture.images_by_role
// (a role with a stored image keeps it) and returns those it added. rv::Error naming the
// report and the field if it is not an rv.ingest/1 report of this session, names a camera the
// rig file lacks, or names a card file that is not there.
std::vector<CardImage> add_card_images(CaptureContext& capture,
                                       const std::filesystem::path& ingest_report);

}  // namespace rv::bundle

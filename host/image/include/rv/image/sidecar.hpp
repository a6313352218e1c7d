#pragma once
// JSON files that travel with images and bundles (bundle.json, capture.json, reports):
// written atomically, read with errors that say where the text is wrong.
#include <cstddef>
#include <filesystem>
#include <string_view>

#include <nlohmann/json.hpp>

#include "rv/core/json_reader.hpp"

namespace rv::image {

// Writes `value` pretty-printed (two-space indent) with a trailing newline, atomically.
// rv::Error naming `path` when the file cannot be written or `value` holds invalid UTF-8.
void write_json_sidecar(const std::filesystem::path& path, const nlohmann::json& value);

// Reads and parses a whole JSON file through the core's strict reader (JsonReader::parse_file):
// rv::Error naming the file, and for malformed JSON the 1-based line and column of the
// offending character: "bundle.json:12:5: ...".
nlohmann::json read_json_file(const std::filesystem::path& path);

// The 1-based line and column of byte `offset` (0-based) in `text` (rv/core/json_reader.hpp).
using rv::text_position;
using rv::TextPosition;

}  // namespace rv::image

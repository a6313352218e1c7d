#pragma once
// The SHA-256 and size of a file already on disk, streamed: used by recovery and by
// check_capture to compare what is there with what the database recorded, and by
// `rview ingest` to verify a session's downloads.
#include <filesystem>
#include <optional>

#include "rv/firmware/capture_record.hpp"

namespace rv::firmware {

// nullopt when the file cannot be opened or read.
std::optional<StoredFile> hash_file(const std::filesystem::path& path);

}  // namespace rv::firmware

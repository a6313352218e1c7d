#pragma once
// The raw frames of a series folder, listed one way for every command that reads a series
// (issue 23: `calib ptc`, `calib sphere` and `calib orient` each listed and sorted their own):
// the folder's `raw/` subfolder when it has one (the virtual rig's layout), else the folder
// itself; regular files only, without hidden files and the capture manifest
// (`manifest.json`); in natural order, so that "sphere-10" comes after "sphere-9".
#include <filesystem>
#include <string_view>
#include <vector>

namespace rv::raw {

// DIR/raw when it is a directory, else DIR.
std::filesystem::path raw_series_folder(const std::filesystem::path& dir);

// The frames of raw_series_folder(dir); empty when there are none. rv::Error naming the
// folder when it cannot be listed.
std::vector<std::filesystem::path> list_raw_series(const std::filesystem::path& dir);

// "a9" < "a10": runs of digits compare as numbers (leading zeros ignored), the rest byte-wise.
bool natural_less(std::string_view a, std::string_view b) noexcept;

}  // namespace rv::raw

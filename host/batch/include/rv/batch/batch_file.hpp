#pragma once
// The batch file of `rview batch` (issue 11; key-by-key reference in
// docs/formats/batch-file.md): one base scene file and a list of axes, each naming a dotted
// key of the scene and the values it takes. The batch is the Cartesian product of the axes,
// so that a perception study (coatings × ranges × bundles) is written once and rendered as a
// numbered image set with a manifest.
//
// The file is read strictly: an unknown key, a duplicate or overlapping axis key, a key
// whose parent table the base scene lacks, or a batch past kMaxBatchItems is an rv::Error
// naming the batch file, the line and the key. Values keep their TOML type (an integer
// stays an integer, an array of strings stays one) because the scene reader is strict about
// types; they are checked only for what no scene can hold (NaN, infinity, dates).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "rv/core/error.hpp"

namespace rv::batch {

// At most this many items (the product of the axis sizes). Ids are then always four digits
// ("0001" … "9999"), which keeps folder names sorting in item order in every file browser,
// and a study of that size is already days of rendering: a larger product is a typo.
inline constexpr std::size_t kMaxBatchItems = 9999;

struct BatchAxis {
  std::string key{};                    // dotted key path as written: "vehicle.camouflage.coatings"
  std::vector<std::string> key_path{};  // its parts: {"vehicle", "camouflage", "coatings"}
  std::string label{};                  // manifest column name (default: the key)
  toml::array values{};                 // the values, TOML types kept, at least one
  std::vector<std::string> names{};     // one per value, or empty when not given
  ErrorContext where{};                 // the batch file's line of `key`, for later messages
};

struct BatchFile {
  std::filesystem::path file{};        // the batch file, as given to read_batch_file
  std::filesystem::path scene_file{};  // the base scene: relative `scene` joined to file's folder
  std::string name{};                  // `name`, default the batch file's stem
  std::vector<BatchAxis> axes{};       // at least one, in file order (the first varies slowest)
  toml::table base_scene{};            // the base scene as parsed (not validated as a scene)

  // The product of the axis sizes (≤ kMaxBatchItems for a BatchFile that read_batch_file made).
  std::size_t item_count() const noexcept;
};

// Reads and checks a batch file and parses its base scene. Throws rv::Error for any problem.
BatchFile read_batch_file(const std::filesystem::path& path);

// Splits a dotted key path ("vehicle.coatings.hull", or with quoted parts:
// 'vehicle.coatings."side-skirt"') into its parts; throws rv::Error with `where` (its field
// and got filled in) for an empty or malformed path.
std::vector<std::string> split_key_path(const std::string& key, ErrorContext where);

}  // namespace rv::batch

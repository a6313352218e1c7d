#pragma once
// The manifest of a rendered batch, for the perception laboratory: manifest.json (schema
// "rv.batch-manifest/1": the batch, its axes and every item with its settings, status,
// output files and numbers) and manifest.csv (one row per item, loadable by pandas, R or
// Excel). Every item has a row, failed and not-yet-rendered ones included, so nothing is
// dropped silently. Formats: docs/formats/batch-file.md.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/batch/batch_file.hpp"
#include "rv/batch/expand.hpp"

namespace rv::batch {

inline constexpr const char* kManifestSchema = "rv.batch-manifest/1";

enum class ItemStatus {
  pending,  // not rendered (yet): a manifest written while the batch runs, or after a stop
  ok,
  failed,
};

// "pending", "ok", "failed".
const char* to_string(ItemStatus status) noexcept;

struct ItemResult {
  ItemStatus status = ItemStatus::pending;
  std::string message{};  // why it failed (required for failed)
  std::map<std::string, std::string>
      outputs{};  // role ("composite_png") → path relative to out_dir
  // Numbers the render reports: an object whose leaves are finite numbers or booleans,
  // nested in objects or arrays ({"range_m": 500, "contrast": {"R": 0.12}}).
  nlohmann::json numbers = nlohmann::json::object();
};

// Throws rv::Error (field: the item id and the offending part) if the result could not be
// written faithfully: a failed status without a message; a role that is not [A-Za-z0-9_]+;
// an output path that is empty, absolute or climbs out of out_dir with ".."; numbers that
// are not an object, or hold a NaN, an infinity, a string or a null. Call it as each item
// finishes, so that a bad result becomes that item's failure instead of a lost manifest.
void check_item_result(const ItemResult& result, const std::string& item_id);

// The two files' contents. `results` holds one result per item, in item order. Both throw
// rv::Error for a count mismatch, items not numbered 1 … N, or a result check_item_result
// rejects.
nlohmann::json manifest_json(const BatchFile& batch, const std::vector<BatchItem>& items,
                             const std::vector<ItemResult>& results);
std::string manifest_csv(const BatchFile& batch, const std::vector<BatchItem>& items,
                         const std::vector<ItemResult>& results);

// Writes out_dir/manifest.json and out_dir/manifest.csv, each atomically (a reader never
// sees half a manifest; an earlier manifest stays whole if this throws). Creates out_dir
// if needed. Safe to call again after every item.
void write_manifest(const std::filesystem::path& out_dir, const BatchFile& batch,
                    const std::vector<BatchItem>& items, const std::vector<ItemResult>& results);

}  // namespace rv::batch

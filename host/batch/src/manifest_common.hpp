#pragma once
// Private to rv_batch: what manifest.json and manifest.csv share.
#include <string>
#include <utility>
#include <vector>

#include "rv/batch/manifest.hpp"

namespace rv::batch::detail {

// Throws rv::Error unless there is one result per item, items are numbered 1 … N in order
// and every result passes check_item_result.
void check_manifest_inputs(const BatchFile& batch, const std::vector<BatchItem>& items,
                           const std::vector<ItemResult>& results);

// The leaves of a numbers object with dotted names: {"contrast": {"R": 0.1}, "p": [1, 2]}
// gives ("contrast.R", 0.1), ("p.0", 1), ("p.1", 2), objects in key order.
std::vector<std::pair<std::string, nlohmann::json>> flatten_numbers(const nlohmann::json& numbers);

}  // namespace rv::batch::detail

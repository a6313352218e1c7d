#pragma once
// The items of a batch: the Cartesian product of its axes, first axis slowest (like nested
// loops written in file order), numbered 1 … N with four-digit ids "0001" … Each item carries
// what it sets on every axis and the base scene with those values put in.
#include <cstddef>
#include <string>
#include <vector>

#include <toml++/toml.h>
#include <nlohmann/json.hpp>

#include "rv/batch/batch_file.hpp"

namespace rv::batch {

// What one item sets on one axis.
struct AxisSetting {
  std::string key{};       // the axis key ("composite.range_m")
  std::string label{};     // the axis label, the manifest column
  nlohmann::json value{};  // the value as JSON (integers stay integers, arrays arrays)
  std::string name{};      // the value's name from `names`, else its display text (value_text)
  bool named = false;      // whether `name` came from the batch file's `names`
};

struct BatchItem {
  std::size_t index = 0;  // 1 … N
  std::string id{};       // index as four digits: "0001"
  std::string folder{};   // id, then "_NAME" for each axis that has names: "0003_1km_desert"
  std::vector<AxisSetting> settings{};  // one per axis, in axis order
  toml::table scene{};                  // the base scene with every setting applied
};

// All items of the batch, in order. Throws rv::Error if the batch has no axis, an empty
// axis, more than kMaxBatchItems items, or a key whose parent table the base scene lacks
// (all of which read_batch_file already rules out; a hand-made BatchFile is checked too).
std::vector<BatchItem> expand(const BatchFile& batch);

// A value as the manifest's CSV shows it: a string without quotes, anything else as
// compact JSON (250, 0.5, true, ["camo_green","camo_brown"]).
std::string value_text(const nlohmann::json& value);

}  // namespace rv::batch

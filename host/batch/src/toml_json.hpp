#pragma once
// Private to rv_batch: TOML values as JSON, for the manifest and for comparing values.
#include <string>

#include <toml++/toml.h>
#include <nlohmann/json.hpp>

#include "rv/core/error.hpp"

namespace rv::batch::detail {

// Integers become JSON integers, floats JSON numbers, arrays arrays, tables objects. A NaN
// or infinite float, a date or a time (which no scene key takes, and which JSON cannot hold
// as such) is an rv::Error naming `file`, the value's line and column, and `field`.
nlohmann::json toml_to_json(const toml::node& node, const std::string& file,
                            const std::string& field);

// The location of a node for messages.
ErrorContext node_context(const toml::node& node, const std::string& file, std::string field);

}  // namespace rv::batch::detail

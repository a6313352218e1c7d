#include "rv/firmware/sensors/parse_counters.hpp"

#include <numeric>

namespace rv::firmware::sensors {

const char* to_string(RejectReason reason) noexcept {
  switch (reason) {
    case RejectReason::bad_framing:
      return "bad framing";
    case RejectReason::missing_checksum:
      return "missing checksum";
    case RejectReason::bad_checksum:
      return "bad checksum";
    case RejectReason::too_long:
      return "too long";
    case RejectReason::truncated:
      return "truncated";
    case RejectReason::bad_field:
      return "bad field";
    case RejectReason::malformed_json:
      return "malformed JSON";
  }
  return "unknown reason";
}

std::string describe(const Rejection& rejection) {
  std::string text = to_string(rejection.reason);
  if (rejection.field > 0) {
    text += " (field " + std::to_string(rejection.field) + ")";
  }
  if (!rejection.detail.empty()) {
    text += ": " + rejection.detail;
  }
  return text;
}

std::uint64_t ParseCounters::rejected_total() const noexcept {
  return std::accumulate(rejected.begin(), rejected.end(), std::uint64_t{0});
}

void ParseCounters::count_ignored(std::string_view type) {
  ++ignored;
  const auto found = ignored_by_type.find(std::string(type));
  if (found != ignored_by_type.end()) {
    ++found->second;
  } else if (ignored_by_type.size() < max_ignored_types) {
    ignored_by_type.emplace(std::string(type), 1);
  } else {
    ++ignored_by_type["(other)"];
  }
}

}  // namespace rv::firmware::sensors

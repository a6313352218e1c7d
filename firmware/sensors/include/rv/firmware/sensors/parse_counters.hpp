#pragma once
// Why a sensor line was rejected, and the counters each parser keeps for rigctl. A parser
// never throws on bad input: every line is either decoded, ignored (well formed but of a type
// the rig does not use) or rejected with one of these reasons.
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace rv::firmware::sensors {

enum class RejectReason : std::uint8_t {
  bad_framing,       // no '$'/'!' start, no address, non-printable bytes, bad WXT prefix
  missing_checksum,  // NMEA line without '*hh' (a truncated line, or a talker sending none)
  bad_checksum,      // '*hh' (NMEA) or 3-character CRC (WXT) does not match the data
  too_long,          // longer than the parser's hard limit
  truncated,         // fewer fields than the sentence type has, or a cut-off last field
  bad_field,         // a field that does not parse (number, hemisphere, unit, status...)
  malformed_json,    // gpsd: not a JSON object, or a class member of the wrong type
};
inline constexpr std::size_t reject_reason_count = 7;
const char* to_string(RejectReason reason) noexcept;

// One rejection: the reason, the 1-based field it concerns (0 when none) and a short detail
// ("expected *7D, got *7C"), for the log line rigd writes.
struct Rejection {
  RejectReason reason = RejectReason::bad_framing;
  int field = 0;
  std::string detail{};
};
// "bad checksum: expected *7D, got *7C", "bad field (field 6): ..."
std::string describe(const Rejection& rejection);

// What a decoder made of one framed line: a rejection, or success with the number of values
// it found marked invalid or empty (a WXT '#', an NMEA 'V' status, an empty XDR value).
struct DecodeResult {
  std::optional<Rejection> rejection{};
  std::uint32_t invalid_values = 0;

  static DecodeResult reject(RejectReason reason, int field, std::string detail) {
    return DecodeResult{
        .rejection = Rejection{.reason = reason, .field = field, .detail = std::move(detail)},
        .invalid_values = 0};
  }
};

// What happened to one line, for the transport's log.
enum class LineOutcome : std::uint8_t { decoded, ignored, blank, rejected };

struct ParseCounters {
  std::uint64_t lines = 0;           // every line offered, including blank ones
  std::uint64_t blank_lines = 0;     // empty or white space only: skipped, not rejected
  std::uint64_t decoded = 0;         // decoded into a record (or a decoder's state)
  std::uint64_t ignored = 0;         // well formed, type not used by the rig
  std::uint64_t invalid_values = 0;  // values marked invalid or empty inside decoded lines
  std::array<std::uint64_t, reject_reason_count> rejected{};
  // Ignored lines per type ("HDG", "PGRME", "VERSION"), at most max_ignored_types entries;
  // further types count under "(other)".
  std::map<std::string, std::uint64_t> ignored_by_type{};
  static constexpr std::size_t max_ignored_types = 64;

  std::uint64_t rejected_total() const noexcept;
  std::uint64_t rejected_for(RejectReason reason) const noexcept {
    return rejected[static_cast<std::size_t>(reason)];
  }
  void count_reject(RejectReason reason) noexcept { ++rejected[static_cast<std::size_t>(reason)]; }
  void count_ignored(std::string_view type);
};

}  // namespace rv::firmware::sensors

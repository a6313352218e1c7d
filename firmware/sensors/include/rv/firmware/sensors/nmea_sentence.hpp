#pragma once
// NMEA 0183 framing: "$TTSSS,f1,f2,...*hh" (or '!' for encapsulated sentences). The checksum
// is the XOR of every byte between '$' and '*' as two hex digits (NMEA 0183 v4.11, 5.3).
// NMEA makes it mandatory for every sentence, so a line without one is rejected unless the
// rig file says the talker sends none. NMEA limits a sentence to 82 characters; many receivers
// send longer ones (high-precision GGA, GSA with 4.11 system ids), so the limit here is a
// hard 1024 bytes, only to bound memory.
#include <cstddef>
#include <optional>
#include <string_view>
#include <variant>
#include <vector>

#include "rv/firmware/sensors/parse_counters.hpp"

namespace rv::firmware::sensors {

struct NmeaFramingOptions {
  bool require_checksum = true;
  std::size_t max_line_bytes = 1024;
};

// A framed sentence. The views point into the line given to parse_nmea_sentence and live as
// long as it does.
struct NmeaSentence {
  std::string_view talker{};  // "GP", "GN", "WI"...; empty for a proprietary sentence
  std::string_view type{};    // "GGA"; for a proprietary sentence the whole address ("PGRME")
  bool proprietary = false;
  bool had_checksum = false;
  std::vector<std::string_view> fields{};  // the data fields after the address

  std::size_t field_count() const noexcept { return fields.size(); }
  // NMEA numbers the data fields from 1; a field past the end reads as empty.
  std::string_view field(std::size_t number) const noexcept {
    return number >= 1 && number <= fields.size() ? fields[number - 1] : std::string_view{};
  }
};

using NmeaFramingResult = std::variant<NmeaSentence, Rejection>;

// Frames one line (without its CR LF; trailing CR/LF and white space are tolerated).
NmeaFramingResult parse_nmea_sentence(std::string_view line,
                                      const NmeaFramingOptions& options = {});

// XOR of the bytes (the NMEA checksum of the text between '$' and '*').
unsigned nmea_checksum(std::string_view text) noexcept;

}  // namespace rv::firmware::sensors

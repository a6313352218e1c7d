#pragma once
// Vaisala WXT5x0 ASCII protocol (WXT520 User's Guide M210906EN, ch. 7 "Getting the data
// messages"; WXT530 series M211840EN): data messages "aR0,..." (composite) and "aR1".."aR5"
// (wind, PTU, precipitation, aux, supervisor), each a list of "Xx=<value><unit>" fields in a
// user-selected subset, so partial messages are normal. A lower-case 'r' ("0r1,...") means
// the station appends a 3-character CRC-16 (CRC-16/ARC polynomial 0xA001, initial 0, encoded
// as 0x40 | (crc >> 12), 0x40 | ((crc >> 6) & 0x3F), 0x40 | (crc & 0x3F)) which is verified.
// A '#' in place of the unit (or the value) marks an invalid value: it is recorded as absent
// and counted. Other responses ("0TX,..." text, "0XU,..." settings) are ignored.
//
// Parameters used: Dn Dm Dx (deg, relative to the station's north mark), Sn Sm Sx (M m/s,
// K km/h, S mph, N knots), Ta (C/F), Ua (P %RH), Pa (H hPa, P Pa, B bar, M mmHg, I inHg),
// Rc (M mm, I in), Rd (s), Ri (M mm/h, I in/h), Th (C/F), Vs (V), Sr (V * gain, used as
// W/m^2 only when solar_radiation_scale_w_m2 is set). Others (Tp, Hc, Hd, Hi, Rp, Hp, Vh,
// Vr, Id, Tr, Ra, Sl) are counted as unused.
#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>

#include <string>
#include "rv/firmware/sensors/parse_counters.hpp"
#include "rv/firmware/sensors/sensor_records.hpp"

namespace rv::firmware::sensors {

struct WxtParserOptions {
  std::size_t max_line_bytes = 512;
  std::optional<char> address{};  // accept only this device address ('0' by default on a WXT)
  bool require_crc = false;       // reject 'R' messages: the rig asked for 'r' (with CRC)
  // The Sr value times this is the global horizontal irradiance in W/m^2 (set the WXT's
  // aIB,G gain so that Sr reads W/m^2 and this to 1).
  std::optional<double> solar_radiation_scale_w_m2{};
};

struct WxtDecoded {
  DecodeResult decode{};
  bool ignored = false;  // a valid line that is not a data message
  int message = -1;      // 0..5 for aR0..aR5
  std::optional<MetSample> sample{};
  std::uint32_t unused_parameters = 0;
};

// Decodes one line (without CR LF).
WxtDecoded decode_wxt_line(std::string_view line, std::int64_t monotonic_ns,
                           const WxtParserOptions& options = {});

// The CRC of the WXT protocol over `text`, and its 3-character encoding.
std::uint16_t wxt_crc16(std::string_view text) noexcept;
std::string wxt_crc_characters(std::uint16_t crc);

class WxtParser {
 public:
  explicit WxtParser(std::function<void(const MetSample&)> on_met, WxtParserOptions options = {})
      : on_met_(std::move(on_met)), options_(options) {}

  LineOutcome feed_line(std::string_view line, std::int64_t monotonic_ns);

  const ParseCounters& counters() const noexcept { return counters_; }
  std::uint64_t unused_parameters() const noexcept { return unused_parameters_; }
  const std::optional<Rejection>& last_rejection() const noexcept { return last_rejection_; }

 private:
  std::function<void(const MetSample&)> on_met_;
  WxtParserOptions options_;
  ParseCounters counters_{};
  std::uint64_t unused_parameters_ = 0;
  std::optional<Rejection> last_rejection_{};
};

}  // namespace rv::firmware::sensors

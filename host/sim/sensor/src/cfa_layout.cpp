#include "rv/sim/cfa_layout.hpp"

#include "rv/core/error.hpp"

namespace rv::sim {

std::string to_string(CfaLayout layout) {
  std::string name(raw::cfa_pattern_name(layout));
  for (char& c : name)
    c = static_cast<char>(c - 'A' + 'a');  // "rggb", as the truth records
  return name;
}

CfaLayout parse_cfa_layout(std::string_view text, std::string_view field) {
  try {
    return raw::parse_cfa_pattern(text);  // accepts either case
  } catch (const Error& error) {
    throw Error({.field = std::string(field),
                 .expected = "one of RGGB, BGGR, GRBG, GBRG",
                 .got = "'" + std::string(text) + "'"},
                "unknown CFA layout");
  }
}

std::string channel_name(int channel) {
  switch (channel) {
    case kChannelRed:
      return "r";
    case kChannelGreen:
      return "g";
    case kChannelBlue:
      return "b";
    default:
      break;
  }
  throw Error({.field = "channel", .expected = "0, 1 or 2", .got = std::to_string(channel)},
              "no such colour channel");
}

}  // namespace rv::sim

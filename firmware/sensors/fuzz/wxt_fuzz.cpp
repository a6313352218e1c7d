// libFuzzer target: arbitrary bytes as a Vaisala WXT ASCII stream (line splitter, then the WXT
// parser with and without CRC required and with a pyranometer scale).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rv/firmware/sensors/wxt_parser.hpp"
#include "rv/firmware/transport/line_splitter.hpp"

using namespace rv::firmware::sensors;
using rv::firmware::transport::LineSplitter;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  WxtParser plain([](const MetSample&) {});
  WxtParser strict([](const MetSample&) {}, WxtParserOptions{.max_line_bytes = 512,
                                                             .address = '0',
                                                             .require_crc = true,
                                                             .solar_radiation_scale_w_m2 = 1.0});
  LineSplitter splitter(512);
  std::int64_t monotonic_ns = 0;
  splitter.feed(bytes, [&](std::string_view line) {
    monotonic_ns += 1'000'000'000;
    plain.feed_line(line, monotonic_ns);
    strict.feed_line(line, monotonic_ns);
  });
  for (const WxtParser* parser : {&plain, &strict}) {
    const ParseCounters& c = parser->counters();
    if (c.lines != c.blank_lines + c.decoded + c.ignored + c.rejected_total())
      std::abort();
  }
  return 0;
}

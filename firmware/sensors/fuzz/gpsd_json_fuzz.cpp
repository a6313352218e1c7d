// libFuzzer target: arbitrary bytes as a gpsd JSON stream (one object per line).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rv/firmware/sensors/gpsd_json.hpp"
#include "rv/firmware/transport/line_splitter.hpp"

using namespace rv::firmware::sensors;
using rv::firmware::transport::LineSplitter;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  GpsdJsonParser parser(
      GpsdJsonSinks{.on_fix = [](const GnssFix&) {}, .on_pps = [](const PpsSample&) {}});
  LineSplitter splitter(16384);
  std::int64_t monotonic_ns = 0;
  splitter.feed(bytes, [&](std::string_view line) {
    monotonic_ns += 1'000'000'000;
    parser.feed_line(line, monotonic_ns);
  });
  parser.feed_line(splitter.pending(), monotonic_ns + 1);
  const ParseCounters& c = parser.counters();
  if (c.lines != c.blank_lines + c.decoded + c.ignored + c.rejected_total())
    std::abort();
  return 0;
}

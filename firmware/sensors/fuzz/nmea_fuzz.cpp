// libFuzzer target: arbitrary bytes through the line splitter into the NMEA reader (framing,
// GNSS epoch accumulator, weather decoders), plus each line framed directly. Checks that
// nothing crashes and that every line is accounted for in the counters.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rv/firmware/sensors/nmea_reader.hpp"
#include "rv/firmware/transport/line_splitter.hpp"

using namespace rv::firmware::sensors;
using rv::firmware::transport::LineSplitter;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  std::uint64_t fixes = 0;
  NmeaReader reader(NmeaReaderSinks{.on_fix = [&](const GnssFix&) { ++fixes; },
                                    .on_met = [](const MetSample&) {}});
  LineSplitter splitter(1024);
  std::int64_t monotonic_ns = 0;
  splitter.feed(bytes, [&](std::string_view line) {
    monotonic_ns += 100'000'000;
    reader.feed_line(line, monotonic_ns);
  });
  reader.feed_line(splitter.pending(), monotonic_ns + 1);
  reader.flush();
  const ParseCounters& c = reader.counters();
  if (c.lines != c.blank_lines + c.decoded + c.ignored + c.rejected_total())
    std::abort();
  if (fixes != reader.gnss().fixes_emitted())
    std::abort();
  return 0;
}

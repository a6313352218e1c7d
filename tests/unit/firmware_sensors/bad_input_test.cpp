// Bad streams: garbage bytes, wrong checksums, truncated lines, 10 kB lines and the noise a
// wrong baud rate produces. The parsers must count every line, keep running, and still decode
// the good lines around the bad ones.
#include <doctest/doctest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "rv/firmware/sensors/gpsd_json.hpp"
#include "rv/firmware/sensors/nmea_reader.hpp"
#include "rv/firmware/sensors/wxt_parser.hpp"
#include "rv/firmware/transport/line_splitter.hpp"
#include "sensor_test_support.hpp"

using namespace rv::firmware::sensors;
using rv::firmware::transport::LineSplitter;

namespace {

// Deterministic bytes (64-bit LCG, Knuth MMIX constants).
std::string pseudo_random_bytes(std::size_t count, std::uint64_t seed) {
  std::string bytes(count, '\0');
  for (char& byte : bytes) {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    byte = static_cast<char>(seed >> 56U);
  }
  return bytes;
}

// What a UART set to twice the sender's baud rate makes of a byte stream, roughly: every
// byte becomes two bytes, each holding half of the original bits stretched over the frame.
std::string as_if_wrong_baud(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    unsigned low = 0;
    unsigned high = 0;
    for (unsigned bit = 0; bit < 4; ++bit) {
      const unsigned value_low = (byte >> bit) & 1U;
      const unsigned value_high = (byte >> (bit + 4U)) & 1U;
      low |= (value_low * 3U) << (2U * bit);
      high |= (value_high * 3U) << (2U * bit);
    }
    out.push_back(static_cast<char>(low));
    out.push_back(static_cast<char>(high));
  }
  return out;
}

struct Nmea {
  std::vector<GnssFix> fixes;
  NmeaReader reader{
      NmeaReaderSinks{.on_fix = [this](const GnssFix& f) { fixes.push_back(f); }, .on_met = {}}};
  LineSplitter splitter{1024};
  std::int64_t t = 0;
  void stream(std::string_view bytes) {
    splitter.feed(bytes, [&](std::string_view line) { reader.feed_line(line, t += 100'000'000); });
  }
  void check_balance() const {
    const ParseCounters& c = reader.counters();
    CHECK(c.lines == c.blank_lines + c.decoded + c.ignored + c.rejected_total());
  }
};

const char* const good_epoch =
    "$GPGGA,030719.000,3747.0873,S,17518.8938,E,1,08,1.1,59.9,M,23.7,M,,0000*7D\r\n"
    "$GPGSA,A,3,17,28,06,01,30,20,26,13,,,,,1.8,1.1,1.5*33\r\n"
    "$GPRMC,030719.000,A,3747.0873,S,17518.8938,E,0.69,181.39,311214,,,A*7D\r\n";

}  // namespace

TEST_CASE("garbage bytes: counted, no fix, good lines after still decode") {
  Nmea n;
  n.stream(pseudo_random_bytes(200'000, 1));
  n.stream("\n");
  CHECK(n.fixes.empty());
  CHECK(n.reader.counters().decoded == 0);
  CHECK(n.reader.counters().rejected_total() > 0);
  n.check_balance();
  n.stream(good_epoch);
  n.reader.flush();
  CHECK(n.fixes.size() == 1);
  CHECK(n.reader.counters().decoded == 3);
}

TEST_CASE("wrong checksums are rejected one by one") {
  RV_REQUIRE_GNSS_LOG(log, "bu353s4.log");
  // Change one data digit in every 9th sentence, keeping its old checksum.
  std::string corrupted;
  int sentence = 0;
  int changed = 0;
  rv::firmware::sensors::test::replay(*log, [&](std::string_view line, std::int64_t) {
    std::string copy(line);
    if (++sentence % 9 == 0) {
      const std::size_t digit = copy.find_first_of("123456789", 7);
      copy[digit] = copy[digit] == '9' ? '8' : static_cast<char>(copy[digit] + 1);
      ++changed;
    }
    corrupted += copy + "\r\n";
  });
  Nmea n;
  n.stream(corrupted);
  n.reader.flush();
  CHECK(changed == 10);
  CHECK(n.reader.counters().rejected_for(RejectReason::bad_checksum) == 10);
  CHECK(n.reader.counters().rejected_total() == 10);
  CHECK(n.reader.counters().decoded == 80);
  CHECK(n.fixes.size() >= 24);  // an epoch loses at most one of its sentences
  n.check_balance();
}

TEST_CASE("truncated lines are rejected, the line after them decodes") {
  const std::string gga =
      "$GPGGA,030719.000,3747.0873,S,17518.8938,E,1,08,1.1,59.9,M,23.7,M,,0000*7D";
  Nmea n;
  for (std::size_t cut = 1; cut < gga.size(); ++cut) {
    n.stream(gga.substr(0, cut) + "\r\n");
  }
  CHECK(n.reader.counters().rejected_for(RejectReason::missing_checksum) == gga.size() - 3);
  CHECK(n.reader.counters().rejected_for(RejectReason::truncated) == 2);  // "...*", "...*7"
  CHECK(n.reader.counters().decoded == 0);
  // A sentence cut off and run into the next one (a dropped LF): the checksum catches it.
  n.stream(gga.substr(0, 30) + good_epoch);
  n.reader.flush();
  CHECK(n.reader.counters().rejected_for(RejectReason::bad_checksum) == 1);
  CHECK(n.reader.counters().decoded == 2);
  n.check_balance();
}

TEST_CASE("a 10 kB line is rejected as too long without holding 10 kB") {
  // Through the transport's splitter (the one rigd uses) the line is dropped and counted
  // there, holding at most its limit; the reader, handed such a line directly, rejects it
  // as too long. Either way the epoch after it decodes.
  Nmea n;
  const std::string long_line = "$GPGGA," + std::string(10'240, '1') + "*00";
  n.stream(long_line + "\r\n");
  CHECK(n.splitter.overlong_lines() == 1);
  CHECK(n.splitter.pending_bytes() == 0);
  CHECK(n.reader.feed_line(long_line, n.t += 100'000'000) == LineOutcome::rejected);
  CHECK(n.reader.counters().rejected_for(RejectReason::too_long) == 1);
  n.stream(good_epoch);
  n.reader.flush();
  CHECK(n.fixes.size() == 1);
  WxtParser wxt([](const MetSample&) {});
  CHECK(wxt.feed_line("0R0," + std::string(10'240, 'x'), 0) == LineOutcome::rejected);
  CHECK(wxt.counters().rejected_for(RejectReason::too_long) == 1);
  GpsdJsonParser gpsd(GpsdJsonSinks{});
  CHECK(gpsd.feed_line("{\"class\":\"TPV\",\"x\":\"" + std::string(20'000, 'x') + "\"}", 0) ==
        LineOutcome::rejected);
  CHECK(gpsd.counters().rejected_for(RejectReason::too_long) == 1);
}

TEST_CASE("wrong baud rate: the noise of a real log decodes to nothing and is counted") {
  RV_REQUIRE_GNSS_LOG(log, "bu353s4.log");
  const std::string noise = as_if_wrong_baud(*log);
  Nmea n;
  n.stream(noise);
  n.reader.flush();
  CHECK(n.fixes.empty());
  CHECK(n.reader.counters().decoded == 0);
  n.check_balance();
  // Back at the right baud rate, the same reader decodes again.
  n.stream(std::string("\n") + good_epoch);
  n.reader.flush();
  CHECK(n.fixes.size() == 1);

  WxtParser wxt([](const MetSample&) {});
  LineSplitter wxt_lines(512);
  wxt_lines.feed(as_if_wrong_baud("0R0,Dx=005D,Sx=2.8M,Ta=23.0C,Ua=30.0P,Pa=1028.2H\r\n"),
                 [&](std::string_view line) { wxt.feed_line(line, 0); });
  wxt_lines.feed(pseudo_random_bytes(50'000, 7),
                 [&](std::string_view line) { wxt.feed_line(line, 0); });
  CHECK(wxt.counters().decoded == 0);

  GpsdJsonParser gpsd(GpsdJsonSinks{});
  LineSplitter gpsd_lines(16384);
  gpsd_lines.feed(pseudo_random_bytes(50'000, 9),
                  [&](std::string_view line) { gpsd.feed_line(line, 0); });
  CHECK(gpsd.counters().decoded == 0);
  const ParseCounters& c = gpsd.counters();
  CHECK(c.lines == c.blank_lines + c.decoded + c.ignored + c.rejected_total());
}

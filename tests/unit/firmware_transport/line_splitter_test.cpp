// The transport's line splitter, table-driven: line endings, chunking, overlong lines,
// garbage bytes, a broken stream.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "rv/firmware/transport/line_splitter.hpp"

using rv::firmware::transport::LineSplitter;

namespace {

std::vector<std::string> split(std::string_view bytes, std::size_t max_line_bytes,
                               std::size_t chunk_bytes, LineSplitter* out = nullptr) {
  LineSplitter local(max_line_bytes);
  LineSplitter& splitter = out ? *out : local;
  std::vector<std::string> lines;
  while (!bytes.empty()) {
    const std::string_view piece = bytes.substr(0, chunk_bytes);
    splitter.feed(piece, [&](std::string_view line) { lines.emplace_back(line); });
    bytes.remove_prefix(piece.size());
  }
  return lines;
}

}  // namespace

TEST_CASE("line endings LF, CRLF and bare CR all end a line, in any chunking") {
  struct Case {
    const char* name;
    std::string bytes;
    std::vector<std::string> lines;
  };
  const std::vector<Case> cases = {
      {"LF", "$GPGGA,1\n$GPRMC,2\n", {"$GPGGA,1", "$GPRMC,2"}},
      {"CRLF", "$GPGGA,1\r\n$GPRMC,2\r\n", {"$GPGGA,1", "$GPRMC,2"}},
      {"bare CR (some WXT settings)", "0R1,Dn=1\r0R2,Ta=2\r", {"0R1,Dn=1", "0R2,Ta=2"}},
      {"blank lines skipped", "\r\n\r\na\n\n\nb\r\n", {"a", "b"}},
      {"unfinished last line held back", "a\nb", {"a"}},
      {"NUL and 8-bit bytes passed through",
       std::string("x\0\xff\x80y\n", 6),
       {std::string("x\0\xff\x80y", 5)}},
  };
  for (const Case& c : cases) {
    for (const std::size_t chunk : {std::size_t{1}, std::size_t{3}, std::size_t{1000}}) {
      CAPTURE(c.name);
      CAPTURE(chunk);
      CHECK(split(c.bytes, 100, chunk) == c.lines);
    }
  }
}

TEST_CASE("an overlong line is discarded up to its end and counted, the next line survives") {
  const std::string big(10'000, 'A');
  for (const std::size_t chunk : {std::size_t{7}, std::size_t{512}, std::size_t{20'000}}) {
    CAPTURE(chunk);
    LineSplitter splitter(4096);
    const auto lines = split("first\r\n" + big + "\r\nnext\r\n", 4096, chunk, &splitter);
    CHECK(lines == std::vector<std::string>{"first", "next"});
    CHECK(splitter.overlong_lines() == 1);
    CHECK(splitter.pending_bytes() == 0);
  }
}

TEST_CASE("a line of exactly the limit is kept, one byte more is discarded") {
  LineSplitter splitter(8);
  const auto lines = split("12345678\n123456789\nok\n", 8, 2, &splitter);
  CHECK(lines == std::vector<std::string>{"12345678", "ok"});
  CHECK(splitter.overlong_lines() == 1);
}

TEST_CASE("noise without any line ending never grows the buffer past the limit") {
  LineSplitter splitter(64);
  std::string noise(100'000, '\x55');
  std::size_t delivered = 0;
  splitter.feed(noise, [&](std::string_view) { ++delivered; });
  CHECK(delivered == 0);
  CHECK(splitter.pending_bytes() <= 64);
  CHECK(splitter.overlong_lines() == 1);  // one endless line, counted once
  splitter.feed("\n$GPZDA,1\n", [&](std::string_view line) {
    CHECK(line == "$GPZDA,1");
    ++delivered;
  });
  CHECK(delivered == 1);
}

TEST_CASE("drop_partial forgets an unfinished line after the stream broke") {
  LineSplitter splitter(100);
  std::vector<std::string> lines;
  const auto sink = [&](std::string_view line) { lines.emplace_back(line); };
  splitter.feed("$GPGGA,half", sink);
  CHECK(splitter.pending() == "$GPGGA,half");  // what a reader flushes at end of stream
  CHECK(splitter.drop_partial());
  CHECK(splitter.pending().empty());
  CHECK_FALSE(splitter.drop_partial());
  splitter.feed("$GPRMC,whole\n", sink);
  CHECK(lines == std::vector<std::string>{"$GPRMC,whole"});
}

#pragma once
// Splits a byte stream (a serial port, a gpsd socket) into text lines with bounded memory:
// the project's one line splitter (issue 23), used by the transports, the parsers' fuzz
// targets and their tests alike.
// A line ends at LF or CR, so LF, CRLF and bare-CR endings all work; the empty "lines"
// between the CR and LF of a CRLF (and blank lines) are skipped. Bytes are passed through
// unchanged (NUL, 8-bit noise at a wrong baud rate): the parser above rejects them.
// A line longer than max_line_bytes is discarded up to its terminator and counted once, so
// a stream without any line ending never grows the buffer past max_line_bytes.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace rv::firmware::transport {

class LineSplitter {
 public:
  using LineSink = std::function<void(std::string_view line)>;

  explicit LineSplitter(std::size_t max_line_bytes = 4096);

  // Appends bytes; calls `sink` once per completed, non-empty line, in order. Returns the
  // number of lines delivered.
  std::size_t feed(std::string_view bytes, const LineSink& sink);
  // Forgets the unfinished line (the stream broke mid-line). True if there was one.
  bool drop_partial() noexcept;

  std::size_t max_line_bytes() const noexcept { return max_line_bytes_; }
  std::size_t pending_bytes() const noexcept { return buffer_.size(); }
  // The unfinished line so far (empty inside an overlong one), e.g. to flush at end of stream.
  std::string_view pending() const noexcept { return buffer_; }
  std::uint64_t overlong_lines() const noexcept { return overlong_lines_; }

 private:
  std::size_t max_line_bytes_;
  std::string buffer_;
  bool discarding_ = false;  // inside an overlong line: drop bytes until the next terminator
  std::uint64_t overlong_lines_ = 0;
};

}  // namespace rv::firmware::transport

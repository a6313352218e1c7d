// Fuzzes the transport's LineSplitter: arbitrary bytes in arbitrary chunking (the first byte
// picks the chunk size and the line limit). Checks that no delivered line is empty, longer
// than the limit or holds a CR/LF, and that the pending buffer never exceeds the limit.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rv/firmware/transport/line_splitter.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0)
    return 0;
  const std::size_t chunk_bytes = 1 + (data[0] & 0x1f);
  const std::size_t max_line_bytes = 1 + ((data[0] >> 5) * 40);
  rv::firmware::transport::LineSplitter splitter(max_line_bytes);
  std::string_view rest(reinterpret_cast<const char*>(data + 1), size - 1);
  const auto check = [&](std::string_view line) {
    if (line.empty() || line.size() > max_line_bytes ||
        line.find_first_of("\r\n") != std::string_view::npos)
      std::abort();
  };
  while (!rest.empty()) {
    const std::string_view piece = rest.substr(0, chunk_bytes);
    splitter.feed(piece, check);
    if (splitter.pending_bytes() > max_line_bytes)
      std::abort();
    rest.remove_prefix(piece.size());
  }
  return 0;
}

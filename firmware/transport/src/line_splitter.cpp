#include "rv/firmware/transport/line_splitter.hpp"

#include <algorithm>

namespace rv::firmware::transport {

LineSplitter::LineSplitter(std::size_t max_line_bytes)
    : max_line_bytes_(std::max<std::size_t>(max_line_bytes, 1)) {
  buffer_.reserve(max_line_bytes_);
}

std::size_t LineSplitter::feed(std::string_view bytes, const LineSink& sink) {
  std::size_t delivered = 0;
  while (!bytes.empty()) {
    const std::size_t end = bytes.find_first_of("\r\n");
    const std::string_view piece = bytes.substr(0, end);  // the whole rest if no terminator
    if (!discarding_) {
      if (buffer_.size() + piece.size() > max_line_bytes_) {
        buffer_.clear();
        discarding_ = true;
        ++overlong_lines_;
      } else {
        buffer_.append(piece);
      }
    }
    if (end == std::string_view::npos)
      break;  // the line goes on in the next chunk
    if (!discarding_ && !buffer_.empty()) {
      sink(buffer_);
      ++delivered;
    }
    buffer_.clear();
    discarding_ = false;
    bytes.remove_prefix(end + 1);
  }
  return delivered;
}

bool LineSplitter::drop_partial() noexcept {
  const bool had_partial = !buffer_.empty() || discarding_;
  buffer_.clear();
  discarding_ = false;
  return had_partial;
}

}  // namespace rv::firmware::transport

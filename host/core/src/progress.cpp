#include "rv/core/progress.hpp"

#include <unistd.h>

#include <algorithm>

namespace rv {

ProgressReporter::ProgressReporter(std::string label, std::size_t total, std::FILE* stream)
    : label_(std::move(label)),
      total_(total),
      stream_(stream),
      visible_(stream != nullptr && isatty(fileno(stream)) == 1),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressReporter::~ProgressReporter() {
  if (!finished_)
    finish();
}

void ProgressReporter::update(std::size_t done) {
  done_ = std::min(done, total_);
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ >= std::chrono::milliseconds(100)) {
    last_draw_ = now;
    draw();
  }
}

void ProgressReporter::finish() {
  finished_ = true;
  done_ = total_;
  draw();
  if (visible_)
    std::fputc('\n', stream_);
}

void ProgressReporter::draw() {
  if (!visible_)
    return;
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double fraction =
      total_ == 0 ? 1.0 : static_cast<double>(done_) / static_cast<double>(total_);
  std::fprintf(stream_, "\r%s: %zu/%zu (%3.0f%%) %.1f s", label_.c_str(), done_, total_,
               100.0 * fraction, elapsed_s);
  std::fflush(stream_);
}

}  // namespace rv

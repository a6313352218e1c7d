#pragma once
// Fresh multi-megabyte buffers (a 12-MP mosaic is 24 MB) are touched once, page by page; on a
// virtual machine ~6000 first-touch page faults take longer than the copy that fills them
// (tools/bench/decode_bench.sh). Transparent huge pages cut them 512-fold.
#include <cstddef>

namespace rv::raw::detail {

// Asks Linux for transparent huge pages on the whole 2 MiB pages inside [data, data + bytes)
// of a fresh, untouched buffer (THP "madvise" mode). Advice only: failure changes nothing.
void advise_huge_pages(const void* data, std::size_t bytes) noexcept;

}  // namespace rv::raw::detail

#pragma once
// The store's own code calls it as detail::hash_file (rv/firmware/file_hash.hpp).
#include "rv/firmware/file_hash.hpp"

namespace rv::firmware::detail {

using rv::firmware::hash_file;

}  // namespace rv::firmware::detail

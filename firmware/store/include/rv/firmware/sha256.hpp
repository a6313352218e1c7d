#pragma once
// The store hashes every image it keeps with the core's SHA-256 (OpenSSL EVP,
// rv/core/sha256.hpp), so that recovery and the host can verify them; these names keep the
// store's own spelling.
#include "rv/core/sha256.hpp"

namespace rv::firmware {

using rv::Sha256;
using rv::sha256_hex;
using rv::Sha256Digest;
using rv::to_hex;

}  // namespace rv::firmware

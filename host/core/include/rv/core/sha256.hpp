#pragma once
// SHA-256 (FIPS 180-4, "Secure Hash Standard", August 2015) through OpenSSL's EVP interface
// (Debian's libssl-dev): the well-kept implementation, shared by the session store (every
// image it keeps is hashed so that recovery and the host can verify it) and the host's cache
// keys (issue 23: one hash, in the core, instead of a hand-written one in the store).
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace rv {

using Sha256Digest = std::array<std::uint8_t, 32>;

// Incremental hashing: update() any number of times, then finish() once; the object then
// hashes a new message. Copyable (the copy continues from the same state), so that a digest
// of the bytes so far can be taken without ending the hash. OpenSSL failing inside a digest
// of memory it was handed (it does not, short of memory exhaustion) ends the process: a
// wrong digest in the session store would be worse than a crash the store recovers from.
class Sha256 {
 public:
  Sha256();
  Sha256(const Sha256& other);
  Sha256& operator=(const Sha256& other);
  Sha256(Sha256&&) noexcept;
  Sha256& operator=(Sha256&&) noexcept;
  ~Sha256();

  void update(const void* data, std::size_t size) noexcept;
  void update(std::string_view bytes) noexcept { update(bytes.data(), bytes.size()); }
  Sha256Digest finish() noexcept;

 private:
  struct Context;
  std::unique_ptr<Context> context_;
};

// Lower-case hexadecimal, 64 characters.
std::string to_hex(const Sha256Digest& digest);
// The hex digest of `bytes`.
std::string sha256_hex(std::string_view bytes);

}  // namespace rv

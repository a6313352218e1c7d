#include "rv/core/sha256.hpp"

#include <openssl/evp.h>

#include <cstdio>
#include <cstdlib>

namespace rv {

// Owns the OpenSSL context: freed with it, whichever Sha256 holds it last.
struct Sha256::Context {
  EVP_MD_CTX* ctx = nullptr;
  Context() = default;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  ~Context() { EVP_MD_CTX_free(ctx); }
};

namespace {

[[noreturn]] void openssl_failed(const char* what) noexcept {
  std::fprintf(stderr, "fatal: OpenSSL SHA-256 %s failed\n", what);
  std::abort();
}

void start(EVP_MD_CTX* ctx) noexcept {
  if (EVP_DigestInit_ex(ctx, EVP_sha256(), nullptr) != 1)
    openssl_failed("initialisation");
}

EVP_MD_CTX* new_context() {
  EVP_MD_CTX* ctx = EVP_MD_CTX_new();
  if (ctx == nullptr)
    openssl_failed("context allocation");
  return ctx;
}

}  // namespace

Sha256::Sha256() : context_(std::make_unique<Context>()) {
  context_->ctx = new_context();
  start(context_->ctx);
}

Sha256::Sha256(const Sha256& other) : context_(std::make_unique<Context>()) {
  context_->ctx = new_context();
  if (EVP_MD_CTX_copy_ex(context_->ctx, other.context_->ctx) != 1)
    openssl_failed("copy");
}

Sha256& Sha256::operator=(const Sha256& other) {
  if (this != &other) {
    Sha256 copy(other);
    *this = std::move(copy);
  }
  return *this;
}

Sha256::Sha256(Sha256&&) noexcept = default;
Sha256& Sha256::operator=(Sha256&&) noexcept = default;
Sha256::~Sha256() = default;

void Sha256::update(const void* data, std::size_t size) noexcept {
  if (size > 0 && EVP_DigestUpdate(context_->ctx, data, size) != 1)
    openssl_failed("update");
}

Sha256Digest Sha256::finish() noexcept {
  Sha256Digest digest{};
  unsigned int length = 0;
  if (EVP_DigestFinal_ex(context_->ctx, digest.data(), &length) != 1 || length != digest.size())
    openssl_failed("final");
  start(context_->ctx);
  return digest;
}

std::string to_hex(const Sha256Digest& digest) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(64);
  for (const std::uint8_t byte : digest) {
    out.push_back(kHex[byte >> 4]);
    out.push_back(kHex[byte & 0x0F]);
  }
  return out;
}

std::string sha256_hex(std::string_view bytes) {
  Sha256 hash;
  hash.update(bytes);
  return to_hex(hash.finish());
}

}  // namespace rv
